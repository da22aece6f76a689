using System.Diagnostics;
using PathTracing.Kernels;

namespace PathTracing.Rendering.Cli;

/// <summary>When a headless render stops: after <see cref="SamplesPerPixel"/> samples, after <see cref="Time"/>, or whichever comes first.</summary>
/// <param name="SamplesPerPixel">Total samples per pixel, or null for no limit (then <see cref="Time"/> is set).</param>
/// <param name="Time">Wall time after which no new frame starts, or null for no limit.</param>
/// <param name="SamplesPerFrame">Samples each pixel gets per frame (the slides take one).</param>
/// <param name="Seed">The seed of every random stream.</param>
/// <param name="Threads">Threads to render with; null for all cores.</param>
internal sealed record RenderPlan(int? SamplesPerPixel, TimeSpan? Time, int SamplesPerFrame, uint Seed, int? Threads);

/// <summary>What a headless render did: the accumulated image, the rays traced, how long it took, and whether Ctrl+C cut it short.</summary>
internal sealed record RenderOutcome(Accumulator Accumulator, long Rays, TimeSpan Elapsed, int Frames, bool Interrupted);

/// <summary>
/// The progressive loop of slides 23-27 without a window: whole frames into one accumulator until the
/// plan's samples or time are reached, at least one frame. Ctrl+C is only looked at between frames,
/// so what was accumulated is a complete image and can still be written.
/// </summary>
internal static class ProgressiveRender
{
    public static RenderOutcome Run(IKernel kernel, ImageSize size, RenderPlan plan, IProgressDisplay display, string title,
        CancellationToken cancel)
    {
        if (plan.SamplesPerPixel is null && plan.Time is null) throw new ArgumentException("a render needs a sample count or a time");
        var accumulator = new Accumulator(size.Width, size.Height);
        var clock = Stopwatch.StartNew();
        long rays = 0;
        int frames = 0;
        bool interrupted = false;
        display.Run(title, report =>
        {
            while (true)
            {
                int samples = plan.SamplesPerFrame;
                if (plan.SamplesPerPixel is int target) samples = Math.Min(samples, target - accumulator.SamplesPerPixel);
                var settings = new RenderSettings { Seed = plan.Seed, SamplesPerFrame = samples, MaxThreads = plan.Threads ?? -1 };
                rays += FrameRenderer.RenderFrame(kernel, kernel.Scene.Camera, accumulator, settings);
                frames++;
                double fraction = Fraction(plan, accumulator.SamplesPerPixel, clock.Elapsed);
                report(fraction, Status(accumulator.SamplesPerPixel, rays, clock.Elapsed));
                if (fraction >= 1) break;
                if (cancel.IsCancellationRequested)
                {
                    interrupted = true;
                    break;
                }
            }
            return frames;
        });
        return new RenderOutcome(accumulator, rays, clock.Elapsed, frames, interrupted);
    }

    /// <summary>How much of the plan is done: the larger of the samples' and the time's share.</summary>
    private static double Fraction(RenderPlan plan, int samplesPerPixel, TimeSpan elapsed)
    {
        double bySamples = plan.SamplesPerPixel is int target ? (double)samplesPerPixel / target : 0;
        double byTime = plan.Time is TimeSpan time ? elapsed / time : 0;
        return Math.Max(bySamples, byTime);
    }

    /// <summary>The progress line's status: samples per pixel and speed so far.</summary>
    public static string Status(int samplesPerPixel, long rays, TimeSpan elapsed) =>
        $"{samplesPerPixel} spp, {MegaRaysPerSecond(rays, elapsed):F1} Mrays/s";

    /// <summary>Millions of rays per second, 0 before any time has passed.</summary>
    public static double MegaRaysPerSecond(long rays, TimeSpan elapsed) =>
        elapsed > TimeSpan.Zero ? rays / elapsed.TotalSeconds / 1e6 : 0;
}
