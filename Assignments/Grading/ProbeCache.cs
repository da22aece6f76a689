using System.Collections.Concurrent;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// Probe sets by name, made once per process: their exact values (quadratures with shadow rays) depend on neither
/// the submission nor the seed, and the test suite grades dozens of submissions against the same ones.
/// </summary>
public static class ProbeCache
{
    private static readonly ConcurrentDictionary<string, Lazy<ProbeSet>> Sets = new();

    public static ProbeSet Get(string key, Func<ProbeSet> make) => Sets.GetOrAdd(key, _ => new Lazy<ProbeSet>(make)).Value;
}
