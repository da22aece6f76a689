using System.Reflection;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// Every check of the assignment, per exercise, and the grading loop the xunit graders and the report
/// command share. A check that meets a <see cref="NotImplementedException"/> is not attempted (0 points);
/// any other exception fails it with the exception's message, never crashing the run.
/// </summary>
public static class Graders
{
    public static readonly Exercise DiffuseReflection = new(1, "DiffuseReflection: uniform hemisphere directions", "15-16, 21",
        "Exercise1-DiffuseReflection/StudentSampling.cs");
    public static readonly Exercise Method1 = new(2, "Method 1: hemisphere sampling", "13-16, 21", "Exercise2-Method1/StudentMethod1.cs");
    public static readonly Exercise Method2 = new(3, "Method 2: light sampling", "17-20, 22", "Exercise3-Method2/StudentMethod2.cs");
    public static readonly Exercise PathTracer = new(4, "Path tracer: diffuse", "28-31, 36", "Exercise4-PathTracer/StudentPathTracer.cs");
    public static readonly Exercise Mirrors = new(5, "Mirrors: tinted and partial", "37", "Exercise5-Mirrors/StudentMirrorPathTracer.cs");
    public static readonly Exercise Glass = new(6, "Glass with Fresnel", "38", "Exercise6-Glass/StudentGlassPathTracer.cs");

    public static IReadOnlyList<Exercise> Exercises { get; } = [DiffuseReflection, Method1, Method2, PathTracer, Mirrors, Glass];

    /// <summary>The checks, in exercise order.</summary>
    public static IReadOnlyList<Check> All { get; } =
    [
        .. SamplingChecks.All,
        .. Method1Checks.All,
        .. Method2Checks.All,
        .. PathTracerChecks.All,
        .. MirrorChecks.All,
        .. GlassChecks.All,
    ];

    /// <summary>The check with this <see cref="Check.Id"/>.</summary>
    public static Check Get(string id) => All.FirstOrDefault(c => c.Id == id)
        ?? throw new KeyNotFoundException($"no check '{id}'; checks: {string.Join(", ", All.Select(c => c.Id))}");

    /// <summary>
    /// How long one check may take before it fails as "endless": every check takes a few seconds at most, even in a
    /// Debug build; a submission that loops for ever (a rejection sampler that never accepts, a path that never ends)
    /// must not hang the grading.
    /// </summary>
    public static readonly TimeSpan DefaultTimeLimit = TimeSpan.FromSeconds(60);

    /// <summary>Runs one check on a submission, on its own thread, for at most <paramref name="timeLimit"/> (default <see cref="DefaultTimeLimit"/>).</summary>
    public static CheckResult Run(Check check, Submission submission, uint seed, TimeSpan? timeLimit = null)
    {
        CheckResult? result = null;
        var worker = new Thread(() => result = RunHere(check, submission, seed), 64 * 1024 * 1024)
        {
            IsBackground = true,
            Name = $"grading {check.Id}",
        };
        worker.Start();
        TimeSpan limit = timeLimit ?? DefaultTimeLimit;
        if (!worker.Join(limit))
            return new CheckResult(check, CheckStatus.Failed, 0,
                $"the code under test ran for more than {limit.TotalSeconds:0} s: an endless loop, or a path that never ends (add a depth limit)?");
        return result!;
    }

    private static CheckResult RunHere(Check check, Submission submission, uint seed)
    {
        try
        {
            CheckOutcome outcome = check.Run(submission, seed);
            return new CheckResult(check, outcome.Passed ? CheckStatus.Passed : CheckStatus.Failed, outcome.Passed ? check.Points : 0, outcome.Message);
        }
        catch (Exception e) when (NotImplemented(e) is { } missing)
        {
            return new CheckResult(check, CheckStatus.NotAttempted, 0, $"not attempted: {missing.Message}");
        }
        catch (Exception e)
        {
            Exception inner = Innermost(e);
            return new CheckResult(check, CheckStatus.Failed, 0,
                $"the code under test threw {inner.GetType().Name}: {inner.Message}{FirstFrame(inner)}");
        }
    }

    /// <summary>Runs every check (or those of <paramref name="exercises"/>) on a submission.</summary>
    public static GradeReport Grade(Submission submission, uint seed, IEnumerable<int>? exercises = null)
    {
        HashSet<int>? only = exercises?.ToHashSet();
        var results = All.Where(c => only is null || only.Contains(c.Exercise.Number)).Select(c => Run(c, submission, seed)).ToList();
        return new GradeReport(submission.Name, seed, results);
    }

    private static NotImplementedException? NotImplemented(Exception e) => e switch
    {
        NotImplementedException n => n,
        AggregateException a => a.Flatten().InnerExceptions.Select(NotImplemented).FirstOrDefault(n => n is not null),
        TargetInvocationException { InnerException: { } inner } => NotImplemented(inner),
        _ => null,
    };

    private static Exception Innermost(Exception e) => e switch
    {
        AggregateException a when a.Flatten().InnerExceptions.Count > 0 => Innermost(a.Flatten().InnerExceptions[0]),
        TargetInvocationException { InnerException: { } inner } => Innermost(inner),
        _ => e,
    };

    private static string FirstFrame(Exception e)
    {
        string? line = e.StackTrace?.Split('\n').Select(l => l.Trim()).FirstOrDefault(l => l.Length > 0);
        return line is null ? "" : $" ({line})";
    }
}
