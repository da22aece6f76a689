using System.Diagnostics;
using System.Globalization;
using PathTracing.Imaging;
using PathTracing.Kernels;
using PathTracing.Rendering.Cli;

namespace PathTracing.Rendering.Figures;

/// <summary>
/// One kernel's row of the figures: slides 23-27's progressive rendering, one sample per pixel per frame into one
/// accumulator, from a warm start (<see cref="Warmup"/>) until the last budget. After the frame that reaches a budget (the
/// one running when its time runs out, as <c>render --time</c> has it) the average becomes a picture of the strip and a
/// point of the plots; at every power of two samples per pixel in between, a point only. The clock counts the frames
/// alone, not the measurements, so the seconds are the algorithm's.
/// </summary>
internal static class SeriesRenderer
{
    /// <summary>
    /// Renders <paramref name="kernelName"/> on <paramref name="scene"/> through <paramref name="budgets"/> (in increasing order),
    /// measuring against <paramref name="reference"/> where there is one; stops after the current frame when <paramref name="cancel"/> is set.
    /// </summary>
    public static KernelSeries Run(string kernelName, Scene scene, ImageSize size, IReadOnlyList<Budget> budgets, RenderSettings settings,
        FigureReference? reference, float exposure, Action<double, string> report, CancellationToken cancel)
    {
        TimeSpan warmup = Warmup.Run(kernelName, scene, size, settings, Rehearse(exposure, report));
        IKernel kernel = SceneSetup.CreateKernel(kernelName, scene);
        var accumulator = new Accumulator(size.Width, size.Height);
        var points = new List<FigurePoint>();
        var tiles = new List<Tile>();
        RenderSettings frame = settings with { SamplesPerFrame = 1 };
        var clock = new Stopwatch();
        int next = 0, nextPowerOfTwo = 1;
        double? error = null;
        while (next < budgets.Count && !cancel.IsCancellationRequested)
        {
            clock.Start();
            FrameRenderer.RenderFrame(kernel, scene.Camera, accumulator, frame);
            clock.Stop();
            int spp = accumulator.SamplesPerPixel;
            bool powerOfTwo = spp == nextPowerOfTwo;
            if (powerOfTwo) nextPowerOfTwo *= 2;
            var reached = new List<Budget>();
            while (next < budgets.Count && Reached(budgets[next], spp, clock.Elapsed)) reached.Add(budgets[next++]);
            if (powerOfTwo || reached.Count > 0)
            {
                double seconds = clock.Elapsed.TotalSeconds, energy = accumulator.MeanRadiance();
                double? block = null;
                if (reference is not null)
                {
                    error = ErrorMeasures.RelativeRmse(accumulator, reference.Image);
                    block = ErrorMeasures.BlockRelativeRmse(accumulator, reference.Image);
                }
                if (reached.Count == 0) points.Add(new FigurePoint(kernelName, null, spp, seconds, error, block, energy));
                byte[]? rgba = reached.Count > 0 ? ToneMapper.ToRgba8(accumulator.ToImage(), exposure) : null;
                foreach (Budget budget in reached)
                {
                    points.Add(new FigurePoint(kernelName, budget, spp, seconds, error, block, energy));
                    tiles.Add(new Tile(kernelName, budget, spp, seconds, rgba!));
                }
            }
            report(Fraction(budgets[^1], spp, clock.Elapsed), Status(spp, clock.Elapsed, error));
        }
        return new KernelSeries(kernelName, points, tiles, ErrorMeasures.VariancePerSample(accumulator), warmup, reference);
    }

    /// <summary>What the loop does between frames, on the warm-up's small accumulator (against a grey reference of its size), so it is compiled before the clock.</summary>
    private static Action<Accumulator> Rehearse(float exposure, Action<double, string> report)
    {
        Image? grey = null;
        return accumulator =>
        {
            grey ??= Grey(accumulator.Width, accumulator.Height);
            double? error = ErrorMeasures.RelativeRmse(accumulator, grey);
            ErrorMeasures.BlockRelativeRmse(accumulator, grey);
            accumulator.MeanRadiance();
            ToneMapper.ToRgba8(accumulator.ToImage(), exposure);
            report(0, Status(accumulator.SamplesPerPixel, TimeSpan.Zero, error).Length > 0 ? "warming up" : "");
        };
    }

    private static Image Grey(int width, int height)
    {
        var image = new Image(width, height);
        Array.Fill(image.Pixels, 0.5f);
        return image;
    }

    private static bool Reached(Budget budget, int spp, TimeSpan elapsed) =>
        budget.Time is TimeSpan time ? elapsed >= time : spp >= budget.SamplesPerPixel;

    private static double Fraction(Budget last, int spp, TimeSpan elapsed) =>
        last.Time is TimeSpan time ? elapsed / time : (double)spp / last.SamplesPerPixel!.Value;

    private static string Status(int spp, TimeSpan elapsed, double? error) => string.Create(CultureInfo.InvariantCulture,
        $"{spp} spp, {elapsed.TotalSeconds:0.00} s{(error is double e ? $", rel. RMSE {e:0.0000}" : "")}");
}
