using System.Diagnostics;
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
    /// How long one check of the reference may take (the reference is not timed against itself). Every other submission's
    /// check gets <see cref="TimeLimitPolicy.Default"/>: 50 times the reference's own time for it, at least 10 s.
    /// </summary>
    public static readonly TimeSpan DefaultTimeLimit = TimeSpan.FromSeconds(60);

    /// <summary>Runs one check on a submission for at most <paramref name="timeLimit"/> (always the same limit, whatever the reference takes).</summary>
    public static CheckResult Run(Check check, Submission submission, uint seed, TimeSpan timeLimit) =>
        Run(check, submission, seed, TimeLimitPolicy.Fixed(timeLimit));

    /// <summary>
    /// Runs one check on a submission, on its own thread, within the time <paramref name="policy"/> (default
    /// <see cref="TimeLimitPolicy.Default"/>) gives it. When the time is up the check fails, and its measuring threads stop at
    /// their next sample; a thread stuck inside one sample for ever is abandoned (a background thread: the report command
    /// runs the checks in a worker process, which it ends, see Assignments/Grade).
    /// </summary>
    public static CheckResult Run(Check check, Submission submission, uint seed, TimeLimitPolicy? policy = null)
    {
        TimeLimit limit = (policy ?? TimeLimitPolicy.Default).For(check, submission, seed);
        using var cancel = new CancellationTokenSource();
        var context = new CheckContext(cancel.Token);
        CheckResult? result = null;
        var worker = new Thread(() =>
        {
            CheckContext.Enter(context);
            result = RunHere(check, submission, seed);
        }, Workers.StackBytes)
        {
            IsBackground = true,
            Name = $"grading {check.Id}",
        };
        worker.Start();
        if (worker.Join(limit.Duration)) return result!;
        cancel.Cancel();
        return new CheckResult(check, CheckStatus.Failed, 0, OutOfTime(limit, context)) { TimedOut = true };
    }

    /// <summary>
    /// Why a check ran out of time, from what it did meanwhile: if no sample has finished for a third of the limit, the code
    /// is stuck (an endless loop); if samples were still finishing, it is slow, and by how much at least.
    /// </summary>
    private static string OutOfTime(TimeLimit limit, CheckContext context)
    {
        TimeSpan idle = context.SinceLastProgress;
        long done = context.SamplesDone, planned = context.SamplesPlanned;
        string ran = $"the code under test was still running when this check's time was up, after {limit}";
        if (done == 0 || idle >= limit.Duration / 3)
            return $"{ran}, and no sample had finished for the last {Numbers.F(idle.TotalSeconds, 1)} s: an endless loop? (a loop whose " +
                "condition never changes, a rejection loop that never accepts, a path that never ends: end paths with Russian roulette, " +
                "slide 36, or a depth limit). The exercise's remaining checks are skipped.";
        string pace = "";
        if (limit.Reference is { } reference && planned > done)
        {
            double slower = limit.Duration / reference * planned / done;
            pace = $" at least {Numbers.F(slower, 0)} times slower than the reference:";
        }
        return $"{ran}. It is not an endless loop: samples were still finishing ({done} of at least {planned}, the last " +
            $"{idle.TotalSeconds.ToString("0.00", System.Globalization.CultureInfo.InvariantCulture)} s before the limit), but the code is{pace} " +
            "too slow to grade. Does one sample do the work of many (a loop of paths inside Sample), or do paths bounce thousands of times? " +
            "One path a sample is enough; end paths with Russian roulette (slide 36) or a depth limit of about 64. The exercise's remaining " +
            "checks are skipped.";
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
                $"the code under test threw {inner.GetType().Name}: {inner.Message.TrimEnd('.')}{WhereThrown(inner)}");
        }
    }

    /// <summary>
    /// Runs every check (or those of <paramref name="exercises"/>) on a submission. After a check that ran out of time, the
    /// rest of its exercise is skipped: the same code would most likely loop again, and each wait would cost a time limit.
    /// </summary>
    public static GradeReport Grade(Submission submission, uint seed, IEnumerable<int>? exercises = null, TimeLimitPolicy? policy = null)
    {
        HashSet<int>? only = exercises?.ToHashSet();
        var results = new List<CheckResult>();
        var timedOut = new Dictionary<Exercise, Check>();
        foreach (Check check in All.Where(c => only is null || only.Contains(c.Exercise.Number)))
        {
            CheckResult result = timedOut.TryGetValue(check.Exercise, out Check? earlier)
                ? SkippedAfterTimeOut(check, earlier)
                : Run(check, submission, seed, policy);
            if (result.TimedOut) timedOut[check.Exercise] = check;
            results.Add(result);
        }
        return new GradeReport(submission.Name, seed, results);
    }

    /// <summary>The result of a check not run because <paramref name="earlier"/>, of the same exercise, ran out of time.</summary>
    public static CheckResult SkippedAfterTimeOut(Check check, Check earlier) => new(check, CheckStatus.Skipped, 0,
        $"skipped: an earlier check timed out ('{earlier.Name}'), so this exercise's code would most likely not finish here either");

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

    /// <summary>
    /// Where <paramref name="e"/> was thrown, in the terms of the code under test: its innermost frame that is neither the
    /// framework's, the graders' nor .NET's ("in StudentMethod2.AreaLight, StudentMethod2.cs line 23"), and the framework
    /// method it was inside when that is where the exception came from ("inside Scene.GetMaterial, which that line called").
    /// A student's Release build has a pdb beside it, so the line is known.
    /// </summary>
    public static string WhereThrown(Exception e)
    {
        StackFrame[] frames = new StackTrace(e, fNeedFileInfo: true).GetFrames();
        if (frames.Length == 0) return "";
        int own = Array.FindIndex(frames, f => IsCodeUnderTest(f.GetMethod()));
        if (own < 0) return $" ({Describe(frames[0])})";
        string where = $", in {Describe(frames[own])}";
        // The framework method the exception came out of, if any (an inlined one, such as Scene.GetMaterial, has no frame).
        int framework = Array.FindIndex(frames, 0, own, f => f.GetMethod()?.DeclaringType?.Assembly == typeof(Scene).Assembly);
        return framework < 0 ? where : $"{where}, inside {Name(frames[framework].GetMethod())}, which that line called";
    }

    private static readonly Assembly[] NotUnderTest = [typeof(Scene).Assembly, typeof(Scenes.SceneLibrary).Assembly, typeof(Graders).Assembly];

    private static bool IsCodeUnderTest(MethodBase? method)
    {
        Assembly? assembly = method?.DeclaringType?.Assembly;
        if (assembly is null || NotUnderTest.Contains(assembly)) return false;
        string name = assembly.GetName().Name ?? "";
        return !(name.StartsWith("System", StringComparison.Ordinal) || name.StartsWith("Microsoft", StringComparison.Ordinal) ||
            name.StartsWith("xunit", StringComparison.Ordinal));
    }

    /// <summary>"StudentMethod2.AreaLight, StudentMethod2.cs line 23" (the file and line when the pdb gives them).</summary>
    private static string Describe(StackFrame frame)
    {
        string method = Name(frame.GetMethod());
        string? file = frame.GetFileName();
        int line = frame.GetFileLineNumber();
        return file is null || line == 0 ? method : $"{method}, {Path.GetFileName(file)} line {line}";
    }

    /// <summary>The type and method as written in the source, not as compiled: a lambda's or a local function's enclosing names.</summary>
    private static string Name(MethodBase? method)
    {
        if (method is null) return "an unknown method";
        Type? type = method.DeclaringType;
        while (type is { DeclaringType: not null } && type.Name.StartsWith('<')) type = type.DeclaringType;
        string name = method.Name;
        if (name.StartsWith('<') && name.IndexOf('>') is > 1 and int end) name = name[1..end];
        return $"{type?.Name}.{name}";
    }
}
