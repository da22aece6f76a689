// Run: dotnet run -c Release --project Tests/Benchmarks -- --filter '*SceneIntersectBenchmarks*'
// (about a minute). Mean is nanoseconds per ray (OperationsPerInvoke); the MRays/s column is 1000 / Mean.
// Allocated must stay '-': tracing a ray allocates nothing.
using System.Numerics;
using BenchmarkDotNet.Attributes;
using PathTracing.Scenes;

namespace PathTracing.Benchmarks;

/// <summary>
/// <see cref="Scene.Intersect"/> and <see cref="Scene.IsOccluded"/> alone, on a fixed array of random rays
/// that start inside the scene's room and go in uniformly random directions, so every ray hits a wall:
/// the cost of the BVH traversal and the hit's normal, without any shading.
/// </summary>
[MemoryDiagnoser]
[SimpleJob(launchCount: 1, warmupCount: 3, iterationCount: 10)]
[Config(typeof(RaysPerSecondConfig))]
public class SceneIntersectBenchmarks
{
    /// <summary>Rays per benchmark invocation: enough to average over the room, few enough to stay in the cache.</summary>
    public const int RayCount = 4096;

    private Scene scene = null!;
    private Ray[] rays = [];

    [Params("cornell", "lecture")]
    public string SceneName { get; set; } = "cornell";

    [GlobalSetup]
    public void Setup()
    {
        scene = SceneLibrary.Load(SceneName).Prepare();
        // The rooms' interiors: cbox-boxes' walls are at x, z = +-1, y in [0, 2]; the lecture room is 7 x 3 x 9.
        (Vector3 min, Vector3 max) = SceneName == "cornell"
            ? (new Vector3(-0.99f, 0.01f, -0.99f), new Vector3(0.99f, 1.98f, 0.99f))
            : (new Vector3(-3.49f, 0.01f, -2.99f), new Vector3(3.49f, 2.98f, 5.99f));
        var rng = new Rng(12345UL);
        rays = new Ray[RayCount];
        for (int i = 0; i < RayCount; i++)
        {
            Vector3 o = min + (max - min) * new Vector3(rng.RandomFloat(), rng.RandomFloat(), rng.RandomFloat());
            rays[i] = new Ray(o, RTTools.UniformSphere(ref rng));
        }
    }

    [Benchmark(OperationsPerInvoke = RayCount)]
    public float Intersect()
    {
        float sum = 0;
        Ray[] local = rays;
        for (int i = 0; i < local.Length; i++)
        {
            Ray ray = local[i];
            scene.Intersect(ref ray);
            sum += ray.t;
        }
        return sum;
    }

    /// <summary>The same rays as shadow rays 0.5 long: some blocked (early exit), most clear (the whole walk).</summary>
    [Benchmark(OperationsPerInvoke = RayCount)]
    public int IsOccludedShort()
    {
        int occluded = 0;
        Ray[] local = rays;
        for (int i = 0; i < local.Length; i++)
        {
            Ray ray = local[i];
            ray.t = 0.5f;
            if (scene.IsOccluded(ray)) occluded++;
        }
        return occluded;
    }
}
