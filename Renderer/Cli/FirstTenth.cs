using System.Diagnostics;
using System.Globalization;
using PathTracing.Kernels;

namespace PathTracing.Rendering.Cli;

/// <summary>
/// A kernel's speed over the first tenth of a second of rendering, as <c>render --time 0.1s</c> and the lecture's first
/// picture get it: after the <see cref="Warmup"/> that they do too, whole frames until 0.1 s has passed. <c>bench</c>
/// prints it beside the steady state it measures afterwards.
/// </summary>
internal sealed record FirstTenth(string Kernel, TimeSpan WarmupTime, int Frames, long Rays, TimeSpan Elapsed, TimeSpan CpuTime, int Threads)
{
    public static readonly TimeSpan Duration = TimeSpan.FromSeconds(0.1);

    public double RaysPerSecond => Rays / Elapsed.TotalSeconds;

    /// <summary>Per core, counting only the processor time the process had (<see cref="BenchResult.RaysPerCpuSecond"/>).</summary>
    public double RaysPerCpuSecond => CpuTime > TimeSpan.Zero ? Rays / CpuTime.TotalSeconds : double.NaN;

    /// <summary>Warms <paramref name="kernel"/> up, then renders whole frames into <paramref name="accumulator"/> until 0.1 s has passed.</summary>
    public static FirstTenth Measure(IKernel kernel, string name, Accumulator accumulator, RenderSettings settings, int threads)
    {
        TimeSpan warmup = Warmup.Run(name, kernel.Scene, new ImageSize(accumulator.Width, accumulator.Height), settings);
        TimeSpan cpuBefore = Process.GetCurrentProcess().TotalProcessorTime;
        var clock = Stopwatch.StartNew();
        long rays = 0;
        int frames = 0;
        do
        {
            rays += FrameRenderer.RenderFrame(kernel, kernel.Scene.Camera, accumulator, settings);
            frames++;
        }
        while (clock.Elapsed < Duration);
        TimeSpan elapsed = clock.Elapsed, cpu = Process.GetCurrentProcess().TotalProcessorTime - cpuBefore;
        return new FirstTenth(name, warmup, frames, rays, elapsed, cpu, threads);
    }

    /// <summary>One line per kernel under <c>bench</c>'s table: the first tenth's Mrays/s and its share of the steady state's.</summary>
    public static void WriteLines(TextWriter writer, IReadOnlyList<FirstTenth> firsts, IReadOnlyList<BenchResult> steady)
    {
        foreach (FirstTenth first in firsts)
        {
            BenchResult? result = steady.FirstOrDefault(r => r.Kernel == first.Kernel);
            if (result is null) continue;
            writer.WriteLine(string.Create(CultureInfo.InvariantCulture,
                $"first 0.1 s  {first.Kernel}: {first.Frames} frames in {first.Elapsed.TotalSeconds:0.000} s, " +
                $"{first.RaysPerSecond / 1e6:0.00} Mrays/s = {first.RaysPerSecond / result.RaysPerSecond:0%} of the steady state's " +
                $"({first.RaysPerCpuSecond / 1e6:0.00} Mrays/CPU-s = {first.RaysPerCpuSecond / result.RaysPerCpuSecond:0%}), " +
                $"after a {first.WarmupTime.TotalSeconds:0.000} s warm-up before the clock"));
        }
    }
}
