using System.Numerics;
using PathTracing.Imaging;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Scenes.BuiltIn;

namespace PathTracing.Tests.Kernels;

/// <summary>Slides 19-27: the two direct-light estimators agree in the limit, and light sampling gets there much faster.</summary>
public class ConvergenceTests(ITestOutputHelper output)
{
    /// <summary>
    /// Slide 27, observation 1: "the light sampling estimator is much better than the hemisphere estimator".
    /// At equal samples per pixel on cornell, the noise of each method is its mean squared error against
    /// Mitsuba's converged direct-light image, over the pixels that see a diffuse surface (reference below 1:
    /// the light and its outline are excluded, where both methods share the same pixel-area noise). Measured:
    /// Method 1's error is about 600 times Method 2's at 16 spp (seed 3); the assertion asks for 50, so only a real loss
    /// of the advantage fails it. (Per-pixel sample variances are no good here: at low spp Method 1 has not yet
    /// drawn its rare light hits in many pixels and reports no variance at all there.)
    /// </summary>
    [Fact]
    public void Method2_has_far_lower_variance_than_Method1_at_equal_samples()
    {
        Scene scene = Cornell.Create();
        double ratio = SquaredErrorRatio(new Method1(scene), new Method2(scene), "cbox-boxes.direct.pfm", 16);
        output.WriteLine($"mean squared error Method1 / Method2 on cornell at 16 spp: {ratio:F1}");
        Assert.True(ratio > 50, $"Method 1's squared error is only {ratio:F1} times Method 2's");
    }

    /// <summary>
    /// How many times <paramref name="worse"/>'s squared error is <paramref name="better"/>'s, each rendering its scene's camera at
    /// the reference's size with <paramref name="spp"/> samples per pixel (seed 3 unless given), against <paramref name="reference"/> over the
    /// pixels whose reference is below 1 (those that see the light are left out: there all kernels share the same pixel-area noise).
    /// </summary>
    internal static double SquaredErrorRatio(IKernel worse, IKernel better, string reference, int spp, uint seed = 3)
    {
        Image expected = TestData.Reference(reference);
        Image a = FrameRenderer.Render(worse, worse.Scene.Camera, expected.Width, expected.Height, spp, seed).ToImage();
        Image b = FrameRenderer.Render(better, better.Scene.Camera, expected.Width, expected.Height, spp, seed).ToImage();
        double ea = 0, eb = 0;
        for (int i = 0; i < expected.Pixels.Length; i++)
        {
            if (expected.Pixels[i] >= 1) continue;
            ea += Square(a.Pixels[i] - expected.Pixels[i]);
            eb += Square(b.Pixels[i] - expected.Pixels[i]);
        }
        return ea / eb;
    }

    private static double Square(double x) => x * x;

    /// <summary>
    /// Method 2 (a point picked on the lights' area) converges to what Method 1 finds by searching the hemisphere. Pixel
    /// blocks of both renders are compared with their combined standard errors, |z| &lt; 5 for each of 64 blocks (with a
    /// correct kernel the largest of 64 |z| passes 5 with probability under 1e-4). The scenes: <c>two lights</c>, a floor
    /// under a large dim light and a small bright one, checks slide 22's weighting by <c>lightCount</c> (one light picked
    /// at random, times lightCount); <c>smooth</c> (<see cref="NextEventTests"/>' scene) a light of two triangles whose
    /// corner normals lean 45 degrees, over a floor and beside a wall: there the side that emits is the interpolated
    /// normal's, as for Method 1's rays that meet it, and the solid angle still goes by the triangle's own cosine
    /// (<see cref="LightPoint.Cosine"/>).
    /// </summary>
    [Theory]
    [InlineData("two lights")]
    [InlineData("smooth")]
    public void Method2_converges_to_the_same_radiance_as_Method1(string lights)
    {
        Scene scene = lights == "two lights" ? TwoLights() : NextEventTests.Lit(lights);
        (double worst, Accumulator b) = CompareWithMethod1(new Method2(scene));
        output.WriteLine($"largest block |z| between Method 1 and Method 2 ({lights}): {worst:F2}");
        Assert.True(worst < 5, $"a block differs by {worst:F1} standard errors");
        Assert.True(b.MeanRadiance() > 0.05, "the scene is lit");
    }

    [Fact]
    public void Method2_without_the_light_count_fails_the_same_comparison()
    {
        (double worst, _) = CompareWithMethod1(new Method2WithoutLightCount(TwoLights()));
        Assert.True(worst > 5, $"forgetting lightCount halves the light, yet the largest block |z| is only {worst:F1}");
    }

    /// <summary>Renders the kernel's scene with it (256 spp) and with Method 1 (1024 spp); returns the largest |z| of 4x4 block means of the green channel.</summary>
    private static (double LargestZ, Accumulator Image) CompareWithMethod1(IKernel kernel)
    {
        const int size = 32;
        Accumulator a = FrameRenderer.Render(new Method1(kernel.Scene), kernel.Scene.Camera, size, size, 1024, seed: 5);
        Accumulator b = FrameRenderer.Render(kernel, kernel.Scene.Camera, size, size, 256, seed: 6);
        return (LargestBlockZ(a, b), b);
    }

    /// <summary>The largest |z| of the differences of 4x4 block means of the green channel of two renders, by their combined standard errors.</summary>
    internal static double LargestBlockZ(Accumulator a, Accumulator b)
    {
        double worst = 0;
        for (int by = 0; by < a.Height / 4; by++)
        {
            for (int bx = 0; bx < a.Width / 4; bx++)
            {
                double ma = 0, mb = 0, va = 0, vb = 0;
                for (int y = 4 * by; y < 4 * by + 4; y++)
                    for (int x = 4 * bx; x < 4 * bx + 4; x++)
                    {
                        ma += a.Average(x, y).Y / 16;
                        mb += b.Average(x, y).Y / 16;
                        va += a.VarianceOfMean(x, y).Y / 256;
                        vb += b.VarianceOfMean(x, y).Y / 256;
                    }
                worst = Math.Max(worst, Math.Abs(ma - mb) / Math.Sqrt(va + vb + 1e-12));
            }
        }
        return worst;
    }

    private static Scene TwoLights()
    {
        var scene = new Scene("two lights")
        {
            Camera = new Camera(new Vector3(0, 3, 3), new Vector3(0, 0, 0), Vector3.UnitY, 50),
        };
        scene.Add(new Rectangle(new Vector3(-2, 0, 2), new Vector3(4, 0, 0), new Vector3(0, 0, -4)), Material.Diffuse(new Vector3(0.8f)));
        // Lights facing down: Cross(x, z) = -y.
        scene.Add(new Rectangle(new Vector3(-1.5f, 1.5f, -1), new Vector3(1.2f, 0, 0), new Vector3(0, 0, 1.2f)), Material.Light(new Vector3(2, 2, 3)));
        scene.Add(new Rectangle(new Vector3(0.8f, 1.0f, 0.5f), new Vector3(0.3f, 0, 0), new Vector3(0, 0, 0.3f)), Material.Light(new Vector3(30, 20, 10)));
        return scene;
    }

}
