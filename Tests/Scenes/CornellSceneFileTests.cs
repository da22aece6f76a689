using PathTracing.Rendering;
using PathTracing.Scenes;
using Xunit;

namespace PathTracing.Tests.Scenes;

/// <summary>
/// cbox-boxes.xml, loaded, and the built-in C# <c>cornell</c> scene (the same box written in code) render
/// the same image: two renders with different seeds, compared block by block with both renders' variances.
/// </summary>
[Trait("Category", "Reference")]
public sealed class CornellSceneFileTests(ITestOutputHelper output)
{
    [Fact]
    public void Loaded_cbox_boxes_renders_the_same_image_as_the_built_in_cornell_scene()
    {
        Scene loaded = SceneFiles.Load("cbox-boxes.xml");
        Scene builtIn = SceneLibrary.Load("cornell");
        Assert.Equal((builtIn.DefaultWidth, builtIn.DefaultHeight), (loaded.DefaultWidth, loaded.DefaultHeight));
        Assert.Equal(builtIn.Objects.Count, loaded.Objects.Count);
        Accumulator a = SceneFiles.Render(loaded, "method2", 64, seed: 11);
        Accumulator b = SceneFiles.Render(builtIn, "method2", 64, seed: 12);
        (double meanZ2, double maxZ, int scores) = BlockDifference(a, b, 8);
        // Under agreement each block difference over sqrt(v_a + v_b) is about N(0, 1): with ~1,800 scores,
        // max |z| < 6 and mean z^2 < 1.1 + 6 sqrt(2 / n) (the bounds ImageComparison uses) fail by chance
        // with probability below 1e-4. A 5% brighter light moves bright blocks by tens of standard errors.
        double bound = 1.1 + 6 * Math.Sqrt(2.0 / scores);
        string figures = $"{scores} block differences: mean z^2 {meanZ2:F3} (bound {bound:F3}), max |z| {maxZ:F2} (bound 6)";
        output.WriteLine(figures);
        Assert.True(maxZ < 6 && meanZ2 < bound, figures);
        (double brighterZ2, double brighterMaxZ, _) = BlockDifference(a, b, 8, scaleB: 1.05);
        output.WriteLine($"against the cornell render x 1.05: mean z^2 {brighterZ2:F3}, max |z| {brighterMaxZ:F2}");
        Assert.True(brighterMaxZ >= 6, $"64 spp cannot tell a 5% difference: max |z| {brighterMaxZ:F2}");
    }

    /// <summary>
    /// z-scores of the 8x8 block means' differences, per channel, with the variance of both (<paramref name="b"/>'s
    /// mean times <paramref name="scaleB"/>); blocks with no variance must match exactly.
    /// </summary>
    internal static (double MeanZ2, double MaxZ, int Scores) BlockDifference(Accumulator a, Accumulator b, int block, double scaleB = 1)
    {
        double sumZ2 = 0, maxZ = 0;
        int scores = 0;
        for (int by = 0; by + block <= a.Height; by += block)
        {
            for (int bx = 0; bx + block <= a.Width; bx += block)
            {
                for (int c = 0; c < 3; c++)
                {
                    double d = 0, v = 0;
                    for (int y = by; y < by + block; y++)
                        for (int x = bx; x < bx + block; x++)
                        {
                            d += a.Average(x, y)[c] - scaleB * b.Average(x, y)[c];
                            v += a.VarianceOfMean(x, y)[c] + scaleB * scaleB * b.VarianceOfMean(x, y)[c];
                        }
                    if (v == 0)
                    {
                        if (scaleB == 1) Assert.True(Math.Abs(d) < 1e-4, $"noise-free block ({bx / block}, {by / block}) differs by {d}");
                        continue;
                    }
                    double z = d / Math.Sqrt(v);
                    sumZ2 += z * z;
                    maxZ = Math.Max(maxZ, Math.Abs(z));
                    scores++;
                }
            }
        }
        return (sumZ2 / scores, maxZ, scores);
    }
}
