using System.Numerics;
using PathTracing.Imaging;
using PathTracing.Rendering;
using PathTracing.Statistics;

namespace PathTracing.Tests.Rendering;

public class ImageComparisonTests
{
    /// <summary>
    /// A render that sees one radiance in every sample (a sky) has no noise, so its blocks are held to the reference's own
    /// precision: Mitsuba adds a pixel's samples in 32-bit floats, and at 16,384 spp its sky of red 0.2 came out 0.19996913,
    /// 1.5e-4 low. That agrees with an exact 0.2 for a reference of 16,384 spp (up to 16,384 float steps, 9.8e-4), and
    /// does not for an exact reference (0 spp: float precision, 1e-6), nor when the reference is 1% off.
    /// </summary>
    [Theory]
    [InlineData(0.19996913f, 16384, true)]
    [InlineData(0.19996913f, 0, false)]
    [InlineData(0.198f, 16384, false)]
    public void A_noiseless_block_is_held_to_the_references_precision(float referenceRed, int referenceSpp, bool agrees)
    {
        const int size = 16, spp = 64;
        var render = new Accumulator(size, size);
        for (int s = 0; s < spp; s++)
        {
            for (int p = 0; p < size * size; p++) render.Add(p, new Vector3(0.2f, 0.25f, 0.3f));
            render.CompleteFrame(1);
        }
        var reference = new Image(size, size);
        for (int y = 0; y < size; y++)
            for (int x = 0; x < size; x++)
                reference[x, y] = new Vector3(referenceRed, 0.25f, 0.3f);
        ComparisonResult result = ImageComparison.Compare(render, reference, referenceSamplesPerPixel: referenceSpp);
        Assert.True(result.Agrees == agrees, result.ToString());
    }
}
