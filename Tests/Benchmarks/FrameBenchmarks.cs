// Run: dotnet run -c Release --project Tests/Benchmarks -- --filter '*FrameBenchmarks*'
// (a few minutes: 8 cases). Mean is one frame (1 sample per pixel) of the scene's default size; MRays/s
// is that frame's rays (Scene.Intersect + Scene.IsOccluded, as RayCounter counts them) over Mean, for all
// threads together (Threads = -1 is every core). Allocated is per frame: a few hundred bytes to a few
// kilobytes for Parallel.For's per-call state, the same for 40,000 or 230,400 pixels, so nothing per sample.
using BenchmarkDotNet.Attributes;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Scenes;

namespace PathTracing.Benchmarks;

/// <summary>
/// One frame of a kernel through <see cref="FrameRenderer.RenderFrame"/> into an accumulator made once,
/// as the window renders: the steady state of progressive rendering.
/// </summary>
[MemoryDiagnoser]
[SimpleJob(launchCount: 1, warmupCount: 3, iterationCount: 10)]
[Config(typeof(RaysPerSecondConfig))]
public class FrameBenchmarks
{
    private IKernel kernel = null!;
    private Accumulator accumulator = null!;
    private RenderSettings settings = null!;

    [Params("method2", "pathtracer")]
    public string Kernel { get; set; } = "pathtracer";

    [Params("cornell", "lecture")]
    public string SceneName { get; set; } = "cornell";

    /// <summary>1: one core; -1: all cores.</summary>
    [Params(1, -1)]
    public int Threads { get; set; } = 1;

    [GlobalSetup]
    public void Setup()
    {
        Scene scene = SceneLibrary.Load(SceneName);
        kernel = KernelRegistry.Create(Kernel, scene);
        accumulator = new Accumulator(scene.DefaultWidth, scene.DefaultHeight);
        settings = new RenderSettings { MaxThreads = Threads };
        FrameRenderer.RenderFrame(kernel, scene.Camera, accumulator, settings);
    }

    [Benchmark]
    public long RenderFrame() => FrameRenderer.RenderFrame(kernel, kernel.Scene.Camera, accumulator, settings);

    /// <summary>The rays of one frame, averaged over a few frames: for the MRays/s column.</summary>
    public static double RaysPerFrame(string kernelName, string sceneName)
    {
        Scene scene = SceneLibrary.Load(sceneName);
        IKernel k = KernelRegistry.Create(kernelName, scene);
        var acc = new Accumulator(scene.DefaultWidth, scene.DefaultHeight);
        const int frames = 4;
        long rays = 0;
        for (int i = 0; i < frames; i++) rays += FrameRenderer.RenderFrame(k, scene.Camera, acc, new RenderSettings());
        return (double)rays / frames;
    }
}
