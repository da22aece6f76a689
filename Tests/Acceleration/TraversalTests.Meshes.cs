using System.Numerics;
using PathTracing.Acceleration;
using Xunit;

namespace PathTracing.Tests.Acceleration;

/// <summary>
/// The traversal on meshes: floors of no thickness, fans, signed zeros, rays of infinite length and triangles far from the
/// origin, each against the brute force to the bit (see <see cref="TraversalTests"/>).
/// </summary>
public partial class TraversalTests
{
    /// <summary>
    /// A floor mesh (a grid of triangles in one plane, boxes of no thickness) and rays aimed at its edges and
    /// corners from near and far: the slab test's rounding must not let a ray slip between the triangles it
    /// hits. Before the exit distance was widened by 1 + 2 gamma(3), up to one ray in five aimed at an edge of
    /// the floor at y = 0 missed (Ize, "Robust BVH ray traversal"); every hit must now be found.
    /// </summary>
    [Theory]
    [InlineData(0f, 1f, 8)]
    [InlineData(0f, 10f, 8)]
    [InlineData(0f, 100f, 8)]
    [InlineData(0.7f, 1f, 8)]
    [InlineData(0.7f, 100f, 8)]
    [InlineData(0f, 1f, 16)]
    [InlineData(0f, 100f, 16)]
    [InlineData(0.7f, 10f, 16)]
    public void RaysAtTheEdgesOfAFloorMeshMatchBruteForce(float height, float distance, int nodeWidth)
    {
        const int N = 16;
        var grid = new List<Primitive>();
        for (int i = 0; i < N; i++)
        {
            for (int j = 0; j < N; j++)
            {
                Vector3 a = new(i / (float)N, height, j / (float)N), b = new((i + 1) / (float)N, height, j / (float)N);
                Vector3 c = new(i / (float)N, height, (j + 1) / (float)N), d = new((i + 1) / (float)N, height, (j + 1) / (float)N);
                grid.Add(Primitive.Triangle(a, b, d));
                grid.Add(Primitive.Triangle(a, d, c));
            }
        }
        var bvh = new Bvh(grid.ToArray(), nodeWidth);
        var rng = new Rng(11UL);
        int hits = 0;
        for (int r = 0; r < 20_000; r++)
        {
            // A grid corner, or a point on an edge between two triangles' rows or columns.
            Vector3 target = new((1 + rng.NextInt(N - 1)) / (float)N, height, (1 + rng.NextInt(N - 1)) / (float)N);
            switch (rng.NextInt(3))
            {
                case 1: target.X += rng.RandomFloat() / N; break;
                case 2: target.Z += rng.RandomFloat() / N; break;
            }
            Vector3 from = target + distance * Vector3.Normalize(new Vector3(rng.RandomFloat() - 0.5f, 0.2f + rng.RandomFloat(), rng.RandomFloat() - 0.5f));
            var ray = new Ray(from, Vector3.Normalize(target - from));
            Ray expected = ray;
            BruteForceNearest(bvh.Primitives, ref expected);
            bool found = expected.PrimIdx >= 0;
            if (found) hits++;
            Assert.True(bvh.Intersect(ref ray) == found, $"ray {r} ({ray.O} -> {ray.D}): BVH hit {!found}, brute force {found} at {expected.t}");
            Assert.True(bvh.IsOccluded(ray.O, ray.D, Ray.NoLimit) == found, $"ray {r}: IsOccluded {!found}, brute force {found}");
        }
        Assert.True(hits > 19_000, $"only {hits} of 20,000 rays aimed at the grid hit it");
    }

    /// <summary>Node width and whether leaves may be indexed.</summary>
    public static TheoryData<int, bool> Layouts
    {
        get
        {
            var layouts = new TheoryData<int, bool>();
            foreach ((int width, bool indexed) in NodeLayouts) layouts.Add(width, indexed);
            return layouts;
        }
    }

    /// <summary>
    /// Meshes (triangles sharing corners, which the BVH stores as <see cref="IndexedLeaf"/>s where AVX-512 allows):
    /// bumpy grids, with rays from above, below and inside the bumps, and shadow rays of every length. An indexed
    /// leaf forms each triangle's edges from its corners and must compute exactly what <see cref="Primitive.Intersect"/>
    /// computes from the stored edges: the same hits, and for the same triangle the same distance and u, v.
    /// </summary>
    [Theory]
    [MemberData(nameof(Layouts))]
    public void MeshesMatchBruteForceExactly(int nodeWidth, bool indexed)
    {
        if (indexed && !IndexedLeaf.IsSupported) Assert.Skip("indexed leaves need AVX-512");
        for (int seed = 1; seed <= 3; seed++)
        {
            var rng = new Rng((ulong)(500 + seed));
            Primitive[] mesh = BumpyGrid(ref rng, 24 + 8 * seed, new Vector3(rng.RandomFloat(), -0.5f, rng.RandomFloat()) * (seed == 3 ? 1000f : 1f));
            var bvh = new Bvh(mesh, nodeWidth, indexed);
            AssertIndexed(bvh, indexed, $"seed {seed}");
            mesh[0].Bounds(out Vector3 corner, out _);
            var rays = new Ray[3000];
            for (int r = 0; r < rays.Length; r++)
            {
                Vector3 o = corner + new Vector3(rng.RandomFloat(), 1.6f * rng.RandomFloat() - 0.8f, rng.RandomFloat());
                rays[r] = new Ray(o, RTTools.UniformSphere(ref rng), r % 3 == 0 ? Ray.NoLimit : 1.5f * rng.RandomFloat());
            }
            // About a fifth of the rays meet the grid (more than 600 for each seed): enough to test every kind of leaf.
            Assert.True(MatchesBruteForceExactly(bvh, rays, $"seed {seed}") > 500, $"seed {seed}: too few rays hit the mesh");
        }
    }

    /// <summary>
    /// Closed fans of fifteen triangles (sixteen corners: indexed leaves full to their last lanes) and rays aimed
    /// at their centres, rims and spokes, where many triangles meet at one point on their boxes' faces: where a box's
    /// rounded entry can come out later than a triangle in it (see Bvh's PruneMargin: a review found a fan ray it
    /// needed, with other seeds; of these tests the grid with signed zeros is the one that fails without it).
    /// </summary>
    [Theory]
    [MemberData(nameof(Layouts))]
    public void FansMatchBruteForceExactly(int nodeWidth, bool indexed)
    {
        if (indexed && !IndexedLeaf.IsSupported) Assert.Skip("indexed leaves need AVX-512");
        var rng = new Rng(3UL);
        var fans = new List<Primitive>();
        var targets = new List<Vector3>();
        for (int f = 0; f < 120; f++)
        {
            Vector3 c = 4 * RandomPoint(ref rng);
            float radius = 0.05f + 0.1f * rng.RandomFloat();
            Vector3 axis = Vector3.Normalize(RandomPoint(ref rng) - new Vector3(0.5f));
            Vector3 t1 = Vector3.Normalize(Vector3.Cross(axis, Vector3.UnitY + 0.1f * Vector3.UnitX)), t2 = Vector3.Cross(axis, t1);
            var rim = new Vector3[15];
            for (int k = 0; k < rim.Length; k++)
            {
                float angle = 2 * MathF.PI * k / rim.Length;
                rim[k] = c + radius * (MathF.Cos(angle) * t1 + MathF.Sin(angle) * t2) + 0.02f * rng.RandomFloat() * axis;
            }
            Vector3 centre = c + 0.03f * axis;
            for (int k = 0; k < rim.Length; k++) fans.Add(Primitive.Triangle(centre, rim[k], rim[(k + 1) % rim.Length]));
            targets.Add(centre);
            targets.Add(rim[rng.NextInt(rim.Length)]);
            targets.Add(0.5f * (centre + rim[rng.NextInt(rim.Length)]));
        }
        var bvh = new Bvh(fans.ToArray(), nodeWidth, indexed);
        AssertIndexed(bvh, indexed, "fans");
        int fanHits = MatchesBruteForceExactly(bvh, RaysAt(targets, 6000, ref rng, 1f), "fans");
        // 4,945 hit: a ray aimed at a rim corner, lifted off the fan's plane, can pass beside it.
        Assert.True(fanHits > 4000, $"only {fanHits} of 6,000 rays hit the fans they were aimed at");
    }

    /// <summary>
    /// A grid through the origin whose corners mix +0 and -0 (as OBJ exporters write -0.000000), with rays aimed at
    /// it and rays along the axes in and onto its plane: the two zeros are one corner to an indexed leaf, which must
    /// still agree with the brute force, and such a mesh must still be stored indexed. Rays aimed at corners of this
    /// flat grid also meet boxes whose rounded entry is later than the triangles in them: without Bvh's PruneMargin,
    /// ray 605 reported 0.6999999 where the brute force finds 0.69999987, at every node width.
    /// </summary>
    [Theory]
    [MemberData(nameof(Layouts))]
    public void MeshesWithSignedZerosMatchBruteForceExactly(int nodeWidth, bool indexed)
    {
        if (indexed && !IndexedLeaf.IsSupported) Assert.Skip("indexed leaves need AVX-512");
        const int N = 12;
        Vector3 Corner(int i, int j)
        {
            float x = (i - N / 2) / (float)N, z = (j - N / 2) / (float)N;
            if (i == N / 2 && (j & 1) == 1) x = -0f;
            if (j == N / 2 && (i & 1) == 1) z = -0f;
            return new(x, (i + j) % 3 == 0 ? -0f : 0f, z);
        }
        var grid = new List<Primitive>();
        var targets = new List<Vector3>();
        for (int i = 0; i < N; i++)
        {
            for (int j = 0; j < N; j++)
            {
                grid.Add(Primitive.Triangle(Corner(i, j), Corner(i + 1, j), Corner(i + 1, j + 1)));
                grid.Add(Primitive.Triangle(Corner(i, j), Corner(i + 1, j + 1), Corner(i, j + 1)));
                targets.Add(Corner(i, j));
                targets.Add(0.5f * (Corner(i, j) + Corner(i + 1, j)));
            }
        }
        var bvh = new Bvh(grid.ToArray(), nodeWidth, indexed);
        AssertIndexed(bvh, indexed, "signed zeros");
        var rng = new Rng(13UL);
        var rays = new List<Ray>(RaysAt(targets, 4000, ref rng, 0.7f));
        for (int k = 0; k < 2000; k++)
        {
            Vector3 t = targets[rng.NextInt(targets.Count)];
            rays.Add(rng.NextInt(4) switch
            {
                0 => new Ray(t + Vector3.UnitY, -Vector3.UnitY),
                1 => new Ray(t - Vector3.UnitY, Vector3.UnitY),
                2 => new Ray(new Vector3(-2f, 0f, t.Z), Vector3.UnitX),
                _ => new Ray(new Vector3(t.X, -0f, 2f), -Vector3.UnitZ),
            });
        }
        Assert.True(MatchesBruteForceExactly(bvh, rays, "signed zeros") > 3000, "too few rays hit the grid");
    }

    /// <summary>
    /// Rays of infinite length with every direction component positive: they meet an unused lane's +infinity
    /// planes at infinity, within their reach, and would enter it (and read a child that is not there) but for
    /// the node's child mask. Without the mask these rays go round the tree without end; the tests' Debug build
    /// stops them (Bvh.CheckWellFormed), so this test fails instead of hanging.
    /// </summary>
    [Theory]
    [MemberData(nameof(Layouts))]
    public void RaysOfInfiniteLengthEnterNoUnusedLane(int nodeWidth, bool indexed)
    {
        if (indexed && !IndexedLeaf.IsSupported) Assert.Skip("indexed leaves need AVX-512");
        var rng = new Rng(21UL);
        Primitive[] mesh = BumpyGrid(ref rng, 24, Vector3.Zero);
        var bvh = new Bvh(mesh, nodeWidth, indexed);
        var rays = new Ray[3000];
        for (int k = 0; k < rays.Length; k++)
        {
            Vector3 d = Vector3.Normalize(new Vector3(0.05f) + RandomPoint(ref rng));
            rays[k] = new Ray(new Vector3(rng.RandomFloat(), rng.RandomFloat() - 0.5f, rng.RandomFloat()) - 0.5f * d, d, float.PositiveInfinity);
        }
        Assert.True(MatchesBruteForceExactly(bvh, rays, "infinite length") > 500, "too few rays hit the grid");
    }

    /// <summary>The BVH built with indexed leaves holds some (a quarter of the triangles or more), and built without, none.</summary>
    private static void AssertIndexed(Bvh bvh, bool indexed, string what) =>
        Assert.True(indexed ? bvh.IndexedLeafCount * IndexedLeaf.Width > bvh.Primitives.Length / 4 : bvh.IndexedLeafCount == 0,
            $"{what}: {bvh.IndexedLeafCount} indexed leaves and {bvh.PacketCount} packets for {bvh.Primitives.Length} triangles");

    /// <summary>
    /// Asserts that the nearest hit of each ray is exactly the brute force's (a different triangle only on a tie:
    /// one hit at that very distance, with the u, v reported) and that occlusion within the ray's length agrees;
    /// returns how many rays hit.
    /// </summary>
    private static int MatchesBruteForceExactly(Bvh bvh, IEnumerable<Ray> rays, string what)
    {
        int hits = 0, r = 0;
        foreach (Ray traced in rays)
        {
            Ray ray = traced, expected = traced;
            BruteForceNearest(bvh.Primitives, ref expected);
            bool found = expected.PrimIdx >= 0;
            Assert.True(bvh.Intersect(ref ray) == found, $"{what} ray {r}: BVH hit {!found}, brute force {found} (at {expected.t})");
            Assert.True(bvh.IsOccluded(traced.O, traced.D, traced.t) == found, $"{what} ray {r}: occluded within {traced.t}: BVH {!found}, brute force {found}");
            r++;
            if (!found) continue;
            hits++;
            Assert.True(ray.t == expected.t, $"{what} ray {r - 1}: BVH t {ray.t} (primitive {ray.PrimIdx}), brute force t {expected.t} (primitive {expected.PrimIdx})");
            float t = bvh.Primitives[ray.PrimIdx].Intersect(in ray.O, in ray.D, Ray.NoLimit, out float u, out float v);
            Assert.True(t == ray.t && u == ray.u && v == ray.v,
                $"{what} ray {r - 1}: BVH reports primitive {ray.PrimIdx} at {ray.t} ({ray.u}, {ray.v}), which is hit at {t} ({u}, {v})");
        }
        return hits;
    }

    /// <summary>Rays from random points at <paramref name="distance"/> from random targets, aimed at them.</summary>
    private static IEnumerable<Ray> RaysAt(List<Vector3> targets, int count, ref Rng rng, float distance)
    {
        var rays = new Ray[count];
        for (int r = 0; r < count; r++)
        {
            Vector3 target = targets[rng.NextInt(targets.Count)];
            Vector3 from = target + distance * RTTools.UniformSphere(ref rng);
            rays[r] = new Ray(from, Vector3.Normalize(target - from));
        }
        return rays;
    }

    /// <summary>
    /// A mesh far from the origin, whose triangles' edges do not all come back to the bit from their corners
    /// ((A + E1) - A rounds differently from E1): those triangles must stay in packets, which read the stored
    /// edges, or the BVH would test slightly different triangles than the brute force (seen as different bits).
    /// </summary>
    [Fact]
    public void Triangles_whose_corners_do_not_give_their_edges_back_stay_in_packets()
    {
        if (!IndexedLeaf.IsSupported) Assert.Skip("indexed leaves need AVX-512");
        var rng = new Rng(808UL);
        var soup = new List<Primitive>();
        int roundTripping = 0;
        for (int i = 0; i < 600; i++)
        {
            // Corners at about 1000, where a float's step is 6e-5: edges of arbitrary floats rarely survive A + E1 - A.
            Vector3 a = new Vector3(1000f) + RandomPoint(ref rng);
            Vector3 e1 = 0.2f * (RandomPoint(ref rng) - new Vector3(0.5f)), e2 = 0.2f * (RandomPoint(ref rng) - new Vector3(0.5f));
            var p = new Primitive { A = a, E1 = e1, E2 = e2, Kind = PrimitiveKind.Triangle };
            if (IndexedLeaf.Corners(in p, out _, out _)) roundTripping++;
            soup.Add(p);
        }
        Assert.True(roundTripping < soup.Count / 2, $"{roundTripping} of {soup.Count} triangles give their edges back: the test would not test much");
        var bvh = new Bvh(soup.ToArray(), WideNode16.Width, indexedLeaves: true);
        var rays = new Ray[4000];
        for (int r = 0; r < rays.Length; r++)
            rays[r] = new Ray(new Vector3(1000f) + 2f * RandomPoint(ref rng) - new Vector3(0.5f), RTTools.UniformSphere(ref rng));
        // 404 of the 4,000 rays hit the thin cloud of triangles.
        int hits = MatchesBruteForceExactly(bvh, rays, "far from the origin");
        Assert.True(hits > 250, $"only {hits} hits");
    }

    /// <summary>An n by n grid of unit size at <paramref name="at"/>, two triangles a cell, its corners shared and raised by random bumps of up to a quarter.</summary>
    private static Primitive[] BumpyGrid(ref Rng rng, int n, Vector3 at)
    {
        var height = new float[(n + 1) * (n + 1)];
        for (int i = 0; i < height.Length; i++) height[i] = 0.25f * rng.RandomFloat();
        Vector3 Corner(int i, int j) => at + new Vector3(i / (float)n, height[i * (n + 1) + j], j / (float)n);
        var mesh = new List<Primitive>();
        for (int i = 0; i < n; i++)
        {
            for (int j = 0; j < n; j++)
            {
                mesh.Add(Primitive.Triangle(Corner(i, j), Corner(i + 1, j), Corner(i + 1, j + 1)));
                mesh.Add(Primitive.Triangle(Corner(i, j), Corner(i + 1, j + 1), Corner(i, j + 1)));
            }
        }
        return mesh.ToArray();
    }
}
