using PathTracing.Rendering;

namespace PathTracing.Tests.Rendering;

/// <summary>The mean of one channel over a whole image, and its standard error, for tests whose every pixel has the same expected value.</summary>
internal static class PooledMean
{
    /// <summary>
    /// The mean of <paramref name="channel"/> over all pixels' averages, and its standard error: the square root of the summed
    /// per-pixel variances of the mean, over the pixel count (pixels are independent).
    /// </summary>
    public static (double Mean, double StandardError) Of(Accumulator image, int channel)
    {
        double sum = 0, variance = 0;
        for (int y = 0; y < image.Height; y++)
        {
            for (int x = 0; x < image.Width; x++)
            {
                sum += image.Average(x, y)[channel];
                variance += image.VarianceOfMean(x, y)[channel];
            }
        }
        int pixels = image.Width * image.Height;
        return (sum / pixels, Math.Sqrt(variance) / pixels);
    }
}
