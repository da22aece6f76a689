using System.Globalization;
using System.Numerics;
using PathTracing.Imaging;

namespace PathTracing.Rendering.Window;

/// <summary>
/// The noise view (V): each pixel's standard error of the mean as a heat map, black (0), red, yellow,
/// white (<see cref="WhiteAt"/> or more), and a marker colour where there is no estimate of it yet: no
/// samples, or a single sample that found light (one sample has no spread to measure). A pixel whose one
/// sample found nothing shows black, as it would after any number of samples that find nothing. The
/// legend drawn at the bottom left says all this on screen.
/// </summary>
internal static class NoiseHeatMap
{
    /// <summary>The marker of "no estimate": a blue that the black-red-yellow-white scale never shows.</summary>
    public static readonly (byte R, byte G, byte B) NoEstimate = (40, 110, 255);
    public const string NoEstimateName = "blue";

    /// <summary>The standard error shown white at <paramref name="exposure"/> (the scale follows the exposure, as the image does).</summary>
    public static float WhiteAt(float exposure) => 1 / (LiveSession.NoiseViewScale * exposure);

    /// <summary>True when pixel (x, y) has no standard error yet: no samples, or one sample with light in it.</summary>
    public static bool HasNoEstimate(Accumulator source, int x, int y) =>
        source.SamplesPerPixel == 0 || (source.SamplesPerPixel == 1 && source.Average(x, y) != Vector3.Zero);

    /// <summary>Writes pixel (x, y)'s colour in the noise view to rgb[0..3].</summary>
    public static void Pixel(Accumulator source, int x, int y, float exposure, Span<byte> rgb)
    {
        if (HasNoEstimate(source, x, y))
        {
            (rgb[0], rgb[1], rgb[2]) = NoEstimate;
            return;
        }
        // One sample that found nothing: no light seen, no noise seen (the variance of one sample is undefined).
        float standardError = source.SamplesPerPixel < 2 ? 0 : RTTools.Luminance(Vector3.SquareRoot(source.VarianceOfMean(x, y)));
        Vector3 heat = ToneMapper.Heat(LiveSession.NoiseViewScale * exposure * standardError);
        rgb[0] = (byte)(heat.X * 255 + 0.5f);
        rgb[1] = (byte)(heat.Y * 255 + 0.5f);
        rgb[2] = (byte)(heat.Z * 255 + 0.5f);
    }

    /// <summary>The overlay's line saying that this is the noise view and what its colours mean.</summary>
    public static string Caption(float exposure) =>
        $"noise view (V): standard error, black 0 .. white {Format(WhiteAt(exposure))}; {NoEstimateName}: no estimate (< 2 samples)";

    /// <summary>The legend's texts: the bar's two ends and the marker's name.</summary>
    public static (string Low, string High, string Marker) Labels(float exposure) =>
        ("0", Format(WhiteAt(exposure)), "no estimate");

    private static string Format(float value) => value.ToString("0.###", CultureInfo.InvariantCulture);

    /// <summary>
    /// Draws the legend in the bottom-left corner, above the split screen's labels: the colour bar from 0 to
    /// <see cref="WhiteAt"/> with its end values, and the marker colour named.
    /// </summary>
    public static void DrawLegend(DisplayFrame frame, float exposure, int scale)
    {
        int glyph = BitmapFont.GlyphHeight * scale;
        (string low, string high, string marker) = Labels(exposure);
        ((int barLeft, int barTop), (int markerLeft, int markerTop), int barWidth) = Layout(frame.Height, scale);
        BitmapFont.DrawLine(frame.Rgba, frame.Width, frame.Height, markerLeft, barTop, low, scale);
        for (int i = 0; i < barWidth; i++)
        {
            Vector3 heat = ToneMapper.Heat(i / (float)(barWidth - 1));
            Fill(frame, barLeft + i, barTop, 1, glyph, ((byte)(heat.X * 255 + 0.5f), (byte)(heat.Y * 255 + 0.5f), (byte)(heat.Z * 255 + 0.5f)));
        }
        BitmapFont.DrawLine(frame.Rgba, frame.Width, frame.Height, barLeft + barWidth + BitmapFont.Advance * scale, barTop, high, scale);
        Fill(frame, markerLeft, markerTop, BitmapFont.GlyphWidth * scale, glyph, NoEstimate);
        BitmapFont.DrawLine(frame.Rgba, frame.Width, frame.Height, markerLeft + BitmapFont.Advance * scale * 2, markerTop, marker, scale);
    }

    /// <summary>
    /// Where <see cref="DrawLegend"/> puts the bar's first pixel and the marker's swatch, above the split screen's
    /// labels: the marker one line up from the bottom margin, the bar a line above it, after the low end's label.
    /// </summary>
    public static ((int X, int Y) Bar, (int X, int Y) Marker, int BarWidth) Layout(int frameHeight, int scale)
    {
        int margin = 3 * scale, lineHeight = BitmapFont.LineHeight * scale, glyph = BitmapFont.GlyphHeight * scale;
        int markerTop = frameHeight - margin - glyph - lineHeight;
        return ((margin + BitmapFont.Measure(Labels(1).Low + " ", scale), markerTop - lineHeight), (margin, markerTop), 48 * scale);
    }

    private static void Fill(DisplayFrame frame, int left, int top, int w, int h, (byte R, byte G, byte B) colour)
    {
        for (int y = Math.Max(0, top); y < Math.Min(frame.Height, top + h); y++)
            for (int x = Math.Max(0, left); x < Math.Min(frame.Width, left + w); x++)
            {
                int i = 4 * (y * frame.Width + x);
                (frame.Rgba[i], frame.Rgba[i + 1], frame.Rgba[i + 2]) = colour;
            }
    }
}
