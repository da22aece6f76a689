using System.Numerics;
using MathNet.Numerics.Distributions;
using static PathTracing.RTTools;

namespace PathTracing.Tests.Sampling;

/// <summary>
/// Each sampling routine against the density stated beside it. Directions are binned in (cos theta, phi)
/// around the normal; a bin's expected share is the integral of the stated density over it, and the
/// counts are compared by Pearson's chi-square test. The test fails when the statistic exceeds the
/// chi-square quantile at 1 - 1e-6: a correct sampler fails about once in a million seeds, while a
/// wrong one (a whole sphere, a normalised cube point, a cosine density sold as uniform) gives a
/// statistic in the thousands with 200,000 samples.
/// </summary>
public class SamplingTests
{
    private const int Samples = 200_000;
    private const int ThetaBins = 10, PhiBins = 12;

    public static TheoryData<float, float, float> Normals => new()
    {
        { 0, 0, 1 },
        { 0, 0, -1 },
        { 1, 0, 0 },
        { 0.3f, -0.8f, 0.52f },
        { -0.6f, 0.6f, -0.53f },
    };

    [Theory]
    [MemberData(nameof(Normals))]
    public void DiffuseReflection_gives_unit_directions_in_the_hemisphere_of_N(float x, float y, float z)
    {
        Vector3 N = Vector3.Normalize(new Vector3(x, y, z));
        var rng = new Rng(11UL);
        for (int i = 0; i < 20_000; i++)
        {
            Vector3 R = DiffuseReflection(N, ref rng);
            Assert.InRange(R.Length(), 1 - 1e-5f, 1 + 1e-5f);
            Assert.True(Vector3.Dot(R, N) >= -1e-6f, $"direction {R} is below the surface of normal {N}");
        }
    }

    [Theory]
    [MemberData(nameof(Normals))]
    public void DiffuseReflection_is_uniform_in_solid_angle(float x, float y, float z)
    {
        // Uniform density 1 / (2 pi): equal bins of cos theta in [0, 1] and of phi have equal solid angle.
        Vector3 N = Vector3.Normalize(new Vector3(x, y, z));
        var rng = new Rng(12UL);
        double statistic = ChiSquare(N, (ref Rng r) => DiffuseReflection(N, ref r), ref rng,
            (c0, c1) => (c1 - c0) * TWOPI * DiffuseReflectionPdf);
        AssertChiSquare(statistic);
    }

    [Theory]
    [MemberData(nameof(Normals))]
    public void CosineWeightedDiffuseReflection_has_density_cos_over_pi(float x, float y, float z)
    {
        // The integral of cos(theta) / pi over a band [c0, c1] of cos theta is (c1^2 - c0^2) / 2 per unit of phi.
        Vector3 N = Vector3.Normalize(new Vector3(x, y, z));
        var rng = new Rng(13UL);
        double statistic = ChiSquare(N, (ref Rng r) => CosineWeightedDiffuseReflection(N, ref r), ref rng,
            (c0, c1) => (c1 * c1 - c0 * c0) / 2 * TWOPI * INVPI);
        AssertChiSquare(statistic);
    }

    /// <summary>
    /// The sampling routines' own sine and cosine against double-precision Math over a fine grid of angles
    /// and every float near the quadrant boundaries. Bound 2.5e-7: the series' truncation (below 3e-8 on an
    /// eighth of a turn) plus four float roundings of numbers up to 1 (6e-8 each). A wrong quadrant or sign
    /// is off by up to 2.
    /// </summary>
    [Fact]
    public void SinCosOfTurns_matches_Math_within_a_few_float_roundings()
    {
        var turns = new List<float>();
        for (int i = 0; i <= 1_000_000; i++) turns.Add(i / 1_000_000f);
        foreach (float boundary in new[] { 0f, 0.125f, 0.25f, 0.375f, 0.5f, 0.625f, 0.75f, 0.875f, 1f })
        {
            float below = boundary, above = boundary;
            for (int i = 0; i < 8; i++)
            {
                turns.Add(below = MathF.BitDecrement(below));
                turns.Add(above = MathF.BitIncrement(above));
            }
        }
        double worst = 0;
        foreach (float u in turns)
        {
            (float s, float c) = PathTracing.Acceleration.FastMath.SinCosOfTurns(u);
            double angle = 2 * Math.PI * u;
            worst = Math.Max(worst, Math.Max(Math.Abs(s - Math.Sin(angle)), Math.Abs(c - Math.Cos(angle))));
        }
        Assert.True(worst < 2.5e-7, $"largest error {worst:E2}");
    }

    [Fact]
    public void UniformSphere_is_uniform_over_both_hemispheres()
    {
        var rng = new Rng(14UL);
        int up = 0;
        var N = Vector3.UnitZ;
        double statistic = ChiSquare(N, (ref Rng r) =>
        {
            Vector3 d = UniformSphere(ref r);
            if (d.Z > 0) up++;
            return d.Z >= 0 ? d : new Vector3(d.X, d.Y, -d.Z);
        }, ref rng, (c0, c1) => (c1 - c0));
        AssertChiSquare(statistic);
        // Half of the directions point up: a binomial with standard deviation sqrt(n) / 2; 5 of them.
        Assert.InRange(up, Samples / 2 - 5 * Math.Sqrt(Samples) / 2, Samples / 2 + 5 * Math.Sqrt(Samples) / 2);
    }

    [Fact]
    public void The_chi_square_test_rejects_a_whole_sphere_folded_into_the_wrong_density()
    {
        // Cosine-weighted directions tested against the uniform density: the test must notice.
        var rng = new Rng(15UL);
        var N = Vector3.UnitZ;
        double statistic = ChiSquare(N, (ref Rng r) => CosineWeightedDiffuseReflection(N, ref r), ref rng,
            (c0, c1) => (c1 - c0));
        Assert.True(statistic > Threshold, $"chi-square {statistic:F1} should exceed {Threshold:F1}");
    }

    private delegate Vector3 Sampler(ref Rng rng);

    private static double Threshold => ChiSquared.InvCDF(ThetaBins * PhiBins - 1, 1 - 1e-6);

    private static void AssertChiSquare(double statistic) =>
        Assert.True(statistic < Threshold, $"chi-square {statistic:F1} over {ThetaBins * PhiBins} bins exceeds {Threshold:F1} (p = 1e-6)");

    /// <summary>Pearson's statistic for the directions' (cos theta, phi) histogram against <paramref name="bandProbability"/> (the probability of a cos theta band, over all phi).</summary>
    private static double ChiSquare(Vector3 N, Sampler sample, ref Rng rng, Func<double, double, double> bandProbability)
    {
        Basis(N, out Vector3 T, out Vector3 B);
        var counts = new int[ThetaBins, PhiBins];
        for (int i = 0; i < Samples; i++)
        {
            Vector3 d = sample(ref rng);
            double cosTheta = Math.Clamp(Vector3.Dot(d, N), 0, 1 - 1e-9);
            double phi = Math.Atan2(Vector3.Dot(d, B), Vector3.Dot(d, T));
            if (phi < 0) phi += 2 * Math.PI;
            counts[(int)(cosTheta * ThetaBins), Math.Min(PhiBins - 1, (int)(phi / (2 * Math.PI) * PhiBins))]++;
        }
        double statistic = 0;
        for (int t = 0; t < ThetaBins; t++)
        {
            double expected = Samples * bandProbability((double)t / ThetaBins, (double)(t + 1) / ThetaBins) / PhiBins;
            for (int p = 0; p < PhiBins; p++)
                statistic += (counts[t, p] - expected) * (counts[t, p] - expected) / expected;
        }
        return statistic;
    }
}
