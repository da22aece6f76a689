using SixLabors.ImageSharp.Formats.Png;
using SixLabors.ImageSharp.PixelFormats;
using PathTracing.Imaging;

namespace PathTracing.Rendering.Cli;

/// <summary>
/// Writes a rendered image as an 8-bit sRGB PNG: the framework's <see cref="ToneMapper"/> (exposure,
/// clamp, sRGB) makes the bytes, ImageSharp encodes them. The framework itself knows no image library.
/// </summary>
internal static class PngFile
{
    /// <summary>Encodes <paramref name="image"/> tone mapped with <paramref name="exposure"/> into <paramref name="stream"/>.</summary>
    public static void Write(Stream stream, Image image, float exposure)
    {
        byte[] rgba = ToneMapper.ToRgba8(image, exposure);
        using var png = SixLabors.ImageSharp.Image.LoadPixelData<Rgba32>(rgba, image.Width, image.Height);
        png.Save(stream, new PngEncoder { ColorType = PngColorType.Rgb, BitDepth = PngBitDepth.Bit8 });
    }
}
