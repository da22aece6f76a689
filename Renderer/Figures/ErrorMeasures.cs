using PathTracing.Imaging;
using PathTracing.Rendering.Window;

namespace PathTracing.Rendering.Figures;

/// <summary>
/// How far a render is from its converged reference, as the figures measure it (docs/COMMAND-LINE.md, "figures").
/// </summary>
internal static class ErrorMeasures
{
    /// <summary>The side of the square blocks of <see cref="BlockRelativeRmse"/>, as in the statistical tests (<c>ImageComparison</c>).</summary>
    public const int BlockSize = 8;

    /// <summary>
    /// The relative RMSE, as the window's error plot has it (<see cref="ReferenceImages.RelativeError"/>): the root mean square
    /// of (render - reference) over every pixel and channel, over the reference's root mean square. For an unbiased kernel it
    /// falls as 1/sqrt(samples), until it meets the reference's own noise.
    /// </summary>
    public static double? RelativeRmse(Accumulator render, Image reference) => ReferenceImages.RelativeError(render, reference);

    /// <summary>
    /// blockRelRMSE: the same, of the means of 8x8 blocks: the image is cut into whole 8x8 blocks (a last partial row or
    /// column of blocks is left out), each block's mean per channel is taken in render and reference, and the root mean
    /// square of their difference over all blocks and channels is divided by the root mean square of the reference's block
    /// means. Averaging 64 pixels divides the noise's variance by about 64 and leaves a bias as it is, so it shows how far
    /// the picture is off at the scale of its shapes rather than of its grain. Null before the first sample or for an image
    /// smaller than one block.
    /// </summary>
    public static double? BlockRelativeRmse(Accumulator render, Image reference)
    {
        if (render.SamplesPerPixel == 0 || render.Width != reference.Width || render.Height != reference.Height) return null;
        int blocksX = render.Width / BlockSize, blocksY = render.Height / BlockSize;
        if (blocksX == 0 || blocksY == 0) return null;
        double difference = 0, magnitude = 0;
        for (int by = 0; by < blocksY; by++)
            for (int bx = 0; bx < blocksX; bx++)
            {
                double[] mean = new double[3], expected = new double[3];
                for (int y = by * BlockSize; y < (by + 1) * BlockSize; y++)
                    for (int x = bx * BlockSize; x < (bx + 1) * BlockSize; x++)
                    {
                        System.Numerics.Vector3 a = render.Average(x, y), r = reference[x, y];
                        (mean[0], mean[1], mean[2]) = (mean[0] + a.X, mean[1] + a.Y, mean[2] + a.Z);
                        (expected[0], expected[1], expected[2]) = (expected[0] + r.X, expected[1] + r.Y, expected[2] + r.Z);
                    }
                for (int c = 0; c < 3; c++)
                {
                    double d = (mean[c] - expected[c]) / (BlockSize * BlockSize), r = expected[c] / (BlockSize * BlockSize);
                    difference += d * d;
                    magnitude += r * r;
                }
            }
        return magnitude > 0 ? Math.Sqrt(difference / magnitude) : null;
    }

    /// <summary>
    /// The variance of one sample, averaged over every pixel and channel: what a kernel's noise costs, whatever the samples
    /// taken. Method 2's over Method 1's is slide 27's comparison: at equal samples, the ratio of their squared errors.
    /// </summary>
    public static double VariancePerSample(Accumulator render)
    {
        if (render.SamplesPerPixel < 2) return double.NaN;
        double total = 0;
        for (int y = 0; y < render.Height; y++)
            for (int x = 0; x < render.Width; x++)
            {
                System.Numerics.Vector3 v = render.VarianceOfMean(x, y);
                total += ((double)v.X + v.Y + v.Z) * render.SamplesPerPixel;
            }
        return total / (3.0 * render.Width * render.Height);
    }
}
