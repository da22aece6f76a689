using System.Numerics;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Scenes.BuiltIn;

namespace PathTracing.Tests.Kernels;

/// <summary>
/// The ladder from slide 31 to next event estimation with MIS (docs/KERNELS.md): each step is in the registry after the one
/// before, and lowers the noise at equal samples. That each converges to Mitsuba's image is in <see cref="ReferenceTests"/>.
/// </summary>
public class LadderTests(ITestOutputHelper output)
{
    /// <summary>The window's number keys follow the registry: 1 method1, 2 method2, then the ladder, then the loop form of slide 36.</summary>
    [Fact]
    public void The_registry_lists_the_ladder_in_its_order()
    {
        string[] framework = KernelRegistry.All.Where(k => k.Order < 10).Select(k => k.Name).ToArray();
        Assert.Equal(["method1", "method2", "pathtracer", "pathtracer.cosine", "pathtracer.roulette", "pathtracer.nee-nomis",
            "pathtracer.nee", "pathtracer.iterative"], framework);
    }

    /// <summary>
    /// Each step's squared error against Mitsuba's converged cornell image, at 16 spp and seed 3 over the pixels that do not see the
    /// light (<see cref="ConvergenceTests.SquaredErrorRatio"/>), is the step before's divided by at least <paramref name="factor"/>.
    /// Measured with seed 3 (and over seeds 1 to 8, at 16 and at 64 spp): cosine-weighted bounces 2.13 (1.98 to 2.48), roulette by
    /// throughput 1.69 (1.66 to 1.73), next event estimation 101 (88 to 109). The factors asked for sit below the lowest of those by
    /// a fifth or more, so only a real loss of a step's gain fails. MIS gains 0.05% here (1.0005; 1.0005 to 1.0015 over seeds 1 to
    /// 4): cornell's light is small and seen from afar, so light sampling's weight is above 0.99 nearly everywhere, and the test asks
    /// only that MIS costs nothing; its gain is where a light is large and close (the next test).
    /// </summary>
    [Theory]
    [InlineData("pathtracer", "pathtracer.cosine", 1.6)]
    [InlineData("pathtracer.cosine", "pathtracer.roulette", 1.4)]
    [InlineData("pathtracer.roulette", "pathtracer.nee-nomis", 50)]
    [InlineData("pathtracer.nee-nomis", "pathtracer.nee", 0.999)]
    public void Each_step_lowers_the_error_at_equal_samples_on_cornell(string before, string step, double factor)
    {
        Scene scene = Cornell.Create();
        double ratio = ConvergenceTests.SquaredErrorRatio(KernelRegistry.Create(before, scene), KernelRegistry.Create(step, scene), "cbox-boxes.path.pfm", 16);
        output.WriteLine($"mean squared error {before} / {step} on cornell at 16 spp: {ratio:F4} (asked: {factor})");
        Assert.True(ratio > factor, $"{step}'s squared error is {ratio:F4} times lower than {before}'s, not {factor}");
    }

    /// <summary>
    /// MIS where it pays: on <c>mesh</c> (<see cref="NextEventTests"/>' scene: a glowing tetrahedron about 1.2 across, its base 0.15 above the floor, a
    /// large light close by) the variance per pixel of next event estimation alone, where light sampling picks points at grazing
    /// angles and close by, is several times that of next event estimation with MIS at equal samples (64x64, 64 spp, seed 1;
    /// the two take the same random numbers, so their per-pixel sample variances compare like for like). Measured: 8.1 (8.1 to 9.1
    /// over seeds 1 to 3); the assertion asks for 4.
    /// </summary>
    [Fact]
    public void MIS_lowers_the_variance_where_a_large_light_is_close()
    {
        Scene scene = NextEventTests.Lit("mesh");
        double without = MeanVariance(FrameRenderer.Render(new NextEventNoMisPathTracer(scene), scene.Camera, 64, 64, 64, seed: 1));
        double with = MeanVariance(FrameRenderer.Render(new NextEventPathTracer(scene), scene.Camera, 64, 64, 64, seed: 1));
        output.WriteLine($"mesh: variance without MIS / with MIS at 64 spp: {without / with:F2}");
        Assert.True(without / with > 4, $"MIS lowers the variance only {without / with:F2} times");
    }

    /// <summary>The mean over pixels and channels of each pixel's variance of the mean.</summary>
    internal static double MeanVariance(Accumulator image)
    {
        double sum = 0;
        for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
            {
                Vector3 v = image.VarianceOfMean(x, y);
                sum += v.X + v.Y + v.Z;
            }
        return sum / (3.0 * image.Width * image.Height);
    }
}
