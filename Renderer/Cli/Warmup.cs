using System.Diagnostics;
using System.Globalization;
using System.Runtime;
using PathTracing.Kernels;

namespace PathTracing.Rendering.Cli;

/// <summary>
/// What happens before a timed render's clock starts, so that its first tenth of a second shows the algorithm and not
/// the runtime starting up: the kernel renders small frames of the same view (a quarter of the width and height) into an
/// accumulator that is thrown away, with a kernel object of its own, so the picture is the same bytes with or without it.
/// The first frames run the JIT's quick first versions of the methods and start the thread pool's threads; the runtime
/// then compiles the hot methods again, optimised with what it measured (tiered compilation with dynamic PGO). The
/// renderer has it start that at once (<c>CallCountingDelayMs</c> 0 in <c>Renderer.csproj</c>, instead of after 100 ms
/// without new methods), so the warm-up can wait until the JIT has been quiet for <see cref="Quiet"/>, which is then the
/// sign that the optimised code is in place (docs/PERFORMANCE.md, "The first tenth of a second"). Quiet means no method
/// finished compiling and, on Linux, the runtime's compiling thread took no processor time: the path tracer's recursive
/// <c>Sample</c>, inlined into itself, takes 0.2 s or more to compile, which a pause between finished methods alone missed.
/// </summary>
internal static class Warmup
{
    /// <summary>Frames rendered at least: the first compiles the quick versions, the second runs them.</summary>
    public const int MinFrames = 2;

    /// <summary>How long the JIT must have compiled nothing before the warm-up ends.</summary>
    public static readonly TimeSpan Quiet = TimeSpan.FromSeconds(0.1);

    private static readonly TimeSpan Look = TimeSpan.FromMilliseconds(20);

    /// <summary>The longest warm-up: a machine so busy that the JIT is never quiet still gets to render.</summary>
    public static readonly TimeSpan Longest = TimeSpan.FromSeconds(3);

    /// <summary>
    /// Whether this process starts tiering up at once (the renderer's runtimeconfig). Elsewhere (the test host) the runtime
    /// waits until 100 ms pass without new methods before it starts, so a quiet JIT would say nothing, and the warm-up
    /// renders only its <see cref="MinFrames"/>.
    /// </summary>
    public static bool TiersUpAtOnce { get; } =
        AppContext.GetData("System.Runtime.TieredCompilation.CallCountingDelayMs") is { } value
        && Convert.ToString(value, CultureInfo.InvariantCulture) == "0";

    /// <summary>
    /// Warms up the kernel <paramref name="kernelName"/> on <paramref name="scene"/> for images of <paramref name="size"/>; returns
    /// the time it took. <paramref name="eachFrame"/>, given the warm-up's accumulator after each frame, runs what the timed loop
    /// does between frames (its measurements, its progress line), so that code is compiled before the clock too: in the
    /// first kernel's figures it was 160 methods and 0.1 s of compiling.
    /// </summary>
    public static TimeSpan Run(string kernelName, Scene scene, ImageSize size, RenderSettings settings, Action<Accumulator>? eachFrame = null)
    {
        var clock = Stopwatch.StartNew();
        IKernel kernel = SceneSetup.CreateKernel(kernelName, scene);
        var accumulator = new Accumulator(Math.Max(1, size.Width / 4), Math.Max(1, size.Height / 4));
        RenderSettings frame = settings with { SamplesPerFrame = 1, FirstColumn = 0, EndColumn = int.MaxValue };
        TimeSpan compiled = JitInfo.GetCompilationTime(), lastCompile = TimeSpan.Zero, lastLook = TimeSpan.Zero;
        long worker = CompilingThreadTicks();
        for (int frames = 1; ; frames++)
        {
            FrameRenderer.RenderFrame(kernel, scene.Camera, accumulator, frame);
            eachFrame?.Invoke(accumulator);
            TimeSpan now = JitInfo.GetCompilationTime();
            if (now != compiled) (compiled, lastCompile) = (now, clock.Elapsed);
            // The compiling thread's time is read at most every 20 ms: reading /proc is work of its own, for the JIT too.
            if (clock.Elapsed - lastLook >= Look)
            {
                lastLook = clock.Elapsed;
                long ticks = CompilingThreadTicks();
                if (ticks != worker) (worker, lastCompile) = (ticks, clock.Elapsed);
            }
            if (frames < MinFrames) continue;
            if (!TiersUpAtOnce || clock.Elapsed - lastCompile >= Quiet || clock.Elapsed >= Longest) break;
        }
        return clock.Elapsed;
    }

    /// <summary>
    /// The processor time, in clock ticks, that the runtime's tiered compilation thread (".NET Tiered Compilation Worker") has
    /// taken, from Linux's <c>/proc/self/task</c>; 0 elsewhere, or once the thread has ended (it does when it has had nothing to do).
    /// </summary>
    private static long CompilingThreadTicks()
    {
        if (!OperatingSystem.IsLinux()) return 0;
        long ticks = 0;
        try
        {
            foreach (string task in Directory.EnumerateDirectories("/proc/self/task"))
            {
                if (!File.ReadAllText(Path.Combine(task, "comm")).StartsWith(".NET Tiered", StringComparison.Ordinal)) continue;
                string stat = File.ReadAllText(Path.Combine(task, "stat"));
                // After the name in parentheses: the state is field 3, utime and stime fields 14 and 15.
                string[] fields = stat[(stat.LastIndexOf(')') + 2)..].Split(' ');
                ticks += long.Parse(fields[11], CultureInfo.InvariantCulture) + long.Parse(fields[12], CultureInfo.InvariantCulture);
            }
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or FormatException or IndexOutOfRangeException)
        {
            // A thread that ended while being read, or a /proc unlike Linux's: the JIT's own count still tells.
        }
        return ticks;
    }
}
