using System.Numerics;
using BenchmarkDotNet.Attributes;
using PathTracing.Acceleration;

namespace PathTracing.Benchmarks;

/// <summary>
/// The BVH on a procedural mesh of 128,000 triangles (a sphere with smooth bumps and slightly jittered vertices): how fast it is
/// built (target: a million triangles per second per core) and how fast it answers incoherent rays, as a path
/// tracer's diffuse bounces make them (target: five million rays per second per core). Single-threaded, so
/// the figures are per core: triangles per second = 128,000 / (time of <see cref="Build"/>), rays per second =
/// 1e9 / (ns per operation of <see cref="DiffuseBounces"/>).
/// Run: <c>dotnet run -c Release --project Tests/Benchmarks -- --filter '*BvhBenchmarks*'</c>.
/// </summary>
[MemoryDiagnoser]
public class BvhBenchmarks
{
    public const int Rings = 200, Segments = 320;
    public const int TriangleCount = 2 * Rings * Segments;
    public const int RayCount = 1 << 16;

    /// <summary>Children per wide node: 16 is what the renderer builds for a mesh this size where 512-bit vectors are fast, 8 elsewhere.</summary>
    [Params(8, 16)]
    public int NodeWidth { get; set; }

    private Primitive[] triangles = [];
    private Bvh bvh = null!;
    private Ray[] bounces = [];
    private Ray[] shadowRays = [];
    private Ray[] inward = [], outward = [];

    [GlobalSetup]
    public void Setup()
    {
        triangles = DisplacedSphere(Rings, Segments, seed: 1);
        bvh = new Bvh(triangles, NodeWidth);
        (bounces, shadowRays) = DiffuseRays(triangles, RayCount, seed: 2);
        // The two halves of such rays, apart: those leaving into the sphere (they cross it to its far side) and
        // those leaving it (most miss, or meet a bump nearby). RayCount / 2 of each, from a second, larger draw.
        Ray[] more = DiffuseRays(triangles, 4 * RayCount, seed: 3).Bounces;
        inward = more.Where(r => Vector3.Dot(r.D, r.O) < 0).Take(RayCount / 2).ToArray();
        outward = more.Where(r => Vector3.Dot(r.D, r.O) >= 0).Take(RayCount / 2).ToArray();
    }

    /// <summary>A sphere of <paramref name="rings"/> by <paramref name="segments"/> quads, two triangles each, with bumps of 5% of the radius and 0.2% of noise.</summary>
    internal static Primitive[] DisplacedSphere(int rings, int segments, uint seed)
    {
        var rng = new Rng(seed);
        var vertices = new Vector3[(rings + 1) * segments];
        for (int r = 0; r <= rings; r++)
        {
            float theta = MathF.PI * r / rings;
            for (int s = 0; s < segments; s++)
            {
                float phi = 2 * MathF.PI * s / segments;
                // Smooth bumps, as a scanned or modelled surface has, plus a little noise at the scale of a triangle.
                float radius = 1 + 0.05f * MathF.Sin(6 * theta) * MathF.Cos(5 * phi) + 0.002f * (2 * rng.RandomFloat() - 1);
                vertices[r * segments + s] = radius * new Vector3(MathF.Sin(theta) * MathF.Cos(phi), MathF.Cos(theta), MathF.Sin(theta) * MathF.Sin(phi));
            }
        }
        var list = new List<Primitive>(2 * rings * segments);
        for (int r = 0; r < rings; r++)
        {
            for (int s = 0; s < segments; s++)
            {
                Vector3 a = vertices[r * segments + s], b = vertices[r * segments + (s + 1) % segments];
                Vector3 c = vertices[(r + 1) * segments + s], d = vertices[(r + 1) * segments + (s + 1) % segments];
                list.Add(Primitive.Triangle(a, c, b));
                list.Add(Primitive.Triangle(b, c, d));
            }
        }
        return list.ToArray();
    }

    /// <summary>
    /// Rays leaving random points of random triangles in cosine-distributed directions about the triangle's normal,
    /// on either side (inside and outside the sphere), as diffuse bounces leave a surface; and shadow rays from
    /// the same points to random points of other triangles.
    /// </summary>
    internal static (Ray[] Bounces, Ray[] Shadows) DiffuseRays(Primitive[] triangles, int count, uint seed)
    {
        var rng = new Rng(seed);
        var bounces = new Ray[count];
        var shadows = new Ray[count];
        for (int i = 0; i < count; i++)
        {
            Vector3 P = RandomPoint(triangles[rng.NextInt(triangles.Length)], ref rng, out Vector3 N);
            if (rng.NextInt(2) == 0) N = -N;
            Vector3 D = RTTools.CosineWeightedDiffuseReflection(N, ref rng);
            bounces[i] = new Ray(P + 1e-4f * D, D);
            Vector3 Q = RandomPoint(triangles[rng.NextInt(triangles.Length)], ref rng, out _);
            Vector3 toQ = Q - P;
            float distance = toQ.Length();
            shadows[i] = new Ray(P + 1e-4f * toQ / distance, toQ / distance, distance - 2e-4f);
        }
        return (bounces, shadows);
    }

    private static Vector3 RandomPoint(in Primitive triangle, ref Rng rng, out Vector3 N)
    {
        float su = MathF.Sqrt(rng.RandomFloat()), v = rng.RandomFloat();
        N = Vector3.Normalize(Vector3.Cross(triangle.E1, triangle.E2));
        return triangle.A + su * (1 - v) * triangle.E1 + su * v * triangle.E2;
    }

    [Benchmark]
    public int Build() => new Bvh(triangles, NodeWidth).NodeCount;

    [Benchmark(OperationsPerInvoke = RayCount)]
    public int DiffuseBounces() => Trace(bounces);

    /// <summary>Bounce rays into the sphere only: each crosses it, past the boxes of every patch of surface it passes.</summary>
    [Benchmark(OperationsPerInvoke = RayCount / 2)]
    public int InwardBounces() => Trace(inward);

    /// <summary>Bounce rays out of the sphere only.</summary>
    [Benchmark(OperationsPerInvoke = RayCount / 2)]
    public int OutwardBounces() => Trace(outward);

    /// <summary>
    /// Each of <see cref="DiffuseBounces"/>' rays traced twice in a row (time per trace): the second trace finds the
    /// nodes and leaves it reads in the L1 cache, so where this is much faster than <see cref="DiffuseBounces"/> the
    /// caches are what rays wait for.
    /// </summary>
    [Benchmark(OperationsPerInvoke = 2 * RayCount)]
    public int TracedTwice() => TraceRepeatedly(bounces.Length, 2);

    /// <summary>
    /// The first sixteenth of the rays, each traced sixteen times in a row (time per trace): the processor's branch
    /// predictor learns the ray's path through the tree, so this is about what a ray costs when no branch is
    /// mispredicted and nothing is waited for in memory.
    /// </summary>
    [Benchmark(OperationsPerInvoke = RayCount)]
    public int TracedSixteenTimes() => TraceRepeatedly(bounces.Length / 16, 16);

    private int TraceRepeatedly(int count, int times)
    {
        int hits = 0;
        Ray[] rays = bounces;
        for (int i = 0; i < count; i++)
        {
            for (int k = 0; k < times; k++)
            {
                Ray ray = rays[i];
                if (bvh.Intersect(ref ray)) hits++;
            }
        }
        return hits;
    }

    private int Trace(Ray[] rays)
    {
        int hits = 0;
        for (int i = 0; i < rays.Length; i++)
        {
            Ray ray = rays[i];
            if (bvh.Intersect(ref ray)) hits++;
        }
        return hits;
    }

    [Benchmark(OperationsPerInvoke = RayCount)]
    public int ShadowRays()
    {
        int occluded = 0;
        Ray[] rays = shadowRays;
        for (int i = 0; i < rays.Length; i++)
            if (bvh.IsOccluded(rays[i].O, rays[i].D, rays[i].t)) occluded++;
        return occluded;
    }
}
