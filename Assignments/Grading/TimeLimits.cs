using System.Collections.Concurrent;
using System.Diagnostics;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// How long a check may run: <see cref="Factor"/> times what the reference takes for the same check on the same machine,
/// but at least <see cref="Floor"/>. Scaled by the reference, the limit follows the machine (half a CPU on Gradescope, two
/// cores in CI) and the check (a few milliseconds for a distribution test, a second for a path tracer in a box): correct
/// code that is many times slower than the reference passes, and an endless loop costs one limit, not a minute per check.
/// </summary>
public sealed record TimeLimitPolicy(TimeSpan Floor, double Factor)
{
    /// <summary>
    /// 50 times the reference, at least 10 s. The reference's checks take 0.01 to 0.3 s in Release on 2 cores, so the floor
    /// decides for most; a submission whose six exercises all loop still grades within about 6 x 10 s.
    /// </summary>
    public static TimeLimitPolicy Default { get; } = new(TimeSpan.FromSeconds(10), 50);

    /// <summary>One fixed limit for every check, whatever the reference takes.</summary>
    public static TimeLimitPolicy Fixed(TimeSpan limit) => new(limit, 0);

    /// <summary>The limit for <paramref name="check"/> graded on <paramref name="submission"/>.</summary>
    public TimeLimit For(Check check, Submission submission, uint seed)
    {
#if HANDOUT
        // The student edition has no reference to time: every check gets the floor.
        return new TimeLimit(Floor, null, this);
#else
        // The reference is not measured against itself: it is known to finish, and gets the old fixed minute.
        if (ReferenceEquals(submission, Submission.Reference)) return new TimeLimit(Graders.DefaultTimeLimit, null, this);
        if (Factor <= 0) return new TimeLimit(Floor, null, this);
        TimeSpan reference = ReferenceTimes.Of(check, seed);
        TimeSpan scaled = TimeSpan.FromTicks((long)(Factor * reference.Ticks));
        return new TimeLimit(scaled > Floor ? scaled : Floor, reference, this);
#endif
    }
}

/// <summary>The time a check may take, and what it was derived from (for the message of a check that ran out of it).</summary>
public sealed record TimeLimit(TimeSpan Duration, TimeSpan? Reference, TimeLimitPolicy Policy)
{
    private static string S(TimeSpan t) => Numbers.F(t.TotalSeconds, t.TotalSeconds < 1 ? 3 : 1);

    /// <summary>"10 s (50 times the reference's 0.084 s, at least 10 s)".</summary>
    public override string ToString() => Reference is { } r
        ? $"{S(Duration)} s ({Numbers.F(Policy.Factor, 0)} times the {S(r)} s the reference takes for this check, at least {S(Policy.Floor)} s)"
        : $"{S(Duration)} s";
}

#if !HANDOUT
/// <summary>
/// How long the reference takes for each check, measured once per process with the first seed asked for (including
/// the first run's set-up: the probes' exact values, the JIT), on a check thread of its own as a submission's runs.
/// </summary>
public static class ReferenceTimes
{
    private static readonly ConcurrentDictionary<string, Lazy<TimeSpan>> Times = new();

    public static TimeSpan Of(Check check, uint seed) => Times.GetOrAdd(check.Id, _ => new Lazy<TimeSpan>(() => Measure(check, seed))).Value;

    private static TimeSpan Measure(Check check, uint seed)
    {
        var clock = Stopwatch.StartNew();
        Graders.Run(check, Submission.Reference, seed);
        return clock.Elapsed;
    }
}
#endif
