using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Scenes.BuiltIn;
using PathTracing.Statistics;

namespace PathTracing.Tests.Kernels;

/// <summary>
/// The C# <c>cornell</c> scene against Mitsuba 3's converged renders of cbox-boxes.xml (8192 spp):
/// <c>direct</c> for Method 1 and Method 2, <c>path</c> for the path tracers. The comparison is
/// <see cref="ImageComparison.Compare(Accumulator, Imaging.Image, int, int, double)"/>: 8x8 block means
/// per channel as z-scores against the render's own standard errors; a correct kernel gives a mean z^2
/// near 1 and no |z| of 6 or more. Each test also shows that a deliberately broken variant of the kernel
/// fails the same check.
/// </summary>
public class ReferenceTests(ITestOutputHelper output)
{
    private const int Size = 200;

    /// <summary>The C# Cornell box with Mitsuba's max_depth: 2 is direct light only.</summary>
    private static Scene CornellLimitedTo(int maxDepth)
    {
        Scene scene = Cornell.Create();
        scene.MaxDepth = maxDepth;
        return scene;
    }

    private ComparisonResult RenderAndCompare(IKernel kernel, string reference, int spp)
    {
        Accumulator image = FrameRenderer.Render(kernel, kernel.Scene.Camera, Size, Size, spp, seed: 1);
        ComparisonResult result = ImageComparison.Compare(image, TestData.Reference(reference));
        output.WriteLine($"{kernel.GetType().Name} at {spp} spp vs {reference}: {result}");
        return result;
    }

    [Fact]
    public void Method2_matches_Mitsubas_direct_illumination()
    {
        var result = RenderAndCompare(new Method2(Cornell.Create()), "cbox-boxes.direct.pfm", 256);
        Assert.True(result.Agrees, result.ToString());
    }

    [Fact]
    public void Method1_matches_Mitsubas_direct_illumination()
    {
        var result = RenderAndCompare(new Method1(Cornell.Create()), "cbox-boxes.direct.pfm", 256);
        Assert.True(result.Agrees, result.ToString());
    }

    [Fact]
    public void PathTracer_matches_Mitsubas_path_tracer()
    {
        var result = RenderAndCompare(new PathTracer(Cornell.Create()), "cbox-boxes.path.pfm", 256);
        Assert.True(result.Agrees, result.ToString());
    }

    [Fact]
    public void IterativePathTracer_matches_Mitsubas_path_tracer()
    {
        var result = RenderAndCompare(new IterativePathTracer(Cornell.Create()), "cbox-boxes.path.pfm", 128);
        Assert.True(result.Agrees, result.ToString());
    }

    [Fact]
    public void NextEventPathTracer_matches_Mitsubas_path_tracer()
    {
        var result = RenderAndCompare(new NextEventPathTracer(Cornell.Create()), "cbox-boxes.path.pfm", 128);
        Assert.True(result.Agrees, result.ToString());
    }

    /// <summary>
    /// Every step of the ladder from slide 31 to next event estimation (docs/KERNELS.md) converges to the same image, Mitsuba's:
    /// each step changes how the noise falls, never the picture.
    /// </summary>
    [Theory]
    [InlineData("pathtracer.cosine", 256)]
    [InlineData("pathtracer.roulette", 256)]
    [InlineData("pathtracer.nee-nomis", 128)]
    public void Every_step_of_the_ladder_matches_Mitsubas_path_tracer(string kernel, int spp)
    {
        var result = RenderAndCompare(KernelRegistry.Create(kernel, Cornell.Create()), "cbox-boxes.path.pfm", spp);
        Assert.True(result.Agrees, result.ToString());
    }

    /// <summary>At max_depth 2 the path tracer with next event estimation is Method 2 and a bounce, weighed together: direct light.</summary>
    [Fact]
    public void NextEventPathTracer_limited_to_max_depth_2_matches_Mitsubas_direct_illumination()
    {
        var result = RenderAndCompare(new NextEventPathTracer(CornellLimitedTo(2)), "cbox-boxes.direct.pfm", 128);
        Assert.True(result.Agrees, result.ToString());
    }

    /// <summary>
    /// Mitsuba's max_depth 2 (a camera segment and one bounce to a light) is direct light: the path tracer
    /// limited to it must match the direct reference, and the unlimited one must not (indirect light adds 28%).
    /// </summary>
    [Fact]
    public void PathTracer_limited_to_max_depth_2_matches_Mitsubas_direct_illumination()
    {
        var result = RenderAndCompare(new PathTracer(CornellLimitedTo(2)), "cbox-boxes.direct.pfm", 512);
        Assert.True(result.Agrees, result.ToString());
        var unlimited = RenderAndCompare(new IterativePathTracer(Cornell.Create()), "cbox-boxes.direct.pfm", 32);
        Assert.False(unlimited.Agrees, unlimited.ToString());
    }

    [Fact]
    public void IterativePathTracer_limited_to_max_depth_3_matches_the_recursive_one()
    {
        Scene a = CornellLimitedTo(3), b = CornellLimitedTo(3);
        Accumulator recursive = FrameRenderer.Render(new PathTracer(a), a.Camera, 64, 64, 16, seed: 4);
        Accumulator iterative = FrameRenderer.Render(new IterativePathTracer(b), b.Camera, 64, 64, 16, seed: 4);
        // The two spend random numbers in the same order, so the same seed follows the same paths; only the
        // order of the float multiplications differs.
        float[] r = recursive.ToImage().Pixels, i = iterative.ToImage().Pixels;
        for (int k = 0; k < r.Length; k++)
            Assert.True(MathF.Abs(r[k] - i[k]) <= 1e-4f * MathF.Max(1, MathF.Abs(r[k])), $"value {k}: {r[k]} vs {i[k]}");
        Assert.True(recursive.MeanRadiance() > 0.05);
    }

    [Fact]
    public void Method1_without_the_cosine_fails_the_same_check()
    {
        var result = RenderAndCompare(new Method1WithoutCosine(Cornell.Create()), "cbox-boxes.direct.pfm", 64);
        Assert.False(result.Agrees, result.ToString());
    }

    [Fact]
    public void Method1_without_2_pi_fails_the_same_check()
    {
        var result = RenderAndCompare(new Method1Without2Pi(Cornell.Create()), "cbox-boxes.direct.pfm", 64);
        Assert.False(result.Agrees, result.ToString());
    }

    [Fact]
    public void Method2_without_the_light_cosine_fails_the_same_check()
    {
        var result = RenderAndCompare(new Method2WithoutLightCosine(Cornell.Create()), "cbox-boxes.direct.pfm", 64);
        Assert.False(result.Agrees, result.ToString());
    }

    /// <summary>Without the weights, a light that light sampling and the bounce can both find counts twice: the image is too bright.</summary>
    [Fact]
    public void NextEventPathTracer_without_its_weights_fails_the_same_check()
    {
        var result = RenderAndCompare(new NextEventWithoutMis(Cornell.Create()), "cbox-boxes.path.pfm", 64);
        Assert.False(result.Agrees, result.ToString());
    }

    [Fact]
    public void PathTracer_without_the_cosine_fails_the_same_check()
    {
        var result = RenderAndCompare(new PathTracerWithoutCosine(Cornell.Create()), "cbox-boxes.path.pfm", 64);
        Assert.False(result.Agrees, result.ToString());
    }
}
