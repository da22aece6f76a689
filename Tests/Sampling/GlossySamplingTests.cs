using System.Numerics;
using MathNet.Numerics.Distributions;
using static PathTracing.RTTools;

namespace PathTracing.Tests.Sampling;

/// <summary>
/// Glossy reflection's sampling (<see cref="GlossyReflection.Sample"/>, GGX visible normals) against its own density
/// (<see cref="GlossyReflection.Pdf"/>). Directions are binned in cells of equal solid angle, equal bands of cos theta
/// around the normal by equal sectors of phi; a cell's expected share is the density integrated over it (a 24 x 24 midpoint
/// rule inside each cell, in double precision), and the directions that fall below the surface, which end the path, make one
/// more cell whose share is what the density leaves of one. Cells expecting fewer than 5 directions are pooled, as Pearson's
/// test needs. It fails when the statistic exceeds the chi-square quantile at 1 - 1e-6: a correct sampler fails once in a
/// million seeds, while a wrong width (alpha squared once more on either side), a sampler of all normals instead of the
/// visible ones, or a density without its G1(V) gives statistics in the thousands with 400,000 directions.
/// </summary>
public class GlossySamplingTests
{
    private const int Samples = 400_000;
    private const int CosBins = 40, PhiBins = 48, Quadrature = 24;

    public static TheoryData<float, float, MicrofacetDistribution> Cases => new()
    {
        // alpha, the angle of the eye from the normal in degrees, the distribution
        { 0.1f, 0, MicrofacetDistribution.Ggx },
        { 0.1f, 60, MicrofacetDistribution.Ggx },
        { 0.4f, 30, MicrofacetDistribution.Ggx },
        { 0.4f, 80, MicrofacetDistribution.Ggx },
        { 0.8f, 45, MicrofacetDistribution.Ggx },
        { 1.0f, 89, MicrofacetDistribution.Ggx },
        { 0.1f, 0, MicrofacetDistribution.Beckmann },
        { 0.2f, 60, MicrofacetDistribution.Beckmann },
        { 0.5f, 80, MicrofacetDistribution.Beckmann },
        { 1.0f, 45, MicrofacetDistribution.Beckmann },
    };

    [Theory]
    [MemberData(nameof(Cases))]
    public void Sample_has_the_density_Pdf_states(float alpha, float viewDegrees, MicrofacetDistribution distribution)
    {
        Vector3 N = Vector3.Normalize(new Vector3(0.3f, -0.8f, 0.52f));
        Vector3 V = ViewAt(N, viewDegrees);
        double statistic = ChiSquare(N, V, alpha, (ref Rng rng) => GlossyReflection.Sample(N, V, alpha, ref rng, out _, out _, distribution),
            (L) => GlossyReflection.Pdf(N, V, L, alpha, distribution), out int cells);
        double threshold = ChiSquared.InvCDF(cells - 1, 1 - 1e-6);
        Assert.True(statistic < threshold, $"{distribution} alpha {alpha}, eye at {viewDegrees} degrees: chi-square {statistic:F1} over {cells} cells exceeds {threshold:F1} (p = 1e-6)");
    }

    [Fact]
    public void The_test_rejects_a_sampler_whose_roughness_is_squared_once_more()
    {
        // The mistake of a material that squares a 'perceptual' roughness that Mitsuba's alpha already is.
        Vector3 N = Vector3.UnitZ, V = ViewAt(N, 30);
        const float alpha = 0.4f;
        double statistic = ChiSquare(N, V, alpha, (ref Rng rng) => GlossyReflection.Sample(N, V, alpha * alpha, ref rng, out _, out _),
            (L) => GlossyReflection.Pdf(N, V, L, alpha), out int cells);
        double threshold = ChiSquared.InvCDF(cells - 1, 1 - 1e-6);
        Assert.True(statistic > threshold, $"chi-square {statistic:F1} should exceed {threshold:F1}");
    }

    [Theory]
    [InlineData(0.1f, 0, 0.07f)]
    [InlineData(0.1f, 60, 0.08f)]
    public void The_test_tells_a_polished_metal_from_one_a_little_smoother(float alpha, float viewDegrees, float wrongAlpha)
    {
        // Its power where the lobe is narrowest: a sampler of alpha 0.07 or 0.08 against the density of 0.1.
        Vector3 N = Vector3.UnitZ, V = ViewAt(N, viewDegrees);
        double statistic = ChiSquare(N, V, alpha, (ref Rng rng) => GlossyReflection.Sample(N, V, wrongAlpha, ref rng, out _, out _),
            (L) => GlossyReflection.Pdf(N, V, L, alpha), out int cells);
        double threshold = ChiSquared.InvCDF(cells - 1, 1 - 1e-6);
        Assert.True(statistic > threshold, $"alpha {wrongAlpha} for {alpha} at {viewDegrees} degrees: chi-square {statistic:F1} should exceed {threshold:F1}");
    }

    [Theory]
    [MemberData(nameof(Cases))]
    public void The_weight_is_Brdf_times_cosine_over_Pdf_and_the_Brdf_is_reciprocal(float alpha, float viewDegrees, MicrofacetDistribution distribution)
    {
        Vector3 N = Vector3.Normalize(new Vector3(-0.6f, 0.6f, -0.53f));
        Vector3 V = ViewAt(N, viewDegrees);
        var rng = new Rng(21UL);
        for (int i = 0; i < 2000; i++)
        {
            Vector3 L = GlossyReflection.Sample(N, V, alpha, ref rng, out float weight, out float pdf, distribution);
            Assert.InRange(L.Length(), 1 - 1e-5f, 1 + 1e-5f);
            float cosL = Vector3.Dot(L, N);
            if (weight == 0)
            {
                // a direction into the surface: no weight, and no density either
                Assert.True(cosL <= 1e-6f || Vector3.Dot(L + V, N) <= 0, $"weight 0 for a direction {cosL} above the surface");
                continue;
            }
            float brdf = GlossyReflection.Brdf(N, V, L, alpha, distribution);
            // float rounding of the half vector near a sharp peak: 1e-3 relative
            Assert.Equal(pdf, GlossyReflection.Pdf(N, V, L, alpha, distribution), 1e-3f * pdf);
            Assert.Equal(weight, brdf * cosL / pdf, 1e-3f * weight + 1e-6f);
            Assert.Equal(brdf, GlossyReflection.Brdf(N, L, V, alpha, distribution), 1e-3f * brdf);
        }
    }

    private delegate Vector3 Sampler(ref Rng rng);

    /// <summary>The unit direction at <paramref name="degrees"/> from <paramref name="N"/> (not exactly on it at 0: 0.5 degrees off).</summary>
    private static Vector3 ViewAt(Vector3 N, float degrees)
    {
        Basis(N, out Vector3 T, out _);
        float theta = MathF.Max(degrees, 0.5f) * MathF.PI / 180;
        return Vector3.Normalize(MathF.Cos(theta) * N + MathF.Sin(theta) * T);
    }

    /// <summary>Pearson's statistic of the sampled directions' histogram against the density integrated over each cell, with the pooled cells' count.</summary>
    private static double ChiSquare(Vector3 N, Vector3 V, float alpha, Sampler sample, Func<Vector3, float> pdf, out int cells)
    {
        Basis(N, out Vector3 T, out Vector3 B);
        var counts = new double[CosBins * PhiBins + 1];
        var rng = new Rng(20UL);
        for (int i = 0; i < Samples; i++)
        {
            Vector3 d = sample(ref rng);
            double cosTheta = Vector3.Dot(d, N);
            if (cosTheta <= 0)
            {
                counts[^1]++;
                continue;
            }
            double phi = Math.Atan2(Vector3.Dot(d, B), Vector3.Dot(d, T));
            if (phi < 0) phi += 2 * Math.PI;
            int c = Math.Min(CosBins - 1, (int)(cosTheta * CosBins)), p = Math.Min(PhiBins - 1, (int)(phi / (2 * Math.PI) * PhiBins));
            counts[c * PhiBins + p]++;
        }
        // Each cell's probability: its solid angle (1 / CosBins of cos theta by 2 pi / PhiBins of phi) times the density's mean over it.
        var expected = new double[counts.Length];
        double cellSolidAngle = 2 * Math.PI / ((double)CosBins * PhiBins), above = 0;
        for (int c = 0; c < CosBins; c++)
        {
            for (int p = 0; p < PhiBins; p++)
            {
                double sum = 0;
                for (int i = 0; i < Quadrature; i++)
                {
                    double cosTheta = (c + (i + 0.5) / Quadrature) / CosBins, sinTheta = Math.Sqrt(1 - cosTheta * cosTheta);
                    for (int j = 0; j < Quadrature; j++)
                    {
                        double phi = 2 * Math.PI * (p + (j + 0.5) / Quadrature) / PhiBins;
                        var L = (float)(sinTheta * Math.Cos(phi)) * T + (float)(sinTheta * Math.Sin(phi)) * B + (float)cosTheta * N;
                        sum += pdf(Vector3.Normalize(L));
                    }
                }
                expected[c * PhiBins + p] = Samples * cellSolidAngle * sum / (Quadrature * Quadrature);
                above += expected[c * PhiBins + p];
            }
        }
        expected[^1] = Math.Max(0, Samples - above);
        double statistic = 0, pooledCount = 0, pooledExpected = 0;
        cells = 0;
        for (int i = 0; i < counts.Length; i++)
        {
            if (expected[i] < 5)
            {
                pooledCount += counts[i];
                pooledExpected += expected[i];
                continue;
            }
            statistic += (counts[i] - expected[i]) * (counts[i] - expected[i]) / expected[i];
            cells++;
        }
        if (pooledExpected > 0)
        {
            statistic += (pooledCount - pooledExpected) * (pooledCount - pooledExpected) / Math.Max(pooledExpected, 1);
            cells++;
        }
        return statistic;
    }
}
