using System.Diagnostics;
using System.Globalization;
using PathTracing.Assignments.Grading;

namespace PathTracing.Assignments.Grade;

/// <summary>
/// <c>dotnet run -c Release --project Assignments/Grade -- [--student | --reference] [--out results.json] [--seed N] [--seeds N] [--exercise N]...</c>
/// grades a submission: a table per exercise on the console, and Gradescope's results.json with --out. The checks run in
/// a worker process (<see cref="Supervisor"/>), so that a submission that loops or crashes cannot stop the grading.
/// </summary>
internal static class Program
{
    private const string Usage = """
        usage: dotnet run -c Release --project Assignments/Grade -- [options]
          --student          grade the student's code in Assignments/Exercise*/ (also: PATHTRACER_GRADE=student)
          --reference        grade the framework's reference code (the default): it must earn full marks
          --out FILE         also write Gradescope's results.json to FILE
          --seed N           the seed of every random stream (default 1)
          --seeds N          robustness: grade with seeds seed .. seed+N-1 and print how often each check passed
          --exercise N       grade only exercise N (1-6); may be repeated
          --time-floor S     the shortest time limit of a check, in seconds (default 10; a check may take 50 times
                             what the reference takes for it, but at least this)
          --time-factor F    a check may take F times what the reference takes for it (default 50)
          --in-process       grade in this process, not in a worker process (a submission that loops keeps a core busy)
          --autograde        Gradescope's autograder (Assignments/Gradescope/run_autograder calls it): build and grade the
                             six files found in --submission DIR, write results.json to --results FILE, always
          --submission DIR   with --autograde: the student's files, in any folders (default /autograder/submission)
          --results FILE     with --autograde: where results.json goes (default /autograder/results/results.json)
          --framework DIR    with --autograde: the framework's root, built (default: found above this program)
          --configuration C  with --autograde: the configuration it was built in (default Release)
          --help             this text
        """;

    private static int Main(string[] args)
    {
        try
        {
            return Run(args);
        }
        catch (ArgumentException e)
        {
            Console.Error.WriteLine($"grade: {e.Message}");
            Console.Error.WriteLine(Usage);
            return 2;
        }
        catch (IOException e)
        {
            Console.Error.WriteLine($"grade: {e.Message}");
            return 3;
        }
    }

    private static int Run(string[] args)
    {
        Submission? submission = null;
        string? output = null, workerFile = null;
        uint seed = 1;
        int seeds = 0;
        bool inProcess = false, autograde = false;
        string submissionFolder = "/autograder/submission", resultsFile = "/autograder/results/results.json";
        string? framework = null;
        string configuration = "Release";
        TimeSpan floor = TimeLimitPolicy.Default.Floor;
        double factor = TimeLimitPolicy.Default.Factor;
        var exercises = new List<int>();
        for (int i = 0; i < args.Length; i++)
        {
            string Value() => i + 1 < args.Length ? args[++i] : throw new ArgumentException($"{args[i]} needs a value");
            switch (args[i])
            {
                case "--student": submission = Submission.Student; break;
#if HANDOUT
                case "--reference": throw new ArgumentException("--reference: the student edition has no reference code to grade");
#else
                case "--reference": submission = Submission.Reference; break;
#endif
                case "--out": output = Value(); break;
                case "--seed": seed = ParseUInt("--seed", Value()); break;
                case "--seeds": seeds = (int)ParseUInt("--seeds", Value(), 1); break;
                case "--exercise":
                    uint e = ParseUInt("--exercise", Value(), 1);
                    if (e > Graders.Exercises.Count) throw new ArgumentException($"--exercise {e}: there are exercises 1 to {Graders.Exercises.Count}");
                    exercises.Add((int)e);
                    break;
                case "--time-floor": floor = TimeSpan.FromSeconds(ParsePositive("--time-floor", Value())); break;
                case "--time-factor": factor = ParsePositive("--time-factor", Value()); break;
                case "--in-process": inProcess = true; break;
                case "--worker": workerFile = Value(); break;
                case "--autograde": autograde = true; break;
                case "--submission": submissionFolder = Value(); break;
                case "--results": resultsFile = Value(); break;
                case "--framework": framework = Value(); break;
                case "--configuration": configuration = Value(); break;
                case "--help" or "-h":
                    Console.WriteLine(Usage);
                    return 0;
                default: throw new ArgumentException($"unknown option '{args[i]}'");
            }
        }
        var policy = new TimeLimitPolicy(floor, factor);
        if (autograde) return Autograder.Run(submissionFolder, resultsFile, framework ?? Autograder.FindFramework(), configuration, seed, policy);
        submission ??= Submission.FromEnvironment();
        IEnumerable<int>? only = exercises.Count > 0 ? exercises : null;
        if (workerFile is not null)
            return Worker.Run(workerFile, submission, seed, only?.ToArray() ?? Graders.Exercises.Select(e => e.Number).ToArray(), policy);
        if (seeds > 0)
        {
            if (output is not null) throw new ArgumentException("--out writes one grading; it cannot be combined with --seeds");
            return Robustness(submission, seed, seeds, only, policy);
        }
        if (output is not null && Path.GetDirectoryName(Path.GetFullPath(output)) is { } folder && !Directory.Exists(folder))
            throw new IOException($"cannot write '{output}': folder '{folder}' does not exist");
        var clock = Stopwatch.StartNew();
        GradeReport report = inProcess
            ? Graders.Grade(submission, seed, only, policy)
            : new Supervisor(WorkerCommand.ThisProgram(), submission.Name, seed, policy).Grade(only);
        Console.Write(ReportTable.Format(report));
        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"graded in {clock.Elapsed.TotalSeconds:F1} s"));
        if (output is not null)
        {
            GradescopeResults.Write(report, output, clock.Elapsed);
            Console.WriteLine($"wrote {output}");
        }
        return 0;
    }

    private static int Robustness(Submission submission, uint firstSeed, int seeds, IEnumerable<int>? only, TimeLimitPolicy policy)
    {
        var reports = new List<GradeReport>();
        var clock = Stopwatch.StartNew();
        for (int k = 0; k < seeds; k++) reports.Add(Graders.Grade(submission, firstSeed + (uint)k, only, policy));
        Console.WriteLine($"Grading the {submission.Name} submission with seeds {firstSeed} .. {firstSeed + seeds - 1}:");
        for (int c = 0; c < reports[0].Results.Count; c++)
        {
            CheckResult first = reports[0].Results[c];
            int passed = reports.Count(r => r.Results[c].Status == CheckStatus.Passed);
            int skipped = reports.Count(r => r.Results[c].Status == CheckStatus.NotAttempted);
            Console.WriteLine($"  {passed,3}/{seeds} passed{(skipped > 0 ? $", {skipped} not attempted" : ""),-18} {first.Check.Id}");
        }
        var scores = reports.Select(r => r.Score).ToArray();
        Console.WriteLine($"score: min {scores.Min()}, max {scores.Max()} of {reports[0].MaxScore}");
        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"graded {seeds} times in {clock.Elapsed.TotalSeconds:F1} s"));
        return 0;
    }

    private static double ParsePositive(string option, string text)
    {
        if (!double.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out double value) || !(value > 0) || value > 3600)
            throw new ArgumentException($"{option} '{text}': expected a number above 0 and at most 3600");
        return value;
    }

    private static uint ParseUInt(string option, string text, uint minimum = 0)
    {
        if (!uint.TryParse(text, NumberStyles.None, CultureInfo.InvariantCulture, out uint value) || value < minimum)
            throw new ArgumentException($"{option} '{text}': expected a whole number of at least {minimum}");
        return value;
    }
}
