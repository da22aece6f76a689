using System.Numerics;
using PathTracing.Kernels;
using PathTracing.Rendering;
using static PathTracing.RTTools;

namespace PathTracing.Tests.Kernels;

/// <summary>
/// Next event estimation picks a point of a sphere light along a direction uniform in the cone the sphere subtends
/// (<see cref="Scene.RandomPointOnLight(Vector3, ref Rng)"/>), where slide 22 picks it uniformly by area (Method 2): the same
/// direct light, with less noise where the sphere is large and close.
/// </summary>
public class SphereLightTests(ITestOutputHelper output)
{
    private const int Size = 32;

    /// <summary>
    /// Method 2 with its light sample taken as next event estimation takes it (a sphere by its cone) converges to Method 2's image:
    /// |z| &lt; 5 for each of 64 blocks of the green channel (a correct kernel passes 5 in the largest of 64 |z| with probability under
    /// 1e-4), at 1024 spp each. <c>sphere</c> has one large sphere light just above the floor (its bottom 0.1 above it, its radius
    /// 0.45); <c>mixed</c> a small bright sphere among a rectangle and a mesh light, a mirror and a glass ball.
    /// </summary>
    [Theory]
    [InlineData("sphere")]
    [InlineData("mixed")]
    public void Sampling_a_sphere_light_by_its_cone_gives_the_same_direct_light_as_by_its_area(string lights)
    {
        Scene scene = NextEventTests.Lit(lights);
        Accumulator byArea = FrameRenderer.Render(new Method2(scene), scene.Camera, Size, Size, 1024, seed: 21);
        Accumulator byCone = FrameRenderer.Render(new Method2ByCone(scene), scene.Camera, Size, Size, 1024, seed: 22);
        double worst = ConvergenceTests.LargestBlockZ(byArea, byCone);
        output.WriteLine($"{lights}: largest block |z| between area and cone sampling: {worst:F2}, mean {byCone.MeanRadiance():F4}");
        Assert.True(worst < 5, $"a block differs by {worst:F1} standard errors");
        Assert.True(byCone.MeanRadiance() > 0.03, "the scene is lit");
    }

    /// <summary>
    /// The point of the cone: on <c>sphere</c> (a sphere light of radius 0.45 whose bottom is 0.1 above the floor) the variance of
    /// direct light per sample, averaged over the pixels, is a fraction of area sampling's at equal samples (64 spp, 64x64,
    /// seed 23; the per-pixel sample variances of a light sample are reliable, as it has no rare events). Measured: 25.7 times
    /// lower with this seed, 22 to 39 with eight others; the assertion asks for 10, so only a real loss of the advantage fails it.
    /// </summary>
    [Fact]
    public void Sampling_a_large_close_sphere_light_by_its_cone_has_lower_variance()
    {
        Scene scene = NextEventTests.Lit("sphere");
        double area = LadderTests.MeanVariance(FrameRenderer.Render(new Method2(scene), scene.Camera, 64, 64, 64, seed: 23));
        double cone = LadderTests.MeanVariance(FrameRenderer.Render(new Method2ByCone(scene), scene.Camera, 64, 64, 64, seed: 23));
        output.WriteLine($"sphere: mean variance of the mean by area {area:E3}, by cone {cone:E3}: {area / cone:F2} times lower");
        Assert.True(area / cone > 10, $"cone sampling's variance is only {area / cone:F2} times lower than area sampling's");
    }
}

/// <summary>Method 2 with the light sample of next event estimation: a sphere light by its cone (a test's kernel, to compare the two ways alone).</summary>
internal sealed class Method2ByCone(Scene scene) : Method2(scene)
{
    protected override Vector3 AreaLight(in Ray ray, Material material, ref Rng rng)
    {
        if (!NextEventEstimation.VisibleLight(Scene, ray, ref rng, out LightSample light, out float lightPdf)) return BLACK;
        return material.diffuse * INVPI * light.lightColor * (light.cos_i / lightPdf);
    }
}
