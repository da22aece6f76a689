using System.Globalization;
using PathTracing.Rendering.Window;

namespace PathTracing.Rendering.Figures;

/// <summary>What the figures say in words: the plots' captions and the lines printed when they are done.</summary>
internal static class FigureReport
{
    /// <summary>One caption line per reference: what it is, and which kernels are measured against it.</summary>
    public static IReadOnlyList<string> References(IReadOnlyList<KernelSeries> series)
    {
        var lines = new List<string>();
        foreach (var group in series.GroupBy(s => s.Reference?.Description ?? ""))
        {
            string kernels = string.Join(", ", group.Select(s => s.Kernel));
            string light = ReferenceImages.EstimateOf(group.First().Kernel) switch
            {
                LightEstimate.DirectLight => "direct light",
                LightEstimate.FullLight => "all light",
                _ => "",
            };
            lines.Add(group.Key.Length == 0 ? $"{kernels}: no reference, no error" : $"{kernels} against {light}: {group.Key}");
        }
        return lines;
    }

    /// <summary>
    /// Slide 27's comparison: the variance of one sample of Method 2 over one of Method 1 (both from their own renders),
    /// which is the ratio of their squared errors at equal samples; null unless both were rendered.
    /// </summary>
    public static double? VarianceRatio(IReadOnlyList<KernelSeries> series)
    {
        KernelSeries? one = series.FirstOrDefault(s => s.Kernel == "method1"), two = series.FirstOrDefault(s => s.Kernel == "method2");
        if (one is null || two is null || !(one.VariancePerSample > 0) || !double.IsFinite(two.VariancePerSample)) return null;
        return two.VariancePerSample / one.VariancePerSample;
    }

    /// <summary>The caption line of <see cref="VarianceRatio"/>.</summary>
    public static string VarianceLine(double ratio) => string.Create(CultureInfo.InvariantCulture,
        $"Method 2 / Method 1 variance per sample, measured: {ratio:0.####} (1/{1 / ratio:0.#}): at equal samples Method 2's error is {Math.Sqrt(ratio):0.###} of Method 1's");

    /// <summary>
    /// <c>pathtracer.nee</c>'s errors at Mitsuba's times, interpolated in log-log between its points (only inside the times
    /// this run measured): its blockRelRMSE and its relative RMSE, beside Mitsuba's blockRelRMSE.
    /// </summary>
    public static IEnumerable<(double Seconds, double? Block, double? Pixel, double Theirs)> EqualTime(KernelSeries nee, MitsubaTimings mitsuba)
    {
        foreach ((double seconds, double theirs) in mitsuba.Points)
            yield return (seconds, At(nee, seconds, p => p.BlockRelativeRmse), At(nee, seconds, p => p.RelativeRmse), theirs);
    }

    private static double? At(KernelSeries series, double seconds, Func<FigurePoint, double?> error)
    {
        var points = series.Points.Where(p => error(p) > 0 && p.Seconds > 0).Select(p => (p.Seconds, Value: error(p)!.Value)).OrderBy(p => p.Seconds).ToArray();
        for (int i = 0; i + 1 < points.Length; i++)
        {
            if (seconds < points[i].Seconds || seconds > points[i + 1].Seconds) continue;
            double t = Math.Log(seconds / points[i].Seconds) / Math.Log(points[i + 1].Seconds / points[i].Seconds);
            return Math.Exp(Math.Log(points[i].Value) + t * Math.Log(points[i + 1].Value / points[i].Value));
        }
        return null;
    }

    /// <summary>A kernel's lines for stdout: its warm-up, then each budget's samples, time, errors and energy.</summary>
    public static void WriteSeries(TextWriter writer, KernelSeries series)
    {
        writer.WriteLine(string.Create(CultureInfo.InvariantCulture, $"{series.Kernel}  (warmed up {series.Warmup.TotalSeconds:0.00} s before the clock)"));
        foreach (FigurePoint point in series.Points.Where(p => p.Budget is not null))
            writer.WriteLine(string.Create(CultureInfo.InvariantCulture,
                $"  {Strip.Label(point.Budget!.Value),-9} {point.SamplesPerPixel,7} spp  {point.Seconds,7:0.00} s  " +
                $"rel. RMSE {Text(point.RelativeRmse)}  blockRelRMSE {Text(point.BlockRelativeRmse)}  energy {point.Energy:G6}"));
    }

    private static string Text(double? value) => value is double v ? v.ToString("0.00000", CultureInfo.InvariantCulture) : "-";
}
