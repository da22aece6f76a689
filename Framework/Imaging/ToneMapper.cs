using System.Numerics;

namespace PathTracing.Imaging;

/// <summary>From linear radiance to display pixels: multiply by the exposure, clamp to [0, 1], encode as sRGB.</summary>
public static class ToneMapper
{
    /// <summary>The sRGB transfer function for a linear value in [0, 1].</summary>
    public static float LinearToSrgb(float linear)
    {
        if (!(linear > 0)) return 0; // also maps NaN to black
        if (linear >= 1) return 1;
        return linear <= 0.0031308f ? 12.92f * linear : 1.055f * MathF.Pow(linear, 1 / 2.4f) - 0.055f;
    }

    /// <summary>One 8-bit display value of a linear value scaled by <paramref name="exposure"/> (round to nearest).</summary>
    public static byte ToByte(float linear, float exposure) => (byte)(LinearToSrgb(linear * exposure) * 255f + 0.5f);

    /// <summary>The image as 8-bit RGBA, rows from the top, alpha 255.</summary>
    public static byte[] ToRgba8(Image image, float exposure = 1f)
    {
        var rgba = new byte[4 * image.Width * image.Height];
        ToRgba8(image.Pixels, rgba, exposure);
        return rgba;
    }

    /// <summary>Tone maps linear RGB triples into RGBA bytes (the window's upload buffer).</summary>
    public static void ToRgba8(ReadOnlySpan<float> rgb, Span<byte> rgba, float exposure)
    {
        int pixels = rgb.Length / 3;
        for (int p = 0; p < pixels; p++)
        {
            rgba[4 * p] = ToByte(rgb[3 * p], exposure);
            rgba[4 * p + 1] = ToByte(rgb[3 * p + 1], exposure);
            rgba[4 * p + 2] = ToByte(rgb[3 * p + 2], exposure);
            rgba[4 * p + 3] = 255;
        }
    }

    /// <summary>A heat map colour (black, red, yellow, white) for a value in [0, 1]: the window's noise view.</summary>
    public static Vector3 Heat(float t)
    {
        t = Math.Clamp(float.IsNaN(t) ? 1 : t, 0, 1);
        return new Vector3(Math.Clamp(3 * t, 0, 1), Math.Clamp(3 * t - 1, 0, 1), Math.Clamp(3 * t - 2, 0, 1));
    }
}
