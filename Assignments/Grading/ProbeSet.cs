using System.Numerics;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// Fixed primary rays ("probes") into a grading scene, each with the radiance a correct kernel converges
/// to along it, and beside it the radiance each known mistake would converge to (the hypotheses), so a
/// failing grader can say which mistake the measurements match.
/// </summary>
public sealed class ProbeSet
{
    private readonly List<Ray> rays = new();
    private readonly List<Vector3> expected = new();
    private readonly List<Vector3[]> alternatives = new();
    private readonly string[] alternativeMessages;
    private readonly List<(Vector3 Factor, string Message)> factors = new();

    /// <param name="alternativeMessages">What each value passed to <see cref="Add"/> after the expected one stands for.</param>
    public ProbeSet(params string[] alternativeMessages) => this.alternativeMessages = alternativeMessages;

    /// <summary>Said when a test fails and no hypothesis matches: what else commonly goes wrong in this scene.</summary>
    public string? Hint { get; init; }

    /// <summary>Like <see cref="Hint"/>, but said only when the measurements are too dark: the usual ways light gets lost here.</summary>
    public string? HintWhenTooDark { get; init; }

    public int Count => rays.Count;
    public IReadOnlyList<Ray> Rays => rays;
    public IReadOnlyList<Vector3> Expected => expected;

    /// <summary>Adds a probe: its ray, the correct value, and one value per alternative declared in the constructor.</summary>
    public void Add(Ray ray, Vector3 expectedValue, params Vector3[] alternativeValues)
    {
        if (alternativeValues.Length != alternativeMessages.Length)
            throw new ArgumentException($"{alternativeValues.Length} alternative values for {alternativeMessages.Length} declared alternatives");
        rays.Add(ray);
        expected.Add(expectedValue);
        alternatives.Add(alternativeValues);
    }

    /// <summary>Declares the mistake that multiplies every correct value by <paramref name="factor"/> (per channel).</summary>
    public ProbeSet WithFactor(Vector3 factor, string message)
    {
        factors.Add((factor, message));
        return this;
    }

    /// <inheritdoc cref="WithFactor(Vector3, string)"/>
    public ProbeSet WithFactor(float factor, string message) => WithFactor(new Vector3(factor), message);

    /// <summary>Every hypothesis: its message and its value at each probe.</summary>
    public IEnumerable<(string Message, Func<int, Vector3> Value)> Hypotheses()
    {
        for (int a = 0; a < alternativeMessages.Length; a++)
        {
            int k = a;
            yield return (alternativeMessages[k], i => alternatives[i][k]);
        }
        foreach ((Vector3 factor, string message) in factors)
            yield return (message, i => expected[i] * factor);
    }
}
