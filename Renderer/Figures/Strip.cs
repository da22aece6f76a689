using System.Globalization;
using PathTracing.Rendering.Cli;
using PathTracing.Rendering.Window;
using SixLabors.ImageSharp.Formats.Png;
using SixLabors.ImageSharp.PixelFormats;

namespace PathTracing.Rendering.Figures;

/// <summary>
/// Slides 23 to 26 as one picture: a row per kernel, a column per budget, each render at its own size with its label
/// under it (kernel; time and samples per pixel), drawn with the window's bitmap font (<see cref="BitmapFont"/>), so no
/// font file or text library is needed. A budget the run did not reach (it was stopped) is an empty frame.
/// </summary>
internal static class Strip
{
    private static readonly byte[] Background = [24, 24, 24];

    /// <summary>The strip as RGBA bytes, and its size.</summary>
    public static (byte[] Rgba, int Width, int Height) Compose(string title, IReadOnlyList<KernelSeries> rows, IReadOnlyList<Budget> columns, ImageSize tile)
    {
        int scale = tile.Width >= 320 ? 2 : 1;
        int margin = 4 * scale, line = BitmapFont.LineHeight * scale;
        int label = 2 * line + scale, header = line + 2 * margin;
        int width = margin + columns.Count * (tile.Width + margin);
        int height = header + rows.Count * (tile.Height + label + margin);
        var rgba = new byte[4 * width * height];
        for (int i = 0; i < rgba.Length; i += 4)
            (rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]) = (Background[0], Background[1], Background[2], 255);
        BitmapFont.DrawLine(rgba, width, height, margin + scale, margin, Fit(title, width - 2 * margin, scale), scale);
        for (int row = 0; row < rows.Count; row++)
            for (int column = 0; column < columns.Count; column++)
            {
                int x = margin + column * (tile.Width + margin), y = header + row * (tile.Height + label + margin);
                Tile? picture = rows[row].Tiles.FirstOrDefault(t => t.Budget == columns[column]);
                if (picture is not null) Copy(picture.Rgba, tile, rgba, width, x, y);
                string timing = picture is null ? $"{Label(columns[column])}: not reached"
                    : string.Create(CultureInfo.InvariantCulture, $"{picture.Seconds:0.00} s  {picture.SamplesPerPixel} spp");
                BitmapFont.DrawLine(rgba, width, height, x + scale, y + tile.Height + scale, Fit(rows[row].Kernel, tile.Width, scale), scale);
                BitmapFont.DrawLine(rgba, width, height, x + scale, y + tile.Height + scale + line, Fit(timing, tile.Width, scale), scale);
            }
        return (rgba, width, height);
    }

    /// <summary>Encodes the strip as an 8-bit RGB PNG into <paramref name="stream"/>.</summary>
    public static void WritePng(Stream stream, (byte[] Rgba, int Width, int Height) strip)
    {
        using var png = SixLabors.ImageSharp.Image.LoadPixelData<Rgba32>(strip.Rgba, strip.Width, strip.Height);
        png.Save(stream, new PngEncoder { ColorType = PngColorType.Rgb, BitDepth = PngBitDepth.Bit8, CompressionLevel = PngCompressionLevel.BestCompression });
    }

    /// <summary>A budget as a column's heading: <c>0.5 s</c> or <c>16 spp</c>.</summary>
    public static string Label(Budget budget) => budget.Time is TimeSpan time
        ? string.Create(CultureInfo.InvariantCulture, $"{time.TotalSeconds:0.###} s")
        : string.Create(CultureInfo.InvariantCulture, $"{budget.SamplesPerPixel} spp");

    private static void Copy(byte[] source, ImageSize size, byte[] target, int targetWidth, int x, int y)
    {
        for (int row = 0; row < size.Height; row++)
            Array.Copy(source, 4 * row * size.Width, target, 4 * ((y + row) * targetWidth + x), 4 * size.Width);
    }

    /// <summary><paramref name="text"/>, cut with '..' to what fits in <paramref name="pixels"/> at <paramref name="scale"/>.</summary>
    private static string Fit(string text, int pixels, int scale)
    {
        int fits = Math.Max(0, (pixels - 2 * scale) / (BitmapFont.Advance * scale));
        return text.Length <= fits ? text : fits <= 2 ? text[..fits] : text[..(fits - 2)] + "..";
    }
}
