using System.Numerics;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// Fixed primary rays ("probes") into a grading scene, each with the radiance a correct kernel converges
/// to along it, and beside it the radiance each known mistake would converge to (the hypotheses), so a
/// failing grader can say which mistake the measurements match; and explainers, which read other things the
/// measurement saw (the rays a sample traced, a ratio on some of the probes) and say what they mean.
/// </summary>
public sealed class ProbeSet
{
    private readonly List<Ray> rays = new();
    private readonly List<string> places = new();
    private readonly List<Vector3> expected = new();
    private readonly List<Vector3[]> alternatives = new();
    private readonly string[] alternativeMessages;
    private readonly List<(Vector3 Factor, Func<Measurement, string?> Message)> factors = new();
    private readonly List<Func<Measurement, string?>> explainers = new();

    /// <param name="alternativeMessages">What each value passed to <see cref="Add"/> after the expected one stands for.</param>
    public ProbeSet(params string[] alternativeMessages) => this.alternativeMessages = alternativeMessages;

    /// <summary>Said when a test fails and no hypothesis matches: what else commonly goes wrong in this scene.</summary>
    public string? Hint { get; init; }

    /// <summary>
    /// Test each group's luminance, not its three channels: where one light of one colour lights every probe and nothing
    /// tints it, the three channels are one measurement three times, and testing them as three would count its noise thrice.
    /// </summary>
    public bool ScoresLuminance { get; init; }

    /// <summary>Like <see cref="Hint"/>, but said only when the measurements are too dark: the usual ways light gets lost here.</summary>
    public string? HintWhenTooDark { get; init; }

    public int Count => rays.Count;
    public IReadOnlyList<Ray> Rays => rays;
    public IReadOnlyList<Vector3> Expected => expected;

    /// <summary>Where probe <paramref name="i"/> looks, in words: the pixel and what it sees.</summary>
    public string Place(int i) => places[i];

    /// <summary>Adds a probe: its pixel, the correct value, and one value per alternative declared in the constructor.</summary>
    public void Add(Pixel pixel, Vector3 expectedValue, params Vector3[] alternativeValues) =>
        Add(pixel.Ray, pixel.ToString(), expectedValue, alternativeValues);

    /// <summary>Adds a probe: its ray, where it looks (for messages), the correct value, and one value per alternative declared in the constructor.</summary>
    public void Add(Ray ray, string place, Vector3 expectedValue, params Vector3[] alternativeValues)
    {
        if (alternativeValues.Length != alternativeMessages.Length)
            throw new ArgumentException($"{alternativeValues.Length} alternative values for {alternativeMessages.Length} declared alternatives");
        rays.Add(ray);
        places.Add(place);
        expected.Add(expectedValue);
        alternatives.Add(alternativeValues);
    }

    /// <summary>Declares the mistake that multiplies every correct value by <paramref name="factor"/> (per channel).</summary>
    public ProbeSet WithFactor(Vector3 factor, string message) => WithFactor(factor, _ => message);

    /// <summary>
    /// Declares the mistake that multiplies every correct value by <paramref name="factor"/>, with a message that depends on
    /// what else was measured; null when the measurement rules this reading out (another explains it).
    /// </summary>
    public ProbeSet WithFactor(Vector3 factor, Func<Measurement, string?> message)
    {
        factors.Add((factor, message));
        return this;
    }

    /// <inheritdoc cref="WithFactor(Vector3, Func{Measurement, string?})"/>
    public ProbeSet WithFactor(float factor, Func<Measurement, string?> message) => WithFactor(new Vector3(factor), message);

    /// <summary>
    /// Adds an explainer: when the check fails, it reads the measurement (the rays per sample, the ratio on some probes) and
    /// says what that shows, or null when it shows nothing. What explainers say comes first in the failure's message.
    /// </summary>
    public ProbeSet Explain(Func<Measurement, string?> explainer)
    {
        explainers.Add(explainer);
        return this;
    }

    public IReadOnlyList<Func<Measurement, string?>> Explainers => explainers;

    /// <summary>The pooled measured/expected ratio of the luminance over <paramref name="probes"/> (all when null).</summary>
    public double Ratio(Measurement m, IEnumerable<int>? probes = null)
    {
        double measured = 0, expectedSum = 0;
        foreach (int i in probes ?? Enumerable.Range(0, Count))
        {
            measured += RTTools.Luminance(m.Mean[3 * i], m.Mean[3 * i + 1], m.Mean[3 * i + 2]);
            expectedSum += RTTools.Luminance(expected[i]);
        }
        return expectedSum > 0 ? measured / expectedSum : double.NaN;
    }

    /// <summary>The mean over <paramref name="probes"/> (all when null) of the rays a sample traced.</summary>
    public double RaysPerSample(Measurement m, IEnumerable<int>? probes = null)
    {
        int[] which = (probes ?? Enumerable.Range(0, Count)).ToArray();
        return which.Length == 0 ? double.NaN : which.Average(i => m.RaysPerSample[i]);
    }

    /// <inheritdoc cref="WithFactor(Vector3, string)"/>
    public ProbeSet WithFactor(float factor, string message) => WithFactor(new Vector3(factor), message);

    /// <summary>Every hypothesis the measurement leaves possible: its message and its value at each probe.</summary>
    public IEnumerable<(string Message, Func<int, Vector3> Value)> Hypotheses(Measurement m)
    {
        for (int a = 0; a < alternativeMessages.Length; a++)
        {
            int k = a;
            yield return (alternativeMessages[k], i => alternatives[i][k]);
        }
        foreach ((Vector3 factor, Func<Measurement, string?> message) in factors)
            if (message(m) is { } said)
                yield return (said, i => expected[i] * factor);
    }
}
