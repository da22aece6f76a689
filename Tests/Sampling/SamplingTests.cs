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

    /// <summary>
    /// <see cref="SphereCone"/>: every point it picks lies on the sphere, on the side the viewer sees, with the outward normal; the
    /// directions to them are uniform in the cone (equal bins of 1 - cos theta over [0, 1 - cos theta_max] and of phi, by the same
    /// chi-square test), and <see cref="SphereCone.Pdf"/> is one over the cone's solid angle 2 pi (1 - cos theta_max), computed here in
    /// double precision. From far (a sphere of 0.6 degrees, where 1 - cos theta_max is 5e-5 and a float computed as 1 - cos would keep
    /// two digits), from close by, and from just outside.
    /// </summary>
    [Theory]
    [InlineData(0.01f, 1, 0.3f, -0.8f, 0.52f)]
    [InlineData(0.5f, 1, 0, 0, -1)]
    [InlineData(0.9f, 1, 1, 0, 0)]
    [InlineData(0.999f, 1, -0.6f, 0.6f, -0.53f)]
    public void SphereCone_picks_points_seen_along_directions_uniform_in_the_cone(float radius, float distance, float x, float y, float z)
    {
        Vector3 centre = new(0.3f, -1.2f, 2), axis = Vector3.Normalize(new Vector3(x, y, z)), from = centre - distance * axis;
        Assert.True(SphereCone.From(from, centre, radius * radius, out SphereCone cone));
        double sin2 = (double)radius * radius / ((double)distance * distance), oneMinusCosMax = 1 - Math.Sqrt(1 - sin2);
        Assert.Equal(1 / (2 * Math.PI * oneMinusCosMax), cone.Pdf, 1e-5 * cone.Pdf);
        Basis(axis, out Vector3 T, out Vector3 B);
        var counts = new int[ThetaBins, PhiBins];
        var rng = new Rng(16UL);
        for (int i = 0; i < Samples; i++)
        {
            Vector3 P = cone.Sample(rng.RandomFloat(), rng.RandomFloat(), out Vector3 normal);
            // on the sphere, to within a few float steps of the coordinates
            Assert.InRange(((P - centre).Length() - radius) / (1e-6f * (centre.Length() + distance)), -4, 4);
            Assert.InRange(normal.Length(), 1 - 1e-5f, 1 + 1e-5f);
            Assert.True(Vector3.Dot(normal, Vector3.Normalize(P - centre)) > 1 - 1e-5f, $"normal {normal} is not outward at {P}");
            Vector3 d = P - from;
            // seen from outside: the front of the sphere at P faces the viewer (up to rounding at the rim)
            Assert.True(Vector3.Dot(normal, d) <= 1e-3f * radius, $"point {P} is on the far side");
            double length = Math.Sqrt((double)d.X * d.X + (double)d.Y * d.Y + (double)d.Z * d.Z);
            double along = (d.X * (double)axis.X + d.Y * (double)axis.Y + d.Z * (double)axis.Z) / length;
            double across = Math.Sqrt(Math.Max(0, 1 - along * along));
            // 1 - cos theta as sin^2 / (1 + cos), from the component across the axis, to keep its digits for a narrow cone
            double perpendicular = Vector3.Cross(d, axis).Length() / length;
            double oneMinusCos = perpendicular * perpendicular / (1 + along);
            double share = Math.Clamp(oneMinusCos / oneMinusCosMax, 0, 1 - 1e-9);
            double phi = Math.Atan2(Vector3.Dot(d, B), Vector3.Dot(d, T));
            if (phi < 0) phi += 2 * Math.PI;
            Assert.True(across <= Math.Sqrt(sin2) * (1 + 1e-3) + 1e-6, $"direction outside the cone: sin theta {across}");
            counts[(int)(share * ThetaBins), Math.Min(PhiBins - 1, (int)(phi / (2 * Math.PI) * PhiBins))]++;
        }
        double expected = (double)Samples / (ThetaBins * PhiBins), statistic = 0;
        foreach (int count in counts) statistic += (count - expected) * (count - expected) / expected;
        AssertChiSquare(statistic);
    }

    /// <summary>A point inside a sphere, or on it, sees no cone: next event estimation then samples the sphere by area.</summary>
    [Fact]
    public void SphereCone_has_no_cone_from_inside()
    {
        Assert.False(SphereCone.From(new Vector3(0.1f, 0, 0), Vector3.Zero, 1, out _));
        Assert.False(SphereCone.From(new Vector3(1, 0, 0), Vector3.Zero, 1, out _));
        Assert.True(SphereCone.From(new Vector3(1.001f, 0, 0), Vector3.Zero, 1, out _));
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
