using System.Numerics;
using MathNet.Numerics.Distributions;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// Exercise 1's graders: distribution tests of a hemisphere sampler around several normals (the axes,
/// their opposites, a nearly -z normal that breaks naive frames, and fixed random ones). A uniform
/// direction on the hemisphere has cos(theta) uniform on [0, 1] and phi uniform on [0, 2 pi), independently
/// (Archimedes: equal heights of a sphere's zone have equal areas), so cells of equal cos(theta) and phi
/// width have equal solid angle and equal probability; chi-square tests (MathNet's ChiSquared.InvCDF for
/// the bound) compare the counts with that.
/// </summary>
public static class SamplingChecks
{
    /// <summary>Directions drawn per normal: enough that a 10% error in one cell's probability is 5 standard errors.</summary>
    public const int SamplesPerNormal = 20000;

    public static IReadOnlyList<Vector3> Normals { get; } = MakeNormals();

    public static IReadOnlyList<Check> All { get; } =
    [
        new(Graders.DiffuseReflection, "directions are unit vectors", 2, (s, seed) => UnitLength(s.DiffuseReflection, seed)),
        new(Graders.DiffuseReflection, "directions lie in the hemisphere around N", 2, (s, seed) => InHemisphere(s.DiffuseReflection, seed)),
        new(Graders.DiffuseReflection, "cos(theta) is uniform on [0, 1]", 2, (s, seed) => CosThetaUniform(s.DiffuseReflection, seed)),
        new(Graders.DiffuseReflection, "phi is uniform around N", 2, (s, seed) => PhiUniform(s.DiffuseReflection, seed)),
        new(Graders.DiffuseReflection, "cells of equal solid angle are equally likely", 2, (s, seed) => EqualSolidAngle(s.DiffuseReflection, seed)),
    ];

    private static Vector3[] MakeNormals()
    {
        var normals = new List<Vector3> { Vector3.UnitZ, -Vector3.UnitZ, Vector3.UnitX, -Vector3.UnitY, Vector3.Normalize(new Vector3(0, 1e-3f, -1)) };
        var rng = new Rng(20191204UL);
        for (int i = 0; i < 3; i++) normals.Add(RTTools.UniformSphere(ref rng));
        return normals.ToArray();
    }

    private static Vector3[] Draw(HemisphereSampler sampler, Vector3 N, int normalIndex, uint seed)
    {
        var directions = new Vector3[SamplesPerNormal];
        var rng = new Rng(seed, 0x1E5u, (uint)normalIndex);
        CheckContext? context = CheckContext.Current;
        context?.Plan(directions.Length);
        for (int i = 0; i < directions.Length; i++)
        {
            // A look at the check's time every 256 directions: a direction takes nanoseconds, the look more than that.
            if ((i & 255) == 0 && context is not null)
            {
                context.ThrowIfCancelled();
                if (i > 0) context.Done(256);
            }
            directions[i] = sampler(N, ref rng);
        }
        context?.Done(((directions.Length - 1) & 255) + 1);
        return directions;
    }

    private static readonly object Gate = new();
    private static (HemisphereSampler Sampler, uint Seed, Vector3[][] Directions)? last;

    /// <summary>The directions around every normal; the five checks of one grading share one draw.</summary>
    private static IEnumerable<(Vector3 N, Vector3[] Directions)> DrawAll(HemisphereSampler sampler, uint seed)
    {
        Vector3[][] directions;
        lock (Gate)
        {
            if (last is { } l && ReferenceEquals(l.Sampler, sampler) && l.Seed == seed)
            {
                directions = l.Directions;
            }
            else
            {
                directions = Normals.Select((N, i) => Draw(sampler, N, i, seed)).ToArray();
                last = (sampler, seed, directions);
            }
        }
        return Normals.Select((N, i) => (N, directions[i]));
    }

    private static string F(double v) => Numbers.F(v);

    private static CheckOutcome UnitLength(HemisphereSampler sampler, uint seed)
    {
        double worst = 0, shortest = double.MaxValue, longest = 0;
        long bad = 0, total = 0;
        foreach ((Vector3 _, Vector3[] directions) in DrawAll(sampler, seed))
        {
            foreach (Vector3 d in directions)
            {
                total++;
                float length = d.Length();
                if (!float.IsFinite(length)) return CheckOutcome.Fail($"a direction was {d}: not a finite vector (a division by zero?)");
                shortest = Math.Min(shortest, length);
                longest = Math.Max(longest, length);
                double error = Math.Abs(length - 1);
                worst = Math.Max(worst, error);
                if (error > 1e-3) bad++;
            }
        }
        if (bad == 0) return CheckOutcome.Pass($"all {total} directions have length 1 (largest error {F(worst)})");
        return CheckOutcome.Fail($"{bad} of {total} directions are not unit vectors (lengths from {F(shortest)} to {F(longest)}): " +
            "normalise the direction (a point of a cube or disc is not a direction), or check sin(theta) = sqrt(1 - cos^2(theta))");
    }

    private static CheckOutcome InHemisphere(HemisphereSampler sampler, uint seed)
    {
        long below = 0, total = 0;
        var belowPerNormal = new List<(Vector3 N, double Fraction)>();
        foreach ((Vector3 N, Vector3[] directions) in DrawAll(sampler, seed))
        {
            int count = directions.Count(d => Vector3.Dot(Vector3.Normalize(d), N) < -1e-4f);
            below += count;
            total += directions.Length;
            belowPerNormal.Add((N, (double)count / directions.Length));
        }
        if (below == 0) return CheckOutcome.Pass($"all {total} directions have Dot(direction, N) >= 0, around {Normals.Count} normals");
        double fraction = (double)below / total;
        string message = $"{below} of {total} directions ({F(100 * fraction)}%) point below the surface (Dot(direction, N) < 0). ";
        if (belowPerNormal.All(b => Math.Abs(b.Fraction - 0.5) < 0.05))
            message += "About half, for every normal: this samples the whole sphere. Flip a direction that points below the surface " +
                "(if Dot(R, N) < 0, R = -R) or build it around N (slide 21).";
        else if (belowPerNormal.Any(b => b.Fraction < 1e-3) && belowPerNormal.Any(b => b.Fraction > 0.3))
            message += "Some normals get no wrong direction and others many: the direction is made around a fixed axis (+z?) and not turned " +
                "to the hemisphere of N. Build it in a frame of N (RTTools.Basis / ToWorld) or flip it when Dot(R, N) < 0.";
        else
            message += "Worst normal: " + Numbers.V(belowPerNormal.MaxBy(b => b.Fraction).N) + ".";
        return CheckOutcome.Fail(message);
    }

    /// <summary>cos(theta) and phi of a direction in the frame (T, B, N) of <see cref="RTTools.Basis"/>.</summary>
    private static (double CosTheta, double Phi) Angles(Vector3 d, Vector3 N)
    {
        RTTools.Basis(N, out Vector3 T, out Vector3 B);
        d = Vector3.Normalize(d);
        double phi = Math.Atan2(Vector3.Dot(d, B), Vector3.Dot(d, T));
        if (phi < 0) phi += 2 * Math.PI;
        return (Math.Clamp(Vector3.Dot(d, N), -1, 1), phi);
    }

    /// <summary>
    /// What the chi-square tests measured: the sum over normals, the mean cos(theta) over all directions, and the counts
    /// around the normal whose counts are furthest from equal (what a failing check describes).
    /// </summary>
    private sealed record Cells(double ChiSquare, int DegreesOfFreedom, double MeanCos, Vector3 WorstNormal, long[] WorstCounts)
    {
        /// <summary>The count of <paramref name="cell"/> around the worst normal over its expected count.</summary>
        public double Share(int cell) => WorstCounts[cell] * (double)WorstCounts.Length / WorstCounts.Sum();

        public int Fullest => Array.IndexOf(WorstCounts, WorstCounts.Max());
        public int Emptiest => Array.IndexOf(WorstCounts, WorstCounts.Min());
    }

    /// <summary>Sum over normals of the chi-square of counts in <paramref name="cells"/> equally likely cells; null if a direction is below the surface.</summary>
    private static Cells? ChiSquare(HemisphereSampler sampler, uint seed, int cells, Func<double, double, int> cellOf)
    {
        double chi = 0, sumCos = 0, worstChi = -1;
        int dof = 0;
        long total = 0;
        Vector3 worstNormal = default;
        long[] worstCounts = [];
        foreach ((Vector3 N, Vector3[] directions) in DrawAll(sampler, seed))
        {
            var counts = new long[cells];
            foreach (Vector3 d in directions)
            {
                (double cosTheta, double phi) = Angles(d, N);
                if (!(cosTheta >= -1e-4)) return null;
                sumCos += cosTheta;
                counts[Math.Clamp(cellOf(Math.Max(cosTheta, 0), phi), 0, cells - 1)]++;
            }
            double expected = (double)directions.Length / cells;
            double chiHere = counts.Sum(c => (c - expected) * (c - expected) / expected);
            chi += chiHere;
            dof += cells - 1;
            total += directions.Length;
            if (chiHere > worstChi) (worstChi, worstNormal, worstCounts) = (chiHere, N, counts);
        }
        return new Cells(chi, dof, sumCos / total, worstNormal, worstCounts);
    }

    /// <param name="describe">What the counts show, in the check's own terms (mean cos(theta), the fullest phi bin).</param>
    /// <param name="diagnose">The likely mistake, from the mean cos(theta).</param>
    private static CheckOutcome Verdict(string what, Cells? result, Func<Cells, string> describe, Func<double, string> diagnose)
    {
        if (result is not { } r)
            return CheckOutcome.Fail($"{what}: some directions point below the surface, so they are not on the hemisphere (see the hemisphere check)");
        double bound = ChiSquared.InvCDF(r.DegreesOfFreedom, 1 - ProbeTest.FalseFailureProbability);
        string statistics = $"chi^2 {F(r.ChiSquare)} with {r.DegreesOfFreedom} degrees of freedom, bound {F(bound)} (p = {ProbeTest.FalseFailureProbability:0e0})";
        if (r.ChiSquare <= bound) return CheckOutcome.Pass($"{what}: {statistics}; {describe(r)}");
        return CheckOutcome.Fail($"{what}: the counts are far from equal ({statistics}); {describe(r)}. {diagnose(r.MeanCos)}");
    }

    private static string MeanCos(Cells r) => $"mean cos(theta) {F(r.MeanCos)} (uniform: 0.5)";

    private static string Degrees(double radians) => F(Math.Round(radians * 180 / Math.PI, 1));

    private static string PhiBin(int bin, int bins) => $"phi {Degrees(2 * Math.PI * bin / bins)}-{Degrees(2 * Math.PI * (bin + 1) / bins)} degrees";

    /// <summary>The phi bins around the worst normal: how full the fullest and the emptiest are, and where the fullest lies.</summary>
    private static string PhiBins(Cells r)
    {
        int bins = r.WorstCounts.Length;
        return $"around N = {Numbers.V(r.WorstNormal)} the phi bins hold from {Numbers.F(r.Share(r.Emptiest), 2)} to {Numbers.F(r.Share(r.Fullest), 2)} times their share " +
            $"(uniform: 1; the fullest is {PhiBin(r.Fullest, bins)}, the emptiest {PhiBin(r.Emptiest, bins)})";
    }

    /// <summary>The fullest cell of equal solid angle around the worst normal, and the mean cos(theta).</summary>
    private static string SolidAngleCells(Cells r)
    {
        int c = r.Fullest, ring = c / 12;
        return $"{MeanCos(r)}; around N = {Numbers.V(r.WorstNormal)} the fullest cell (cos(theta) {Numbers.F(ring / 6.0, 2)}-{Numbers.F((ring + 1) / 6.0, 2)}, {PhiBin(c % 12, 12)}) " +
            $"holds {Numbers.F(r.Share(c), 2)} times its share, the emptiest {Numbers.F(r.Share(r.Emptiest), 2)}";
    }

    private static string DiagnoseCos(double meanCos)
    {
        if (Math.Abs(meanCos - 2.0 / 3) < 0.006)
            return "That is cosine-weighted sampling (density cos(theta) / pi, mean cos 2/3): a fine importance sampler when divided by its pdf, " +
                "but Method 1 and slide 31 multiply by 2 pi, which is right only for the uniform density 1 / (2 pi). Take cos(theta) = r1 uniform.";
        if (Math.Abs(meanCos - 2 / Math.PI) < 0.006)
            return "That is theta uniform on [0, pi/2] (mean cos 2/pi): equal steps of theta do not have equal solid angle, so directions crowd " +
                "around N. Uniform solid angle needs cos(theta) uniform: cos(theta) = r1, sin(theta) = sqrt(1 - r1^2).";
        return "Directions crowd towards or away from N; uniform solid angle needs cos(theta) = r1 with r1 uniform on [0, 1] " +
            "(normalising a random point of a cube, or of a disc, does not give that).";
    }

    private const string PhiDiagnosis = "Around N some directions are preferred: typical of normalising a random point of the cube [-1, 1]^3 " +
        "(towards the cube's corners there is more cube, so more directions). Reject points outside the unit ball before normalising, " +
        "or take phi = 2 pi r2 in a frame of N.";

    private static CheckOutcome CosThetaUniform(HemisphereSampler sampler, uint seed) =>
        Verdict("cos(theta) in 20 bins", ChiSquare(sampler, seed, 20, (c, _) => (int)(c * 20)), MeanCos, DiagnoseCos);

    private static CheckOutcome PhiUniform(HemisphereSampler sampler, uint seed) =>
        Verdict("phi in 16 bins", ChiSquare(sampler, seed, 16, (_, p) => (int)(p / (2 * Math.PI) * 16)), PhiBins, _ => PhiDiagnosis);

    private static CheckOutcome EqualSolidAngle(HemisphereSampler sampler, uint seed) =>
        Verdict("6 x 12 cells of equal solid angle (cos(theta) by phi)",
            ChiSquare(sampler, seed, 72, (c, p) => Math.Min((int)(c * 6), 5) * 12 + Math.Min((int)(p / (2 * Math.PI) * 12), 11)),
            SolidAngleCells, meanCos => Math.Abs(meanCos - 0.5) < 0.01 ? PhiDiagnosis : DiagnoseCos(meanCos));
}
