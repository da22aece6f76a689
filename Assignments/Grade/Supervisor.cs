using System.Diagnostics;
using System.Globalization;
using PathTracing.Assignments.Grading;

namespace PathTracing.Assignments.Grade;

/// <summary>How to start a grading worker: the program and the arguments before the worker's own.</summary>
internal sealed record WorkerCommand(string FileName, IReadOnlyList<string> Arguments)
{
    /// <summary>This program again: its apphost, or <c>dotnet</c> and its dll.</summary>
    public static WorkerCommand ThisProgram()
    {
        string process = Environment.ProcessPath ?? "dotnet";
        string dll = typeof(Program).Assembly.Location;
        return Path.GetFileNameWithoutExtension(process) == "dotnet" ? new(process, [dll]) : new(process, []);
    }

    /// <summary>The report command built into <paramref name="folder"/> (the autograder's copy with the student's assembly in it).</summary>
    public static WorkerCommand InFolder(string folder) => new("dotnet", [Path.Combine(folder, "PathTracing.Grade.dll")]);
}

/// <summary>
/// Grades a submission in worker processes (<see cref="Worker"/>), so that nothing the submission does can stop the grading:
/// a check that runs out of time ends its worker (and the threads stuck in the submission with it), a worker that crashes
/// (a stack overflow ends a .NET process) fails the check it was in; either way a fresh worker grades the remaining
/// exercises. The submission's own output (its Console.WriteLine calls) is passed on to <see cref="Log"/>, at most
/// <see cref="MaxOutputLines"/> lines of it per worker.
/// </summary>
internal sealed class Supervisor(WorkerCommand command, string submission, uint seed, TimeLimitPolicy policy)
{
    public const int MaxOutputLines = 100;

    /// <summary>A worker that says nothing for this long is ended: no check's limit comes near it.</summary>
    public static readonly TimeSpan Watchdog = TimeSpan.FromMinutes(15);

    public Action<string> Log { get; init; } = Console.Error.WriteLine;

    public GradeReport Grade(IEnumerable<int>? exercises)
    {
        int[] all = exercises?.Distinct().Order().ToArray() ?? Graders.Exercises.Select(e => e.Number).ToArray();
        Check[] checks = Graders.All.Where(c => all.Contains(c.Exercise.Number)).ToArray();
        var results = new Dictionary<string, CheckResult>();
        while (true)
        {
            int[] pending = all.Where(e => checks.Any(c => c.Exercise.Number == e && !results.ContainsKey(c.Id))).ToArray();
            if (pending.Length == 0) break;
            int before = results.Count;
            string ended = RunWorker(pending, results);
            if (results.Count > before) continue;
            // A worker that reported nothing (it could not even start grading) would do so again: fail what is left.
            foreach (Check c in checks.Where(c => !results.ContainsKey(c.Id)))
                results[c.Id] = new CheckResult(c, CheckStatus.Failed, 0, $"the grading process could not grade this: {ended}");
        }
        return new GradeReport(submission, seed, checks.Select(c => results[c.Id]).ToList());
    }

    /// <summary>
    /// Runs one worker on <paramref name="exercises"/> and adds what it reported; a check it died in fails, and the rest of that
    /// exercise is skipped. Returns how the worker ended, in words.
    /// </summary>
    private string RunWorker(int[] exercises, Dictionary<string, CheckResult> results)
    {
        string file = Path.Combine(Path.GetTempPath(), $"pathtracer-grading-{Environment.ProcessId}-{Guid.NewGuid():N}.jsonl");
        try
        {
            var info = new ProcessStartInfo(command.FileName)
            {
                RedirectStandardOutput = true,
                RedirectStandardError = true,
                UseShellExecute = false,
            };
            foreach (string argument in command.Arguments) info.ArgumentList.Add(argument);
            foreach (string argument in WorkerArguments(file, exercises)) info.ArgumentList.Add(argument);
            var gate = new Lock();
            int lines = 0;
            string? said = null, overflowIn = null;
            void Output(string? line)
            {
                if (line is null) return;
                lock (gate)
                {
                    if (++lines <= MaxOutputLines) Log($"[submission] {line}");
                    // What the runtime says when it ends the process: "Stack overflow." and the frame that repeats, "Unhandled exception. ...".
                    if (said is null && (line.StartsWith("Stack overflow", StringComparison.Ordinal) || line.StartsWith("Unhandled exception", StringComparison.Ordinal)))
                        said = line.Trim();
                    else if (said is not null && said.StartsWith("Stack overflow", StringComparison.Ordinal) && overflowIn is null &&
                        line.TrimStart().StartsWith("at ", StringComparison.Ordinal))
                        overflowIn = Frame(line);
                }
            }
            using Process process = Process.Start(info) ?? throw new InvalidOperationException($"cannot start {command.FileName}");
            process.OutputDataReceived += (_, e) => Output(e.Data);
            process.ErrorDataReceived += (_, e) => Output(e.Data);
            process.BeginOutputReadLine();
            process.BeginErrorReadLine();
            bool ended = WaitQuietly(process, file);
            if (!ended)
            {
                process.Kill(entireProcessTree: true);
                process.WaitForExit();
            }
            process.WaitForExit();
            if (lines > MaxOutputLines) Log($"[submission] ... {lines - MaxOutputLines} more lines of output");

            string? started = null;
            foreach (WorkerLine line in Worker.Read(file))
            {
                if (line.Start is not null)
                {
                    started = line.Start;
                    continue;
                }
                CheckResult result = line.ToResult();
                results[result.Check.Id] = result;
                if (started == result.Check.Id) started = null;
            }
            lock (gate) said ??= "";
            string why = !ended
                ? $"the grading process stopped answering for {Watchdog.TotalMinutes} minutes and was ended"
                : $"the grading process ended during this check (exit code {process.ExitCode.ToString(CultureInfo.InvariantCulture)}{(said.Length > 0 ? $"; it said: {said}" : "")})";
            if (started is null || results.ContainsKey(started)) return why;
            Check died = Graders.Get(started);
            if (said.StartsWith("Stack overflow", StringComparison.Ordinal))
                why += $": the stack overflowed{(overflowIn is null ? "" : $" in {overflowIn}, called again and again")}, a recursion that never ends " +
                    "(a path with neither a depth limit nor Russian roulette?)";
            results[died.Id] = new CheckResult(died, CheckStatus.Failed, 0, why) { TimedOut = !ended };
            foreach (Check later in Graders.All.Where(c => c.Exercise == died.Exercise && !results.ContainsKey(c.Id)))
                results[later.Id] = new CheckResult(later, CheckStatus.Skipped, 0, $"skipped: the grading process ended during an earlier check ('{died.Name}')");
            return why;
        }
        finally
        {
            File.Delete(file);
        }
    }

    /// <summary>"   at PathTracing.Assignments.StudentMirrorPathTracer.Deeper(Int32)" as "StudentMirrorPathTracer.Deeper".</summary>
    private static string Frame(string line)
    {
        string method = line.Trim()[3..];
        int parameters = method.IndexOf('(');
        if (parameters > 0) method = method[..parameters];
        string[] parts = method.Split('.');
        return parts.Length >= 2 ? $"{parts[^2]}.{parts[^1]}" : method;
    }

    /// <summary>Waits for the worker to end; false if its results file did not grow for <see cref="Watchdog"/>.</summary>
    private static bool WaitQuietly(Process process, string file)
    {
        long size = -1;
        var quiet = Stopwatch.StartNew();
        while (!process.WaitForExit(200))
        {
            long now = File.Exists(file) ? new FileInfo(file).Length : 0;
            if (now != size) (size, quiet) = (now, Stopwatch.StartNew());
            else if (quiet.Elapsed > Watchdog) return false;
        }
        return true;
    }

    private IEnumerable<string> WorkerArguments(string file, int[] exercises)
    {
        yield return "--worker";
        yield return file;
        yield return submission == "reference" ? "--reference" : "--student";
        yield return "--seed";
        yield return seed.ToString(CultureInfo.InvariantCulture);
        yield return "--time-floor";
        yield return policy.Floor.TotalSeconds.ToString("R", CultureInfo.InvariantCulture);
        yield return "--time-factor";
        yield return policy.Factor.ToString("R", CultureInfo.InvariantCulture);
        foreach (int e in exercises)
        {
            yield return "--exercise";
            yield return e.ToString(CultureInfo.InvariantCulture);
        }
    }
}
