using System.Numerics;
using System.Runtime.Intrinsics;
using PathTracing.Imaging;

namespace PathTracing.Rendering;

/// <summary>
/// Progressive rendering (slides 23-27): the running average of every pixel over all frames so far,
/// with the sum of squares beside it so the noise (the standard error of each pixel's mean) can be
/// shown and tested. Sums are kept in double precision, so the average stays exact after 100,000
/// frames. <see cref="Reset"/> starts over, as when the camera moves.
/// </summary>
public sealed class Accumulator
{
    private readonly double[] sum;
    private readonly double[] sumOfSquares;
    private long invalidSamples;

    public Accumulator(int width, int height)
    {
        if (width <= 0 || height <= 0) throw new ArgumentException($"accumulator size {width}x{height} must be positive");
        Width = width;
        Height = height;
        sum = new double[3 * width * height];
        sumOfSquares = new double[3 * width * height];
    }

    public int Width { get; }
    public int Height { get; }
    /// <summary>Samples each pixel has received (frames times samples per frame).</summary>
    public int SamplesPerPixel { get; private set; }
    /// <summary>Samples that were NaN or infinite: they were counted as black. Non-zero means a kernel has a bug.</summary>
    public long InvalidSamples => Interlocked.Read(ref invalidSamples);

    /// <summary>Adds one sample to pixel <paramref name="pixel"/> (y * Width + x). Each pixel is written by one thread at a time.</summary>
    public void Add(int pixel, Vector3 radiance)
    {
        // One test for the three channels: a NaN or infinity has all exponent bits set (as float.IsFinite checks).
        if (Vector128.EqualsAny(radiance.AsVector128() & Vector128.Create(0x7F800000).AsSingle(), Vector128.Create(0x7F800000).AsSingle()))
        {
            Interlocked.Increment(ref invalidSamples);
            return;
        }
        int i = 3 * pixel;
        sum[i] += radiance.X;
        sum[i + 1] += radiance.Y;
        sum[i + 2] += radiance.Z;
        sumOfSquares[i] += (double)radiance.X * radiance.X;
        sumOfSquares[i + 1] += (double)radiance.Y * radiance.Y;
        sumOfSquares[i + 2] += (double)radiance.Z * radiance.Z;
    }

    /// <summary>Marks the end of a frame in which every pixel got <paramref name="samples"/> samples.</summary>
    public void CompleteFrame(int samples) => SamplesPerPixel += samples;

    /// <summary>Forgets everything: the next frame starts a new average.</summary>
    public void Reset()
    {
        Array.Clear(sum);
        Array.Clear(sumOfSquares);
        SamplesPerPixel = 0;
        Interlocked.Exchange(ref invalidSamples, 0);
    }

    /// <summary>The average radiance of pixel (x, y).</summary>
    public Vector3 Average(int x, int y)
    {
        if (SamplesPerPixel == 0) return Vector3.Zero;
        int i = 3 * (y * Width + x);
        double n = SamplesPerPixel;
        return new Vector3((float)(sum[i] / n), (float)(sum[i + 1] / n), (float)(sum[i + 2] / n));
    }

    /// <summary>
    /// The estimated variance of pixel (x, y)'s mean, per channel: the sample variance over n - 1,
    /// divided by n. Its square root is the standard error the noise view shows.
    /// </summary>
    public Vector3 VarianceOfMean(int x, int y)
    {
        int n = SamplesPerPixel;
        if (n < 2) return new Vector3(float.PositiveInfinity);
        int i = 3 * (y * Width + x);
        return new Vector3(Variance(i, n), Variance(i + 1, n), Variance(i + 2, n));
    }

    private float Variance(int i, int n)
    {
        double mean = sum[i] / n;
        double sampleVariance = Math.Max(0, (sumOfSquares[i] - n * mean * mean) / (n - 1));
        return (float)(sampleVariance / n);
    }

    /// <summary>The average image (linear radiance).</summary>
    public Image ToImage() => Map((x, y) => Average(x, y));

    /// <summary>The per-pixel variance of the mean, per channel.</summary>
    public Image VarianceImage() => Map((x, y) => VarianceOfMean(x, y));

    /// <summary>The image's energy: the mean luminance of all pixels' averages.</summary>
    public double MeanRadiance() => MeanRadiance(0, Width);

    /// <summary>
    /// The energy of columns [<paramref name="firstColumn"/>, <paramref name="endColumn"/>) alone: the
    /// window's split screen renders each half into its own accumulator and compares the halves.
    /// </summary>
    public double MeanRadiance(int firstColumn, int endColumn)
    {
        firstColumn = Math.Clamp(firstColumn, 0, Width);
        endColumn = Math.Clamp(endColumn, firstColumn, Width);
        if (SamplesPerPixel == 0 || endColumn == firstColumn) return 0;
        double total = 0;
        for (int y = 0; y < Height; y++)
            for (int i = 3 * (y * Width + firstColumn); i < 3 * (y * Width + endColumn); i += 3)
                total += RTTools.Luminance(sum[i], sum[i + 1], sum[i + 2]);
        return total / SamplesPerPixel / (Height * (endColumn - firstColumn));
    }

    private Image Map(Func<int, int, Vector3> value)
    {
        var image = new Image(Width, Height);
        for (int y = 0; y < Height; y++)
            for (int x = 0; x < Width; x++)
                image[x, y] = value(x, y);
        return image;
    }
}
