using System.Globalization;
using System.Numerics;
using MathNet.Numerics.Distributions;
using PathTracing.Kernels;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// The mean test of the estimator graders: is a kernel's measured mean along every probe consistent with
/// the exact value, given the measured noise? Each group of probes and channel gives z = (mean - expected) / standard
/// error; under a correct kernel the z are close to N(0, 1), so sum z^2 is chi-square with one degree of
/// freedom per score and no |z| is large. A wrong kernel's bias does not shrink with the sample count
/// while the standard error does, so its z grow as the square root of the samples.
/// </summary>
public static class ProbeTest
{
    /// <summary>
    /// The probability that a correct kernel fails one test by chance: 1e-7, so that over the ~30 checks
    /// and 20 seeds of the robustness run a false failure is not expected (6e-5). Wrong solutions in the
    /// catalogue miss by tens of standard errors, so this costs no power.
    /// </summary>
    public const double FalseFailureProbability = 1e-7;

    /// <summary>
    /// The smallest error taken as real, relative to the value: float rounding and the quadrature of the
    /// exact values are good to 1e-4, and an estimator with no noise (a mirror seeing the sky) would
    /// otherwise fail on rounding alone.
    /// </summary>
    public const double RelativeTolerance = 1e-3;

    /// <summary>Measures <paramref name="kernel"/> on <paramref name="probes"/> and tests the means.</summary>
    public static CheckOutcome Run(IKernel kernel, ProbeSet probes, int samplesPerProbe, uint seed, string what)
    {
        Measurement m = Measurement.Of(kernel, probes.Rays, samplesPerProbe, seed);
        return Evaluate(probes, m, what);
    }

    /// <summary>
    /// The two-sample form, where no exact value is known: <paramref name="reference"/> is measured along the same rays with
    /// an unrelated seed, its means stand for the expected values and its noise is added to the tested kernel's.
    /// </summary>
    public static CheckOutcome RunAgainst(IKernel kernel, IKernel reference, IReadOnlyList<Pixel> pixels, int samplesPerProbe, uint seed,
        string what, string? hint = null)
    {
        Ray[] rays = pixels.Select(p => p.Ray).ToArray();
        Measurement theirs = Measurement.Of(reference, rays, samplesPerProbe, seed ^ 0x5EED5EEDu);
        return RunAgainst(kernel, theirs, pixels, seed, what, hint);
    }

    /// <summary>
    /// <see cref="RunAgainst(IKernel, IKernel, IReadOnlyList{Pixel}, int, uint, string, string?)"/> against the reference's
    /// measurement made already (the student edition stores it: <see cref="StoredReferences"/>), with as many samples.
    /// </summary>
    public static CheckOutcome RunAgainst(IKernel kernel, Measurement theirs, IReadOnlyList<Pixel> pixels, uint seed, string what, string? hint = null)
    {
        Ray[] rays = pixels.Select(p => p.Ray).ToArray();
        int samplesPerProbe = theirs.SamplesPerProbe;
        var probes = new ProbeSet { Hint = hint };
        for (int i = 0; i < rays.Length; i++)
            probes.Add(pixels[i], new Vector3((float)theirs.Mean[3 * i], (float)theirs.Mean[3 * i + 1], (float)theirs.Mean[3 * i + 2]));
        probes.WithFactor(0.5f, "radiance is about half the reference's: light is lost at every bounce or paths end too early")
            .WithFactor(2, "radiance is about twice the reference's: energy is created (a missing cosine? a factor applied twice?)");
        Measurement m = Measurement.Of(kernel, rays, samplesPerProbe, seed);
        return Evaluate(probes, m, what, theirs);
    }

    /// <summary>The test's verdict on a measurement, with a diagnosis when it fails.</summary>
    public static CheckOutcome Evaluate(ProbeSet probes, Measurement m, string what, Measurement? referenceNoise = null)
    {
        Vector3 scale = Vector3.Zero;
        for (int i = 0; i < probes.Count; i++) scale += probes.Expected[i] / probes.Count;
        Score correct = ScoreOf(probes, m, i => probes.Expected[i], scale, referenceNoise);
        double bound = ChiSquared.InvCDF(correct.Count, 1 - FalseFailureProbability);
        double zBound = Normal.InvCDF(0, 1, 1 - FalseFailureProbability / (2 * correct.Count));
        string ratio = RatioText(probes, m);
        string statistics = string.Create(CultureInfo.InvariantCulture,
            $"chi^2 {correct.ChiSquare:F1} over {correct.Count} group means of {probes.Count} probes (bound {bound:F1}), max |z| {correct.MaxAbsZ:F1} (bound {zBound:F1}), {m.SamplesPerProbe} samples each");
        if (m.InvalidSamples > 0)
            return CheckOutcome.Fail($"{what}: {m.InvalidSamples} of {m.TotalSamples} samples were NaN or infinite (a division by zero, " +
                "a zero-length vector normalised, or a pdf of 0?); radiance must be a finite colour");
        if (m.NegativeSamples > 0)
            return CheckOutcome.Fail($"{what}: {m.NegativeSamples} of {m.TotalSamples} samples had negative radiance: a cosine below zero " +
                "was used (a direction below the surface, or a light seen from behind); light is never negative");
        if (correct.ChiSquare <= bound && correct.MaxAbsZ <= zBound)
            return CheckOutcome.Pass($"{what}: agrees with the {(referenceNoise is null ? "exact values" : "reference kernel")} (measured/expected {ratio}; {statistics})");

        string diagnosis = Diagnose(probes, m, scale, correct, bound, referenceNoise);
        return CheckOutcome.Fail($"{what}: measured/expected {ratio}, not 1 within the noise ({statistics}). {FurthestOff(probes, m, correct.Worst)}. {diagnosis}");
    }

    /// <summary>
    /// The probe furthest from its expected value in the group that is furthest off: where it looks and what it measured,
    /// "furthest off: pixel (5, 7) of 12 x 12 (from the top left), which sees the floor: measured (0.1, 0.1, 0.08), expected (0.31, 0.27, 0.22)".
    /// </summary>
    private static string FurthestOff(ProbeSet probes, Measurement m, int group)
    {
        int groups = Math.Min(Groups, probes.Count);
        int first = group * probes.Count / groups, end = (group + 1) * probes.Count / groups;
        int worst = Enumerable.Range(first, end - first).MaxBy(i => Math.Abs(RTTools.Luminance(m.Mean[3 * i], m.Mean[3 * i + 1], m.Mean[3 * i + 2]) -
            RTTools.Luminance(probes.Expected[i])));
        var measured = new Vector3((float)m.Mean[3 * worst], (float)m.Mean[3 * worst + 1], (float)m.Mean[3 * worst + 2]);
        return $"Furthest off: {probes.Place(worst)}: measured {Numbers.V(measured)}, expected {Numbers.V(probes.Expected[worst])}";
    }

    /// <summary>
    /// What a failing measurement shows, in the lecture's terms: first what the explainers read in it (the rays a sample traced,
    /// a ratio on some probes), then the known mistakes whose values it matches, else a constant factor if one fits everywhere,
    /// else the scene's hints.
    /// </summary>
    private static string Diagnose(ProbeSet probes, Measurement m, Vector3 scale, Score correct, double bound, Measurement? referenceNoise)
    {
        string explained = string.Join(" ", probes.Explainers.Select(e => e(m)).Where(e => e is not null));
        string Then(string rest) => explained.Length == 0 ? rest : rest.Length == 0 ? explained : $"{explained} {rest}";
        var scored = probes.Hypotheses(m).Select(h => (h.Message, Score: ScoreOf(probes, m, h.Value, scale, referenceNoise)))
            .OrderBy(h => h.Score.ChiSquare).ToList();
        // Some mistakes are indistinguishable in a scene (both cosines are equal under a parallel light): name all that fit.
        var matching = scored.Where(h => h.Score.ChiSquare <= 3 * bound).Select(h => h.Message).Distinct().ToList();
        if (matching.Count > 0)
            return Then($"The measurements match this mistake: {string.Join(" Or, as likely here: ", matching)}");
        if (scored.Count > 0 && scored[0].Score.ChiSquare <= 0.1 * correct.ChiSquare)
            return Then($"The nearest known mistake: {scored[0].Message}");
        if (explained.Length > 0) return explained;
        if (ConstantFactor(probes, m, scale, bound, referenceNoise) is { } constant) return constant;
        double ratio = probes.Ratio(m);
        string hints = string.Join(" ", new[] { probes.Hint, ratio < 1 ? probes.HintWhenTooDark : null }.Where(h => h is not null));
        return (hints.Length > 0 ? hints + " " : "") + "It matches none of the usual mistakes exactly; compare your code line by line with the slide's listing.";
    }

    /// <summary>
    /// When every probe is off by the same factor k (the hypothesis "k times the expected value" passes the test that the
    /// correct values failed), that factor and what factors like it mean: a constant factor is a missing or extra term of
    /// the estimator, not a geometric mistake (which would vary across the image).
    /// </summary>
    private static string? ConstantFactor(ProbeSet probes, Measurement m, Vector3 scale, double bound, Measurement? referenceNoise)
    {
        double k = probes.Ratio(m);
        if (!double.IsFinite(k) || k <= 0) return null;
        var factor = new Vector3((float)k);
        if (ScoreOf(probes, m, i => probes.Expected[i] * factor, scale, referenceNoise).ChiSquare > 3 * bound) return null;
        string meaning = k > 1
            ? "energy is created: a term applied twice, or a division missing"
            : "light is lost: a term applied twice (a probability multiplied in where choosing with it already accounts for it), or a factor missing";
        foreach ((double value, string name) in NamedFactors)
            if (Math.Abs(k / value - 1) < 0.02) meaning = $"{name}; {meaning}";
        return $"Every probe is about {Numbers.F(k, 3)} times its expected value, the same factor everywhere: {meaning}.";
    }

    private static readonly (double Value, string Name)[] NamedFactors =
    [
        (2, "a factor of 2"), (0.5, "a factor of 1/2"), (Math.PI, "a factor of pi"), (1 / Math.PI, "a factor of 1/pi"),
        (2 * Math.PI, "a factor of 2 pi"), (1 / (2 * Math.PI), "a factor of 1/(2 pi)"), (4.0 / 3, "a factor of 4/3"), (0.75, "a factor of 3/4"),
    ];

    /// <param name="Worst">The group with the largest |z|.</param>
    private readonly record struct Score(double ChiSquare, int Count, double MaxAbsZ, int Worst);

    /// <summary>
    /// How many groups the probes are pooled into before testing. A probe lit by a rare event (a small light found by a
    /// hemisphere ray, a path that survives Russian roulette) has, over a few hundred samples, a sample variance far below
    /// its true variance, or none at all; the mean of a group of neighbouring probes has many more samples, its variance
    /// estimate is sound and its z close to Gaussian. Groups follow the probes' order (image rows), so a mistake that
    /// grows across the image (a missing cosine, a missing 1 / dist^2) still shows as a pattern between groups.
    /// </summary>
    public const int Groups = 16;

    private static Score ScoreOf(ProbeSet probes, Measurement m, Func<int, Vector3> value, Vector3 scale, Measurement? referenceNoise)
    {
        double chi = 0, maxAbsZ = 0;
        int count = 0, worst = 0;
        int groups = Math.Min(Groups, probes.Count);
        for (int g = 0; g < groups; g++)
        {
            int first = g * probes.Count / groups, end = (g + 1) * probes.Count / groups;
            int n = end - first;
            if (probes.ScoresLuminance)
            {
                double expected = 0, mean = 0, variance = 0;
                for (int i = first; i < end; i++)
                {
                    expected += RTTools.Luminance(value(i)) / n;
                    mean += RTTools.Luminance(m.Mean[3 * i], m.Mean[3 * i + 1], m.Mean[3 * i + 2]) / n;
                    variance += (m.LuminanceVarianceOfMean[i] + (referenceNoise?.LuminanceVarianceOfMean[i] ?? 0)) / ((double)n * n);
                }
                double floor = RelativeTolerance * Math.Max(Math.Abs(expected), 0.05 * RTTools.Luminance(scale) + 1e-6);
                double z = (mean - expected) / Math.Sqrt(variance + floor * floor);
                chi += z * z;
                count++;
                if (Math.Abs(z) > maxAbsZ) (maxAbsZ, worst) = (Math.Abs(z), g);
                continue;
            }
            for (int c = 0; c < 3; c++)
            {
                double expected = 0, mean = 0, variance = 0;
                for (int i = first; i < end; i++)
                {
                    expected += value(i)[c] / n;
                    mean += m.Mean[3 * i + c] / n;
                    variance += (m.VarianceOfMean[3 * i + c] + (referenceNoise?.VarianceOfMean[3 * i + c] ?? 0)) / ((double)n * n);
                }
                double floor = RelativeTolerance * Math.Max(Math.Abs(expected), 0.05 * scale[c] + 1e-6);
                double z = (mean - expected) / Math.Sqrt(variance + floor * floor);
                chi += z * z;
                count++;
                if (Math.Abs(z) > maxAbsZ)
                {
                    maxAbsZ = Math.Abs(z);
                    worst = g;
                }
            }
        }
        return new Score(chi, count, maxAbsZ, worst);
    }

    private static string RatioText(ProbeSet probes, Measurement m)
    {
        var parts = new string[3];
        for (int c = 0; c < 3; c++)
        {
            double measured = 0, expected = 0;
            for (int i = 0; i < probes.Count; i++)
            {
                measured += m.Mean[3 * i + c];
                expected += probes.Expected[i][c];
            }
            parts[c] = expected > 0 ? (measured / expected).ToString("0.000", CultureInfo.InvariantCulture) : "-";
        }
        return parts.Distinct().Count() == 1 ? parts[0] : $"(R {parts[0]}, G {parts[1]}, B {parts[2]})";
    }
}
