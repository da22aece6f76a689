using System.Diagnostics;
using System.Numerics;
using System.Runtime.CompilerServices;
using PathTracing.Assignments.Grading;
using PathTracing.Kernels;
using Xunit;

namespace PathTracing.Tests.Grading;

/// <summary>
/// Time limits: a check that runs out of time fails, says whether the code is stuck or merely slow, stops its measuring
/// threads, and the rest of its exercise is skipped, so that a looping exercise costs one time limit and not one per check.
/// </summary>
[Trait("Category", "Grading")]
public sealed class TimeLimitTests
{
    /// <summary>Method 2 stuck in a loop that never ends (until the test lets it go).</summary>
    private sealed class Looping(Scene scene, Func<bool> stop) : Method2(scene)
    {
        protected override Vector3 AreaLight(in Ray ray, Material material, ref Rng rng)
        {
            while (!stop()) rng.RandomFloat();
            return Vector3.Zero;
        }
    }

    /// <summary>The reference Method 2, made slow: every sample also spins for about <paramref name="microseconds"/> and is counted.</summary>
    private sealed class Slow(Scene scene, int microseconds, StrongBox<long> samples) : Method2(scene)
    {
        protected override Vector3 AreaLight(in Ray ray, Material material, ref Rng rng)
        {
            Interlocked.Increment(ref samples.Value);
            long end = Stopwatch.GetTimestamp() + microseconds * Stopwatch.Frequency / 1_000_000;
            while (Stopwatch.GetTimestamp() < end) rng.RandomFloat();
            return base.AreaLight(ray, material, ref rng);
        }
    }

    private static readonly Check FirstMethod2Check = Graders.All.First(c => c.Exercise == Graders.Method2);

    [Fact]
    public void A_looping_exercise_costs_one_time_limit_and_its_later_checks_are_skipped()
    {
        bool released = false;
        Submission looping = Submission.Reference with { Name = "looping", Method2 = s => new Looping(s, () => Volatile.Read(ref released)) };
        try
        {
            var clock = Stopwatch.StartNew();
            GradeReport report = Graders.Grade(looping, 1, [3], TimeLimitPolicy.Fixed(TimeSpan.FromSeconds(1)));
            clock.Stop();
            CheckResult first = report.Results[0];
            Assert.True(first.TimedOut, first.Message);
            Assert.Contains("endless loop", first.Message);
            Assert.All(report.Results.Skip(1), r =>
            {
                Assert.Equal(CheckStatus.Skipped, r.Status);
                Assert.Contains("an earlier check timed out", r.Message);
            });
            Assert.True(clock.Elapsed < TimeSpan.FromSeconds(3), $"grading the looping exercise took {clock.Elapsed.TotalSeconds:F1} s, for a limit of 1 s");
        }
        finally
        {
            Volatile.Write(ref released, true);
        }
    }

    [Fact]
    public void Slow_code_is_told_it_is_slow_not_endless_and_its_threads_stop_when_the_time_is_up()
    {
        var samples = new StrongBox<long>(0);
        Submission slow = Submission.Reference with { Name = "slow", Method2 = s => new Slow(s, 2000, samples) };
        CheckResult result = Graders.Run(FirstMethod2Check, slow, 1, TimeSpan.FromSeconds(1));
        Assert.True(result.TimedOut, result.Message);
        Assert.Contains("not an endless loop", result.Message);
        Assert.Contains("Russian roulette", result.Message);
        // Each measuring thread finishes the sample it is in (2 ms) and stops.
        Thread.Sleep(100);
        long afterTheLimit = Interlocked.Read(ref samples.Value);
        Thread.Sleep(300);
        Assert.Equal(afterTheLimit, Interlocked.Read(ref samples.Value));
    }

    [Fact]
    public void The_limit_is_a_multiple_of_the_references_time_for_the_same_check_with_a_floor_and_the_message_says_so()
    {
        Submission other = Submission.Reference with { Name = "not the reference" };
        TimeSpan reference = ReferenceTimes.Of(FirstMethod2Check, 1);
        TimeLimit limit = TimeLimitPolicy.Default.For(FirstMethod2Check, other, 1);
        Assert.Equal(reference, limit.Reference);
        Assert.Equal(Math.Max(10, 50 * reference.TotalSeconds), limit.Duration.TotalSeconds, 3);

        // A tiny floor and a factor of 2, and code 100 times slower than the reference: it times out, and says by what rule.
        var samples = new StrongBox<long>(0);
        Submission slow = Submission.Reference with { Name = "slow", Method2 = s => new Slow(s, 1000, samples) };
        CheckResult result = Graders.Run(FirstMethod2Check, slow, 1, new TimeLimitPolicy(TimeSpan.FromSeconds(0.2), 2));
        Assert.True(result.TimedOut, result.Message);
        Assert.Contains("(2 times the", result.Message);
        Assert.Contains("s the reference takes for this check", result.Message);
        Assert.Contains("times slower than the reference", result.Message);
    }
}
