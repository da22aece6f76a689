using PathTracing.Imaging;
using SixLabors.ImageSharp;
using SixLabors.ImageSharp.PixelFormats;

namespace PathTracing.Rendering.Window;

/// <summary>The P key: the current average as a tone-mapped PNG and a linear PFM, each written completely or not at all.</summary>
public static class ScreenshotWriter
{
    /// <summary>The file name without extension: scene, kernel (or "left-vs-right") and samples per pixel.</summary>
    public static string BaseName(string scene, string kernel, int samplesPerPixel)
    {
        string name = $"{scene}-{kernel}-{samplesPerPixel}spp";
        foreach (char bad in Path.GetInvalidFileNameChars()) name = name.Replace(bad, '_');
        return name;
    }

    /// <summary>Writes <c>folder/baseName.png</c> (exposure and sRGB applied) and <c>folder/baseName.pfm</c> (linear radiance); returns both paths.</summary>
    public static IReadOnlyList<string> Write(string folder, string baseName, PathTracing.Imaging.Image average, float exposure)
    {
        string png = Path.Combine(folder, baseName + ".png"), pfm = Path.Combine(folder, baseName + ".pfm");
        byte[] rgba = ToneMapper.ToRgba8(average, exposure);
        using (var image = SixLabors.ImageSharp.Image.LoadPixelData<Rgba32>(rgba, average.Width, average.Height))
            AtomicFile.Write(png, stream => image.SaveAsPng(stream));
        Pfm.Write(pfm, average);
        return [png, pfm];
    }
}
