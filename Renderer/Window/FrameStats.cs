using System.Globalization;

namespace PathTracing.Rendering.Window;

/// <summary>
/// The readouts of one displayed frame: what the room must see to follow a convergence demo. Elapsed
/// time counts rendering only (not pauses), so two kernels' times to the same energy compare fairly.
/// </summary>
/// <param name="Scene">The scene's name.</param>
/// <param name="Kernel">The kernel, or "left | right" in the split screen.</param>
/// <param name="SamplesPerPixel">Samples each pixel has averaged since the last reset.</param>
/// <param name="SamplesPerFrame">Samples per pixel added by each frame (1..16).</param>
/// <param name="ElapsedSeconds">Rendering time since the last reset.</param>
/// <param name="MillisecondsPerFrame">Mean rendering time of a frame since the last reset.</param>
/// <param name="MegaRaysPerSecond">Rays traced (primary, bounce and shadow) per second of rendering, in millions.</param>
/// <param name="Energy">Mean radiance of the image (Accumulator.MeanRadiance); of the left kernel's whole image in the split screen.</param>
/// <param name="RightEnergy">Mean radiance of the right kernel's whole image in the split screen, else null.</param>
/// <param name="Exposure">The display exposure (a factor on radiance before sRGB).</param>
/// <param name="Paused">True while paused.</param>
/// <param name="Error">Relative error of the image (of the left kernel in the split screen) against the scene's reference, or null without one.</param>
/// <param name="RightError">The same for the split screen's right kernel.</param>
public sealed record FrameStats(string Scene, string Kernel, int SamplesPerPixel, int SamplesPerFrame, double ElapsedSeconds,
    double MillisecondsPerFrame, double MegaRaysPerSecond, double Energy, double? RightEnergy, float Exposure, bool Paused,
    double? Error = null, double? RightError = null)
{
    /// <summary>The readouts as short items, for the title bar (joined) and the overlay (wrapped).</summary>
    public IEnumerable<string> Items()
    {
        var c = CultureInfo.InvariantCulture;
        yield return $"{Scene} {Kernel}";
        yield return string.Create(c, $"{SamplesPerPixel} spp (+{SamplesPerFrame}/frame)");
        yield return string.Create(c, $"{ElapsedSeconds:F1} s");
        yield return string.Create(c, $"{MillisecondsPerFrame:F1} ms/frame");
        yield return string.Create(c, $"{MegaRaysPerSecond:F2} Mrays/s");
        yield return RightEnergy is double right
            ? string.Create(c, $"energy {Energy:F4} | {right:F4}")
            : string.Create(c, $"energy {Energy:F4}");
        if (Error is not null || RightError is not null)
            yield return RightEnergy is null ? $"error {Percent(Error)}" : $"error {Percent(Error)} | {Percent(RightError)}";
        yield return string.Create(c, $"exposure {Exposure:0.###}");
        if (Paused) yield return "PAUSED";
    }

    /// <summary>A relative error as a percentage, "-" where there is none.</summary>
    private static string Percent(double? error) => error is double e ? string.Create(CultureInfo.InvariantCulture, $"{100 * e:0.0#}%") : "-";

    public override string ToString() => string.Join("  ", Items());
}
