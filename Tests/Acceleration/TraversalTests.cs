using System.Numerics;
using PathTracing.Acceleration;
using Xunit;

namespace PathTracing.Tests.Acceleration;

/// <summary>
/// The BVH's traversal (nearest hit and any hit) against a brute-force loop over every primitive, on
/// random soups of triangles, quads and spheres. The traversal may visit primitives in any order and
/// skip whole subtrees, so this is what guards every layout and traversal-order optimisation.
/// </summary>
/// <remarks>
/// Fixed seeds, so a failure reproduces. The brute force uses the same <see cref="Primitive.Intersect"/>,
/// so the nearest distance should agree to the bit; the tolerance (1e-5 relative) only leaves room for a
/// traversal that computes the winner's distance another way. When two primitives are hit at the same
/// distance (a shared edge), either may be reported.
/// </remarks>
public partial class TraversalTests
{
    private const float RelativeTolerance = 1e-5f;

    /// <summary>Both node widths the BVH builds (<see cref="WideNode8"/>, <see cref="WideNode16"/>), whichever this processor would choose.</summary>
    public static TheoryData<int> Widths => new() { WideNode8.Width, WideNode16.Width };

    /// <summary>Every layout of the tree: both node widths, each with leaves that may or may not be indexed.</summary>
    private static readonly (int Width, bool Indexed)[] NodeLayouts =
        [(WideNode8.Width, false), (WideNode16.Width, false), (WideNode8.Width, true), (WideNode16.Width, true)];

    /// <summary>Seed, number of primitives, node width, and whether leaves may be indexed (a soup's leaves of five triangles or fewer can be).</summary>
    public static TheoryData<int, int, int, bool> Soups
    {
        get
        {
            var soups = new TheoryData<int, int, int, bool>();
            foreach ((int width, bool indexed) in NodeLayouts)
                foreach ((int seed, int count) in new[] { (1, 1), (2, 3), (3, 5), (4, 17), (5, 64), (6, 300), (7, 2000) })
                    soups.Add(seed, count, width, indexed);
            return soups;
        }
    }

    [Theory]
    [MemberData(nameof(Soups))]
    public void NearestHitMatchesBruteForce(int seed, int primitiveCount, int nodeWidth, bool indexed)
    {
        if (indexed && !IndexedLeaf.IsSupported) Assert.Skip("indexed leaves need AVX-512");
        var rng = new Rng((ulong)seed);
        Primitive[] soup = RandomSoup(ref rng, primitiveCount);
        var bvh = new Bvh(soup, nodeWidth, indexed);
        int rays = RayCount(primitiveCount), hits = 0;
        for (int r = 0; r < rays; r++)
        {
            Ray ray = RandomRay(ref rng, r);
            Ray expected = ray;
            BruteForceNearest(bvh.Primitives, ref expected);
            bool hit = bvh.Intersect(ref ray);
            Assert.True(hit == (expected.PrimIdx >= 0), $"seed {seed} ray {r}: BVH hit {hit}, brute force hit {expected.PrimIdx >= 0}");
            if (!hit) continue;
            hits++;
            Assert.True(MathF.Abs(ray.t - expected.t) <= RelativeTolerance * expected.t,
                $"seed {seed} ray {r}: BVH t {ray.t} (primitive {ray.PrimIdx}), brute force t {expected.t} (primitive {expected.PrimIdx})");
            if (ray.PrimIdx != expected.PrimIdx)
            {
                // A tie: the primitive the BVH reports must itself be hit at that distance.
                float t = bvh.Primitives[ray.PrimIdx].Intersect(in ray.O, in ray.D, Ray.NoLimit, out _, out _);
                Assert.True(MathF.Abs(t - expected.t) <= RelativeTolerance * expected.t,
                    $"seed {seed} ray {r}: BVH reports primitive {ray.PrimIdx} at {ray.t}, but it is hit at {t}; brute force {expected.PrimIdx} at {expected.t}");
            }
            else
            {
                Primitive p = bvh.Primitives[ray.PrimIdx];
                p.Intersect(in ray.O, in ray.D, Ray.NoLimit, out float u, out float v);
                Assert.True(MathF.Abs(ray.u - u) <= 1e-4f && MathF.Abs(ray.v - v) <= 1e-4f,
                    $"seed {seed} ray {r}: BVH u, v ({ray.u}, {ray.v}), the primitive's ({u}, {v})");
            }
        }
        // Most rays start inside or near the soup, so a soup of 300 or more primitives is hit often.
        if (primitiveCount >= 300) Assert.True(hits > rays / 10, $"only {hits} of {rays} rays hit: the test would not test much");
    }

    [Theory]
    [MemberData(nameof(Soups))]
    public void IsOccludedMatchesBruteForce(int seed, int primitiveCount, int nodeWidth, bool indexed)
    {
        if (indexed && !IndexedLeaf.IsSupported) Assert.Skip("indexed leaves need AVX-512");
        var rng = new Rng((ulong)seed + 1000);
        Primitive[] soup = RandomSoup(ref rng, primitiveCount);
        var bvh = new Bvh(soup, nodeWidth, indexed);
        int rays = RayCount(primitiveCount), occluded = 0, clear = 0;
        for (int r = 0; r < rays; r++)
        {
            Ray ray = RandomRay(ref rng, r);
            // Shadow rays of every length, from very short to unlimited.
            ray.t = r % 7 == 0 ? Ray.NoLimit : 2f * rng.RandomFloat() * rng.RandomFloat();
            Ray nearest = ray;
            BruteForceNearest(bvh.Primitives, ref nearest);
            bool expected = nearest.PrimIdx >= 0;
            // Exactly at the limit, either answer is right.
            if (expected && nearest.t > ray.t * (1 - RelativeTolerance)) continue;
            Assert.True(bvh.IsOccluded(ray.O, ray.D, ray.t) == expected,
                $"seed {seed} ray {r}: IsOccluded {!expected}, brute force nearest hit at {nearest.t} with limit {ray.t}");
            if (expected) occluded++;
            else clear++;
        }
        if (primitiveCount >= 300) Assert.True(occluded > rays / 20 && clear > rays / 20, $"{occluded} occluded, {clear} clear: too one-sided to test");
    }

    /// <summary>
    /// Rays are traced millions of times a second: any heap allocation per ray would put the garbage
    /// collector in the render loop. Counted on this thread, after one warm-up pass (the JIT's own allocations).
    /// </summary>
    [Theory]
    [InlineData("cornell")]
    [InlineData("lecture")]
    public void TracingAllocatesNothing(string sceneName)
    {
        Scene scene = PathTracing.Scenes.SceneLibrary.Load(sceneName).Prepare();
        var rng = new Rng(99UL);
        var rays = new Ray[1000];
        for (int i = 0; i < rays.Length; i++)
            rays[i] = new Ray(new Vector3(0, 1, 0) + 0.5f * RTTools.UniformSphere(ref rng), RTTools.UniformSphere(ref rng));
        float sum = Trace(scene, rays);
        long before = GC.GetAllocatedBytesForCurrentThread();
        sum += Trace(scene, rays);
        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
        Assert.True(allocated == 0, $"{sceneName}: {allocated} bytes allocated for {rays.Length} rays (sum {sum})");
    }

    private static float Trace(Scene scene, Ray[] rays)
    {
        float sum = 0;
        foreach (Ray r in rays)
        {
            Ray ray = r;
            scene.Intersect(ref ray);
            sum += ray.Hit ? ray.t : 0;
            Ray shadow = r;
            shadow.t = 0.5f;
            if (scene.IsOccluded(shadow)) sum += 1;
        }
        return sum;
    }

    /// <summary>
    /// Copies of one triangle, one quad and one sphere cannot be told apart by any split, so they end in
    /// leaves of more than one packet's eight primitives, which span several packets; every copy must still be found.
    /// </summary>
    [Theory]
    [MemberData(nameof(Widths))]
    public void LeavesOfCoincidentPrimitivesMatchBruteForce(int nodeWidth)
    {
        var rng = new Rng(31UL);
        var soup = new List<Primitive>(RandomSoup(ref rng, 50));
        for (int i = 0; i < 40; i++) soup.Add(Primitive.Triangle(new(0.2f, 0.2f, 0.5f), new(0.8f, 0.3f, 0.5f), new(0.4f, 0.9f, 0.5f)));
        for (int i = 0; i < 20; i++) soup.Add(Primitive.Quad(new(0.1f, 0.1f, 0.7f), new(0.5f, 0, 0), new(0, 0.5f, 0)));
        for (int i = 0; i < 20; i++) soup.Add(Primitive.Sphere(new(0.6f, 0.6f, 0.3f), 0.15f));
        var bvh = new Bvh(soup.ToArray(), nodeWidth);
        Assert.Contains(bvh.Nodes.Take(bvh.NodeCount), n => n.IsLeaf && n.Count > PrimitivePacket.Width);
        int hits = 0;
        for (int r = 0; r < 3000; r++)
        {
            Ray ray = RandomRay(ref rng, r), expected = ray;
            BruteForceNearest(bvh.Primitives, ref expected);
            Assert.Equal(expected.PrimIdx >= 0, bvh.Intersect(ref ray));
            Assert.Equal(expected.PrimIdx >= 0, bvh.IsOccluded(ray.O, ray.D, Ray.NoLimit));
            if (expected.PrimIdx < 0) continue;
            hits++;
            Assert.True(MathF.Abs(ray.t - expected.t) <= RelativeTolerance * expected.t, $"ray {r}: BVH t {ray.t}, brute force t {expected.t}");
        }
        // 217 of the 3,000 rays hit (the copies sit in a corner of the cube): enough to test every kind of leaf.
        Assert.True(hits > 150, $"only {hits} hits");
    }

    /// <summary>
    /// Rays that run inside a box's face: direction components of zero and origin coordinates exactly on the
    /// box planes, where a careless slab test computes 0 times infinity = NaN. Such a ray once entered the
    /// unused lanes of a node and never returned; now it must agree with the brute force, and return.
    /// </summary>
    [Theory]
    [MemberData(nameof(Widths))]
    public void RaysInBoxFacesMatchBruteForce(int nodeWidth)
    {
        var rng = new Rng(77UL);
        Primitive[] soup = RandomSoup(ref rng, 300);
        var bvh = new Bvh(soup, nodeWidth);
        int hits = 0;
        for (int r = 0; r < 4000; r++)
        {
            soup[rng.NextInt(soup.Length)].Bounds(out Vector3 min, out Vector3 max);
            Vector3 o = 2f * RandomPoint(ref rng) - new Vector3(0.5f);
            // One or two coordinates of the origin on a box plane (or at zero), the direction still in them.
            Vector3 d = RandomPoint(ref rng) - new Vector3(0.5f);
            for (int axis = 0, zeroed = 0; axis < 3 && zeroed < 2; axis++)
            {
                if (rng.RandomFloat() < 0.4f) continue;
                float plane = rng.NextInt(3) switch { 0 => Component(min, axis), 1 => Component(max, axis), _ => 0f };
                o = WithComponent(o, axis, plane);
                d = WithComponent(d, axis, 0f);
                zeroed++;
            }
            if (d.LengthSquared() < 1e-6f) continue;
            var ray = new Ray(o, Vector3.Normalize(d));
            Ray expected = ray;
            BruteForceNearest(bvh.Primitives, ref expected);
            Assert.True(bvh.Intersect(ref ray) == (expected.PrimIdx >= 0), $"ray {r} ({ray.O} -> {ray.D}): hit differs from brute force");
            if (expected.PrimIdx < 0) continue;
            hits++;
            Assert.True(MathF.Abs(ray.t - expected.t) <= RelativeTolerance * expected.t, $"ray {r} ({ray.O} -> {ray.D}): BVH t {ray.t}, brute force t {expected.t}");
            Assert.True(bvh.IsOccluded(ray.O, ray.D, Ray.NoLimit), $"ray {r}: hit but not occluded");
        }
        Assert.True(hits > 400, $"only {hits} hits");
    }
    /// <summary>A ray whose length is NaN (a kernel's bug) hits nothing, rather than throwing from inside the traversal.</summary>
    [Theory]
    [MemberData(nameof(Widths))]
    public void A_ray_of_NaN_length_hits_nothing(int nodeWidth)
    {
        var rng = new Rng(5UL);
        var bvh = new Bvh(RandomSoup(ref rng, 100), nodeWidth);
        var ray = new Ray(new Vector3(0.5f), Vector3.UnitX, float.NaN);
        Assert.False(bvh.Intersect(ref ray));
        Assert.False(bvh.IsOccluded(ray.O, ray.D, float.NaN));
    }

    private static float Component(Vector3 v, int axis) => axis switch { 0 => v.X, 1 => v.Y, _ => v.Z };

    [Theory]
    [MemberData(nameof(Widths))]
    public void EmptyBvhHitsNothing(int nodeWidth)
    {
        var bvh = new Bvh(ReadOnlySpan<Primitive>.Empty, nodeWidth);
        var ray = new Ray(Vector3.Zero, Vector3.UnitX);
        Assert.False(bvh.Intersect(ref ray));
        Assert.False(bvh.IsOccluded(Vector3.Zero, Vector3.UnitX, Ray.NoLimit));
    }

    /// <summary>Fewer rays for the big soups, whose brute force is slow in a debug build: the suite stays within a few seconds.</summary>
    private static int RayCount(int primitiveCount) => Math.Min(4000, 1_000_000 / primitiveCount);

    private static void BruteForceNearest(Primitive[] primitives, ref Ray ray)
    {
        for (int i = 0; i < primitives.Length; i++)
        {
            float t = primitives[i].Intersect(in ray.O, in ray.D, ray.t, out float u, out float v);
            if (t < ray.t)
            {
                ray.t = t;
                ray.PrimIdx = i;
                ray.u = u;
                ray.v = v;
            }
        }
    }

    /// <summary>
    /// Triangles, quads and spheres in the unit cube, small and large; a quarter of the flat ones lie in
    /// an axis plane (walls), whose boxes have zero thickness.
    /// </summary>
    private static Primitive[] RandomSoup(ref Rng rng, int count)
    {
        var soup = new Primitive[count];
        for (int i = 0; i < count; i++)
        {
            Vector3 a = RandomPoint(ref rng);
            float size = rng.RandomFloat() < 0.1f ? 0.9f : 0.3f;
            Vector3 e1 = size * (RandomPoint(ref rng) - new Vector3(0.5f)), e2 = size * (RandomPoint(ref rng) - new Vector3(0.5f));
            if (rng.RandomFloat() < 0.25f)
            {
                int axis = rng.NextInt(3);
                e1 = WithComponent(e1, axis, 0);
                e2 = WithComponent(e2, axis, 0);
            }
            soup[i] = rng.NextInt(3) switch
            {
                0 => Primitive.Triangle(a, a + e1, a + e2),
                1 => Primitive.Quad(a, e1, e2),
                _ => Primitive.Sphere(a, 0.01f + 0.1f * size * rng.RandomFloat()),
            };
        }
        return soup;
    }

    /// <summary>Rays from inside and around the unit cube; one in eight along an axis, so some direction components are zero.</summary>
    private static Ray RandomRay(ref Rng rng, int index)
    {
        Vector3 o = 2f * RandomPoint(ref rng) - new Vector3(0.5f);
        Vector3 d;
        if (index % 8 == 0)
        {
            d = Vector3.Zero;
            d = WithComponent(d, rng.NextInt(3), rng.RandomFloat() < 0.5f ? -1 : 1);
        }
        else
        {
            do d = 2f * RandomPoint(ref rng) - Vector3.One;
            while (d.LengthSquared() is > 1 or < 1e-4f);
            d = Vector3.Normalize(d);
        }
        return new Ray(o, d);
    }

    private static Vector3 RandomPoint(ref Rng rng) => new(rng.RandomFloat(), rng.RandomFloat(), rng.RandomFloat());

    private static Vector3 WithComponent(Vector3 v, int axis, float value) => axis switch
    {
        0 => v with { X = value },
        1 => v with { Y = value },
        _ => v with { Z = value },
    };
}
