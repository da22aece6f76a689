using System.Numerics;

namespace PathTracing.Imaging;

/// <summary>A linear RGB float image, rows from top to bottom.</summary>
public sealed class Image
{
    public Image(int width, int height)
    {
        if (width <= 0 || height <= 0) throw new ArgumentException($"image size {width}x{height} must be positive");
        Width = width;
        Height = height;
        Pixels = new float[3 * width * height];
    }

    public int Width { get; }
    public int Height { get; }
    /// <summary>R, G, B of each pixel, row by row from the top.</summary>
    public float[] Pixels { get; }

    public Vector3 this[int x, int y]
    {
        get
        {
            int i = 3 * (y * Width + x);
            return new Vector3(Pixels[i], Pixels[i + 1], Pixels[i + 2]);
        }
        set
        {
            int i = 3 * (y * Width + x);
            Pixels[i] = value.X;
            Pixels[i + 1] = value.Y;
            Pixels[i + 2] = value.Z;
        }
    }

    /// <summary>The mean of every pixel's luminance.</summary>
    public double MeanLuminance()
    {
        double total = 0;
        for (int i = 0; i < Pixels.Length; i += 3) total += RTTools.Luminance(Pixels[i], Pixels[i + 1], Pixels[i + 2]);
        return total / (Width * Height);
    }
}
