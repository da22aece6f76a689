using System.Numerics;
using PathTracing.Kernels;
using PathTracing.Rendering;

namespace PathTracing.Tests.Kernels;

/// <summary>
/// The white furnace for glossy reflection: a white rough metal (tint 1) under a uniform sky of radiance 1 reflects, towards
/// an eye at angle theta, exactly its directional albedo A(theta) = integral of BRDF * cos_L over the hemisphere: less than one,
/// by what Smith's masking G1 takes from light that would bounce between microfacets, and more so for a rougher metal and a
/// more grazing eye. The albedo is computed here by quadrature from GGX's formulas written out again in double precision, not
/// by the framework's code; the metal is an endless plane, seen through a 1-degree field of view, so that every pixel sees it
/// at theta to within half a degree and nothing else is seen or met by the reflected light.
/// </summary>
public class GlossyFurnaceTests
{
    private const int Size = 8;

    public static TheoryData<string, float, float, int> Cases()
    {
        var cases = new TheoryData<string, float, float, int>();
        foreach (string kernel in (string[])["pathtracer", "pathtracer.iterative", "pathtracer.cosine", "pathtracer.roulette", "pathtracer.nee-nomis", "pathtracer.nee"])
            foreach ((float alpha, float degrees) in ((float, float)[])[(0.3f, 10), (0.3f, 80), (0.8f, 60), (0.8f, 85)])
                cases.Add(kernel, alpha, degrees, 256);
        // Method 1 and Method 2 gather the sky by uniform hemisphere directions, noisier on a sharp lobe: more samples.
        foreach (string kernel in (string[])["method1", "method2"])
            foreach ((float alpha, float degrees) in ((float, float)[])[(0.3f, 10), (0.8f, 85)])
                cases.Add(kernel, alpha, degrees, 2048);
        return cases;
    }

    /// <summary>Beckmann's distribution (Mitsuba's default), drawn by all normals: the same furnace, its albedo by its own quadrature.</summary>
    [Theory]
    [InlineData("pathtracer", 0.3f, 10)]
    [InlineData("pathtracer", 0.8f, 85)]
    [InlineData("pathtracer.nee", 0.5f, 60)]
    [InlineData("method2", 0.3f, 10)]
    public void A_white_Beckmann_metal_under_a_uniform_sky_reflects_its_albedo(string kernelName, float alpha, float degrees)
    {
        double albedo = DirectionalAlbedo(alpha, degrees * Math.PI / 180, beckmann: true);
        var metal = new Material { albedo = Vector3.One, Reflectivity = 1, Roughness = alpha, Distribution = MicrofacetDistribution.Beckmann };
        (double mean, double standardError) = Render(kernelName, metal, degrees, kernelName == "method2" ? 2048 : 256);
        double z = (mean - albedo) / standardError;
        Assert.True(Math.Abs(z) < 4.5, $"{kernelName}, Beckmann alpha {alpha} at {degrees} degrees: {mean:F5} against the albedo {albedo:F5}, {z:F1} standard errors");
        // and it is not GGX's: at alpha 0.8 and 85 degrees the two differ by far more than the noise
        if (alpha == 0.8f) Assert.True(Math.Abs(mean - DirectionalAlbedo(alpha, degrees * Math.PI / 180)) / standardError > 10);
    }

    [Theory]
    [MemberData(nameof(Cases))]
    public void A_white_rough_metal_under_a_uniform_sky_reflects_its_GGX_albedo(string kernelName, float alpha, float degrees, int spp)
    {
        double albedo = DirectionalAlbedo(alpha, degrees * Math.PI / 180);
        (double mean, double standardError) = Render(kernelName, Material.Glossy(Vector3.One, alpha), degrees, spp);
        // Pooled over 64 pixels of at least 256 samples: 4.5 standard errors happen by chance once in 150,000 cases.
        double z = (mean - albedo) / standardError;
        Assert.True(Math.Abs(z) < 4.5, $"{kernelName}, alpha {alpha} at {degrees} degrees: {mean:F5} against the albedo {albedo:F5}, {z:F1} standard errors");
    }

    [Fact]
    public void The_furnace_tells_a_roughness_squared_once_more()
    {
        // A metal of alpha 0.8 drawn as if alpha were 0.64 loses less light at 85 degrees: 0.72 against 0.65 (the quadrature below).
        double albedo = DirectionalAlbedo(0.8, 85 * Math.PI / 180);
        (double mean, double standardError) = Render("pathtracer", Material.Glossy(Vector3.One, 0.8f * 0.8f), 85, 256);
        Assert.True(Math.Abs(mean - albedo) / standardError > 10, $"{mean:F5} against {albedo:F5} should be far apart");
    }

    /// <summary>The image's mean over its pixels, and the standard error of that mean from the pixels' own variances.</summary>
    private static (double Mean, double StandardError) Render(string kernelName, Material metal, float degrees, int spp)
    {
        var scene = new Scene("glossy furnace") { Environment = Vector3.One };
        scene.Add(new Plane(Vector3.UnitZ, 0), metal, "metal");
        double theta = degrees * Math.PI / 180;
        var eye = new Vector3((float)Math.Sin(theta), 0, (float)Math.Cos(theta)) * 5;
        scene.Camera = new Camera(eye, Vector3.Zero, Vector3.UnitY + Vector3.UnitX * 0.01f, 1);
        Accumulator image = FrameRenderer.Render(KernelRegistry.Create(kernelName, scene), scene.Camera, Size, Size, spp, seed: 11);
        double sum = 0, variance = 0;
        for (int y = 0; y < Size; y++)
            for (int x = 0; x < Size; x++)
            {
                sum += image.Average(x, y).X;
                variance += image.VarianceOfMean(x, y).X;
            }
        int n = Size * Size;
        return (sum / n, Math.Sqrt(variance) / n);
    }

    /// <summary>
    /// A(theta) by a midpoint rule over the microfacet normals m, drawn in the variables that make GGX's D(m) cos(theta_m) uniform
    /// (tan^2 theta_m = alpha^2 u / (1 - u), phi = 2 pi v): the integral of BRDF * cos_L dL with dL = 4 (V.m) dm is that of
    /// D(m) cos(theta_m) * G1(V) G1(L) (V.m) / (cos_V cos(theta_m)), whose last factor is smooth and bounded.
    /// </summary>
    /// <remarks>With <paramref name="beckmann"/>, Beckmann's D(m) cos(theta_m) is uniform in tan^2 theta_m = -alpha^2 ln(1 - u), and G1 Mitsuba's rational fit.</remarks>
    private static double DirectionalAlbedo(double alpha, double theta, bool beckmann = false)
    {
        const int n = 1200;
        double vx = Math.Sin(theta), vz = Math.Cos(theta), sum = 0;
        for (int i = 0; i < n; i++)
        {
            double u = (i + 0.5) / n, tan2 = beckmann ? -alpha * alpha * Math.Log(1 - u) : alpha * alpha * u / (1 - u);
            double cosM = 1 / Math.Sqrt(1 + tan2), sinM = Math.Sqrt(1 - cosM * cosM);
            for (int j = 0; j < n; j++)
            {
                double phi = 2 * Math.PI * (j + 0.5) / n;
                double mx = sinM * Math.Cos(phi), my = sinM * Math.Sin(phi), mz = cosM;
                double vm = vx * mx + vz * mz;
                if (vm <= 0) continue;
                // L, the mirror direction of V about m
                double lx = 2 * vm * mx - vx, ly = 2 * vm * my, lz = 2 * vm * mz - vz;
                if (lz <= 0) continue;
                sum += G1(vx, 0, vz, alpha, beckmann) * G1(lx, ly, lz, alpha, beckmann) * vm / (vz * cosM);
            }
        }
        return sum / ((double)n * n);
    }

    /// <summary>Smith's masking for GGX, 2 / (1 + sqrt(1 + alpha^2 tan^2 theta)), or Beckmann's fit, for a direction seeing the facet's front.</summary>
    private static double G1(double x, double y, double z, double alpha, bool beckmann)
    {
        double tan2 = (x * x + y * y) / (z * z);
        if (!beckmann) return 2 / (1 + Math.Sqrt(1 + alpha * alpha * tan2));
        double a = 1 / (alpha * Math.Sqrt(tan2));
        return a >= 1.6 ? 1 : (3.535 * a + 2.181 * a * a) / (1 + 2.276 * a + 2.577 * a * a);
    }
}
