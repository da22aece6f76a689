using System.Globalization;
using PathTracing.Imaging;

namespace PathTracing.Rendering.Figures;

/// <summary>One column of the strip: a rendering time (the slides' 0.1, 0.5, 2 and 30 s) or a number of samples per pixel.</summary>
internal readonly record struct Budget(TimeSpan? Time, int? SamplesPerPixel)
{
    public static Budget OfTime(TimeSpan time) => new(time, null);

    public static Budget OfSamples(int samplesPerPixel) => new(null, samplesPerPixel);

    /// <summary>For the CSV: <c>0.5s</c> or <c>16spp</c>.</summary>
    public override string ToString() => Time is TimeSpan time
        ? string.Create(CultureInfo.InvariantCulture, $"{time.TotalSeconds:0.###}s")
        : string.Create(CultureInfo.InvariantCulture, $"{SamplesPerPixel}spp");
}

/// <summary>
/// One measurement of a kernel's running average: after each budget, and at every power of two samples per pixel
/// between them (the plots' lines). <paramref name="Seconds"/> is rendering time only: the warm-up and the
/// measurements themselves are not counted.
/// </summary>
internal sealed record FigurePoint(string Kernel, Budget? Budget, int SamplesPerPixel, double Seconds, double? RelativeRmse,
    double? BlockRelativeRmse, double Energy);

/// <summary>One picture of the strip: the kernel's average at a budget, tone mapped (RGBA, the render's size).</summary>
internal sealed record Tile(string Kernel, Budget Budget, int SamplesPerPixel, double Seconds, byte[] Rgba);

/// <summary>
/// The converged image a kernel's error is measured against, and what it is for the captions: Mitsuba's render of the scene,
/// or a long render of this framework's own, cached (<see cref="FigureReferences"/>).
/// </summary>
internal sealed record FigureReference(Image Image, string Description);

/// <summary>What one kernel's run gave: its points, its pictures, its variance per sample, and how long it warmed up first.</summary>
internal sealed record KernelSeries(string Kernel, IReadOnlyList<FigurePoint> Points, IReadOnlyList<Tile> Tiles,
    double VariancePerSample, TimeSpan Warmup, FigureReference? Reference);

/// <summary>
/// Mitsuba 3's own error against time on a scene, measured elsewhere and kept beside its reference image
/// (<c>cbox-boxes.path.times.csv</c>): the reference line of the error plot and the CSV.
/// </summary>
internal sealed record MitsubaTimings(string Label, string Source, IReadOnlyList<(double Seconds, double BlockRelativeRmse)> Points);
