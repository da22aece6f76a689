using System.Numerics;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Tests.Rendering;
using static PathTracing.RTTools;

namespace PathTracing.Tests.Kernels;

/// <summary>
/// Radiance across a glass surface: a refracted path carries (n1 / n2)^2 of the radiance behind the surface, as
/// Mitsuba 3's dielectric has it. On a closed object the factors of entering and leaving cancel (the furnace and
/// the grading's slab and sphere show that); on an open pane they do not, and only the factor gives Mitsuba's picture.
/// </summary>
public class GlassPaneTests
{
    private const float Ior = 1.5f;

    [Theory]
    [InlineData(false)]
    [InlineData(true)]
    public void A_refracted_ray_carries_the_squared_ratio_of_the_indices_and_a_reflected_one_carries_one(bool fromInside)
    {
        var rng = new Rng(5UL);
        Material glass = Material.Glass(Ior);
        Vector3 N = Vector3.Normalize(new Vector3(0.3f, 1f, -0.2f));
        float expected = fromInside ? Ior * Ior : 1 / (Ior * Ior);
        int refracted = 0, reflected = 0;
        for (int i = 0; i < 2000; i++)
        {
            // A ray arriving at the surface from the side N faces (entering), or from behind it (leaving: N turned towards the ray, backFacing).
            Vector3 D = -DiffuseReflection(N, ref rng);
            var hit = new Ray(-D, D) { t = 1, N = N, BackFacing = fromInside };
            Ray next = Scattering.ThroughDielectric(hit, glass, ref rng, out float weight);
            if (Vector3.Dot(next.D, N) < 0)
            {
                refracted++;
                Assert.Equal(expected, weight, 6);
            }
            else
            {
                reflected++;
                Assert.Equal(1f, weight);
            }
        }
        Assert.True(refracted > 100 && reflected > 10, $"both choices are made ({refracted} refracted, {reflected} reflected)");
    }

    /// <summary>
    /// A single glass pane, open (one rectangle, no back face), fills the view of a camera looking at it head on under
    /// a sky of radiance 1: a path reflects back to the sky with the Fresnel reflectance R = 0.04 and sees 1, or enters
    /// the glass and sees the sky through it at 1 / 1.5^2. So every pixel's mean is R + (1 - R) / 2.25 = 0.4667
    /// (without the factor it would be exactly 1). The fov is 2 degrees, within which R changes by under 1e-5.
    /// Pooled over the image, the mean must lie within 4 standard errors of that.
    /// </summary>
    [Theory]
    [InlineData("pathtracer")]
    [InlineData("pathtracer.iterative")]
    [InlineData("pathtracer.nee")]
    [InlineData("method1")]
    [InlineData("method2")]
    public void An_open_pane_shows_the_sky_darkened_by_the_squared_ratio_of_the_indices(string kernelName)
    {
        var scene = new Scene("open glass pane")
        {
            Camera = new Camera(new Vector3(0, 0, 5), Vector3.Zero, Vector3.UnitY, 2, FovAxis.X),
            Environment = Vector3.One,
        };
        scene.Add(new Rectangle(new Vector3(-10, -10, 0), new Vector3(20, 0, 0), new Vector3(0, 20, 0)), Material.Glass(Ior), "pane");
        const int Size = 16, Spp = 64;
        Accumulator image = FrameRenderer.Render(KernelRegistry.Create(kernelName, scene), scene.Camera, Size, Size, Spp, seed: 3);

        float R = Fresnel(1f, 1f, Ior);
        double expected = R + (1 - R) / (Ior * Ior);
        (double mean, double error) = PooledMean.Of(image, 1);
        double z = (mean - expected) / error;
        Assert.True(Math.Abs(z) < 4, $"{kernelName}: the pane's mean {mean:F4} is {z:F1} standard errors from R + (1 - R) / n^2 = {expected:F4}");
    }
}
