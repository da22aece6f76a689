using PathTracing.Imaging;
using PathTracing.Rendering;

namespace PathTracing.Statistics;

/// <summary>The outcome of comparing a Monte Carlo render with a reference image block by block.</summary>
/// <param name="Scores">How many z-scores there are: blocks times channels.</param>
/// <param name="MeanSquaredZ">The mean of z^2: about 1 when the render and the reference agree.</param>
/// <param name="MaxAbsZ">The largest |z| of any block and channel.</param>
/// <param name="WorstBlock">Where the largest |z| is: block column, block row, channel.</param>
/// <param name="RelativeEnergyError">(render energy - reference energy) / reference energy, over the whole image.</param>
/// <param name="EnergyZ">The largest z-score of a channel's whole-image mean against the reference's.</param>
public sealed record ComparisonResult(int Scores, double MeanSquaredZ, double MaxAbsZ, (int X, int Y, int Channel) WorstBlock,
    double RelativeEnergyError, double EnergyZ, double MaxZThreshold, double MeanSquaredZThreshold)
{
    /// <summary>True when no block is further than <see cref="MaxZThreshold"/> standard errors from the reference and the mean z^2 is below its bound.</summary>
    public bool Agrees => MaxAbsZ < MaxZThreshold && MeanSquaredZ < MeanSquaredZThreshold && EnergyZ < MaxZThreshold;

    public override string ToString() =>
        $"{Scores} block z-scores: mean z^2 {MeanSquaredZ:F3} (bound {MeanSquaredZThreshold:F3}), max |z| {MaxAbsZ:F2} (bound {MaxZThreshold}) at block " +
        $"({WorstBlock.X}, {WorstBlock.Y}) channel {"RGB"[WorstBlock.Channel]}, energy {100 * RelativeEnergyError:+0.00;-0.00}% vs reference (z {EnergyZ:F2})";
}

/// <summary>
/// Compares a render with a converged reference statistically. The image is cut into square blocks;
/// each block's mean, per channel, is compared with the reference's mean by a z-score whose standard
/// error comes from the render's own per-pixel variance (the accumulator's sum of squares). A correct
/// renderer gives z-scores distributed about N(0, 1); a biased one (a dropped cosine, a missing 2 pi)
/// gives z-scores that grow with the square root of the sample count.
/// </summary>
public static class ImageComparison
{
    /// <summary>Blocks whose reference and render means are both below this fraction of the channel's image mean are not scored alone.</summary>
    public const double DarkBlockFraction = 0.01;

    /// <summary>
    /// Compares <paramref name="render"/> with <paramref name="reference"/>, blocks of
    /// <paramref name="blockSize"/> pixels square.
    /// </summary>
    /// <param name="referenceSamplesPerPixel">
    /// The reference is itself a Monte Carlo estimate; its variance is modelled as the render's scaled by
    /// render spp / reference spp (an estimator no worse than ours), added to the render's. 0: exact reference.
    /// </param>
    /// <param name="maxZ">
    /// The bound on any |z|. With about 2,000 scores and Gaussian z, P(max |z| &gt;= 6) is about 4e-6; block means of rare events have heavier tails than Gaussian, so a
    /// correct kernel still fails only rarely by chance; a kernel off by 5% on a 200x200 image
    /// at a few hundred samples per pixel shows |z| in the tens.
    /// </param>
    public static ComparisonResult Compare(Accumulator render, Image reference, int blockSize = 8,
        int referenceSamplesPerPixel = 8192, double maxZ = 6.0)
    {
        if (reference.Width != render.Width || reference.Height != render.Height)
            throw new ArgumentException($"render is {render.Width}x{render.Height} but the reference is {reference.Width}x{reference.Height}");
        Image mean = render.ToImage(), variance = render.VarianceImage();
        double referenceScale = referenceSamplesPerPixel > 0 ? (double)render.SamplesPerPixel / referenceSamplesPerPixel : 0;
        return Compare(mean, variance, reference, blockSize, referenceScale, maxZ, ReferenceRounding(referenceSamplesPerPixel));
    }

    /// <summary>
    /// How far, relative to its value, a reference pixel of <paramref name="samplesPerPixel"/> samples may be off by its
    /// own arithmetic: Mitsuba's film adds up each pixel's samples in 32-bit floats, and a sum of N of them can lose up
    /// to about N float steps, N 2^-24 of its value. Where a pixel sees the same radiance in every sample (a sky, a
    /// light seen directly) that is all the difference there is: at 16,384 spp a sky of red 0.2 came out 0.19996913,
    /// 1.5e-4 low (the bound 9.8e-4), where a render that adds in double precision gives 0.2. At least 1e-6, float
    /// precision, for a reference of few or no samples.
    /// </summary>
    public static double ReferenceRounding(int samplesPerPixel) => Math.Max(1e-6, samplesPerPixel * Math.ScaleB(1.0, -24));

    /// <summary>The same comparison from a mean image and its per-pixel variance of the mean.</summary>
    /// <remarks>
    /// A sample variance misses events too rare to have been drawn: a block in a penumbra, or lit only by
    /// long paths, may show little or no variance while its true mean is not small. Noise varies slowly
    /// across an image, so each block's relative variance is taken as at least that of the least noisy-looking
    /// of its neighbours that saw something: the variance of the block mean is bounded below by
    /// r^2 times the smallest relative variance v / m^2 among the eight neighbouring blocks with m &gt; 0.
    /// </remarks>
    /// <param name="referenceRounding">The relative error the reference's own arithmetic may have (<see cref="ReferenceRounding"/>): the least standard error a block may have, relative to its value.</param>
    public static ComparisonResult Compare(Image mean, Image varianceOfMean, Image reference, int blockSize,
        double referenceVarianceScale, double maxZ, double referenceRounding = 1e-6)
    {
        int blocksX = mean.Width / blockSize, blocksY = mean.Height / blockSize;
        if (blocksX == 0 || blocksY == 0) throw new ArgumentException($"image smaller than one {blockSize}x{blockSize} block");
        double pixelsPerBlock = blockSize * blockSize;
        var m = new double[blocksX, blocksY, 3];
        var r = new double[blocksX, blocksY, 3];
        var v = new double[blocksX, blocksY, 3];
        for (int by = 0; by < blocksY; by++)
            for (int bx = 0; bx < blocksX; bx++)
                for (int y = by * blockSize; y < (by + 1) * blockSize; y++)
                    for (int x = bx * blockSize; x < (bx + 1) * blockSize; x++)
                        for (int c = 0; c < 3; c++)
                        {
                            int i = 3 * (y * mean.Width + x) + c;
                            m[bx, by, c] += mean.Pixels[i] / pixelsPerBlock;
                            r[bx, by, c] += reference.Pixels[i] / pixelsPerBlock;
                            v[bx, by, c] += varianceOfMean.Pixels[i] / (pixelsPerBlock * pixelsPerBlock);
                        }
        var channelMean = new double[3];
        for (int by = 0; by < blocksY; by++)
            for (int bx = 0; bx < blocksX; bx++)
                for (int c = 0; c < 3; c++)
                    channelMean[c] += r[bx, by, c] / (blocksX * blocksY);
        double sumZ2 = 0, maxAbsZ = 0;
        (int, int, int) worst = (0, 0, 0);
        int scores = 0;
        for (int by = 0; by < blocksY; by++)
        {
            for (int bx = 0; bx < blocksX; bx++)
            {
                for (int c = 0; c < 3; c++)
                {
                    // Blocks darker than 1% of the image's mean hold too little energy, and too few events, for a
                    // variance estimated from a few hundred samples; the whole-image energy test covers them.
                    if (r[bx, by, c] < DarkBlockFraction * channelMean[c] && m[bx, by, c] < DarkBlockFraction * channelMean[c]) continue;
                    double relative = double.PositiveInfinity;
                    for (int ny = Math.Max(0, by - 1); ny <= Math.Min(blocksY - 1, by + 1); ny++)
                        for (int nx = Math.Max(0, bx - 1); nx <= Math.Min(blocksX - 1, bx + 1); nx++)
                            if ((nx != bx || ny != by) && m[nx, ny, c] > 0)
                                relative = Math.Min(relative, v[nx, ny, c] / (m[nx, ny, c] * m[nx, ny, c]));
                    double variance = v[bx, by, c];
                    if (double.IsFinite(relative)) variance = Math.Max(variance, relative * r[bx, by, c] * r[bx, by, c]);
                    variance *= 1 + referenceVarianceScale;
                    // A block with no noise at all (empty space, a light seen directly) must match to the reference's precision.
                    double floor = referenceRounding * Math.Max(Math.Abs(r[bx, by, c]), 1e-4);
                    double z = (m[bx, by, c] - r[bx, by, c]) / Math.Sqrt(variance + floor * floor);
                    sumZ2 += z * z;
                    scores++;
                    if (Math.Abs(z) > maxAbsZ)
                    {
                        maxAbsZ = Math.Abs(z);
                        worst = (bx, by, c);
                    }
                }
            }
        }
        double meanZ2 = scores > 0 ? sumZ2 / scores : 0;
        // The whole image's energy per channel: the sum of all block means, with the sum of their variances.
        double energyZ = 0;
        for (int c = 0; c < 3; c++)
        {
            double dm = 0, vm = 0;
            for (int by = 0; by < blocksY; by++)
                for (int bx = 0; bx < blocksX; bx++)
                {
                    dm += m[bx, by, c] - r[bx, by, c];
                    vm += v[bx, by, c] * (1 + referenceVarianceScale);
                }
            double floor = referenceRounding * Math.Max(channelMean[c] * blocksX * blocksY, 1e-4);
            energyZ = Math.Max(energyZ, Math.Abs(dm) / Math.Sqrt(vm + floor * floor));
        }
        // Under agreement, sum z^2 is chi-square with `scores` degrees of freedom: mean 1, standard deviation
        // sqrt(2 / scores). The bound sits 6 such deviations above 1, plus 10% for the heavier-than-Gaussian
        // tails of block means of rare light hits at a few hundred samples.
        double meanZ2Bound = 1.1 + 6 * Math.Sqrt(2.0 / scores);
        double energyError = reference.MeanLuminance() is var e && e > 0 ? mean.MeanLuminance() / e - 1 : 0;
        return new ComparisonResult(scores, meanZ2, maxAbsZ, worst, energyError, energyZ, maxZ, meanZ2Bound);
    }
}
