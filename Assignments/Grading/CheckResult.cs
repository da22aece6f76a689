namespace PathTracing.Assignments.Grading;

/// <summary>What a check found: passed or not, and a message in the lecture's terms.</summary>
public sealed record CheckOutcome(bool Passed, string Message)
{
    public static CheckOutcome Pass(string message) => new(true, message);
    public static CheckOutcome Fail(string message) => new(false, message);
}

/// <summary>How a check ended for a submission.</summary>
public enum CheckStatus
{
    Passed,
    Failed,
    /// <summary>The code under test still throws <see cref="NotImplementedException"/>: 0 points, reported as skipped.</summary>
    NotAttempted,
    /// <summary>Not run, because an earlier check of the same exercise ran out of time: 0 points.</summary>
    Skipped,
}

/// <summary>One check's result: its status, the points earned and why.</summary>
public sealed record CheckResult(Check Check, CheckStatus Status, int Score, string Message)
{
    public int MaxScore => Check.Points;

    /// <summary>True when the check failed because it ran out of time: the exercise's later checks are then skipped.</summary>
    public bool TimedOut { get; init; }
}

/// <summary>All results of grading one submission with one seed.</summary>
public sealed record GradeReport(string Submission, uint Seed, IReadOnlyList<CheckResult> Results)
{
    public int Score => Results.Sum(r => r.Score);
    public int MaxScore => Results.Sum(r => r.MaxScore);
}
