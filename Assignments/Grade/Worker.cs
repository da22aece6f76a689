using System.Text.Json;
using PathTracing.Assignments.Grading;

namespace PathTracing.Assignments.Grade;

/// <summary>
/// One line of a worker's results file: a check it starts (<see cref="Start"/>) or a check's result. A line per event,
/// flushed at once, so that the supervisor knows which check a worker was in when it died.
/// </summary>
internal sealed record WorkerLine(string? Start = null, string? Check = null, CheckStatus Status = CheckStatus.Failed, int Score = 0,
    string? Message = null, bool TimedOut = false)
{
    public static WorkerLine Of(CheckResult r) => new(null, r.Check.Id, r.Status, r.Score, r.Message, r.TimedOut);

    public CheckResult ToResult() => new(Graders.Get(Check!), Status, Score, Message ?? "") { TimedOut = TimedOut };
}

/// <summary>
/// The grading worker (<c>--worker FILE</c>): the supervisor's child process. It grades the exercises it is given, in
/// order, writing every check's start and result to FILE; after a check that ran out of time it writes the exercise's
/// remaining checks as skipped and exits with <see cref="Restart"/>, so that the threads still stuck in the submission's
/// code end with the process and cannot slow the next exercise down.
/// </summary>
internal static class Worker
{
    /// <summary>The exit code that asks the supervisor for a fresh worker for the exercises not yet graded.</summary>
    public const int Restart = 4;

    public static int Run(string resultsFile, Submission submission, uint seed, IReadOnlyList<int> exercises, TimeLimitPolicy policy)
    {
        using var writer = new StreamWriter(resultsFile, append: true) { AutoFlush = true };
        void Write(WorkerLine line) => writer.WriteLine(JsonSerializer.Serialize(line));
        foreach (int number in exercises)
        {
            Check[] checks = Graders.All.Where(c => c.Exercise.Number == number).ToArray();
            for (int i = 0; i < checks.Length; i++)
            {
                Write(new WorkerLine(Start: checks[i].Id));
                CheckResult result = Graders.Run(checks[i], submission, seed, policy);
                Write(WorkerLine.Of(result));
                if (!result.TimedOut) continue;
                foreach (Check later in checks.Skip(i + 1)) Write(WorkerLine.Of(Graders.SkippedAfterTimeOut(later, checks[i])));
                writer.Flush();
                // Threads stuck in the submission's code cannot be stopped in this process; they end with it.
                Environment.Exit(Restart);
            }
        }
        return 0;
    }

    public static IEnumerable<WorkerLine> Read(string resultsFile)
    {
        if (!File.Exists(resultsFile)) yield break;
        foreach (string line in File.ReadAllLines(resultsFile))
        {
            WorkerLine? parsed = null;
            try
            {
                parsed = JsonSerializer.Deserialize<WorkerLine>(line);
            }
            catch (JsonException)
            {
                // a line cut short by a crash
            }
            if (parsed is not null) yield return parsed;
        }
    }
}
