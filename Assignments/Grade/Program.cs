using System.Diagnostics;
using System.Globalization;
using PathTracing.Assignments.Grading;

namespace PathTracing.Assignments.Grade;

/// <summary>
/// <c>dotnet run -c Release --project Assignments/Grade -- [--student | --reference] [--out results.json] [--seed N] [--seeds N] [--exercise N]...</c>
/// grades a submission: a table per exercise on the console, and Gradescope's results.json with --out.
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
        string? output = null;
        uint seed = 1;
        int seeds = 0;
        var exercises = new List<int>();
        for (int i = 0; i < args.Length; i++)
        {
            string Value() => i + 1 < args.Length ? args[++i] : throw new ArgumentException($"{args[i]} needs a value");
            switch (args[i])
            {
                case "--student": submission = Submission.Student; break;
                case "--reference": submission = Submission.Reference; break;
                case "--out": output = Value(); break;
                case "--seed": seed = ParseUInt("--seed", Value()); break;
                case "--seeds": seeds = (int)ParseUInt("--seeds", Value(), 1); break;
                case "--exercise":
                    uint e = ParseUInt("--exercise", Value(), 1);
                    if (e > Graders.Exercises.Count) throw new ArgumentException($"--exercise {e}: there are exercises 1 to {Graders.Exercises.Count}");
                    exercises.Add((int)e);
                    break;
                case "--help" or "-h":
                    Console.WriteLine(Usage);
                    return 0;
                default: throw new ArgumentException($"unknown option '{args[i]}'");
            }
        }
        submission ??= Submission.FromEnvironment();
        IEnumerable<int>? only = exercises.Count > 0 ? exercises : null;
        if (seeds > 0)
        {
            if (output is not null) throw new ArgumentException("--out writes one grading; it cannot be combined with --seeds");
            return Robustness(submission, seed, seeds, only);
        }
        if (output is not null && Path.GetDirectoryName(Path.GetFullPath(output)) is { } folder && !Directory.Exists(folder))
            throw new IOException($"cannot write '{output}': folder '{folder}' does not exist");
        var clock = Stopwatch.StartNew();
        GradeReport report = Graders.Grade(submission, seed, only);
        Console.Write(ReportTable.Format(report));
        Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"graded in {clock.Elapsed.TotalSeconds:F1} s"));
        if (output is not null)
        {
            GradescopeResults.Write(report, output);
            Console.WriteLine($"wrote {output}");
        }
        return 0;
    }

    private static int Robustness(Submission submission, uint firstSeed, int seeds, IEnumerable<int>? only)
    {
        var reports = new List<GradeReport>();
        var clock = Stopwatch.StartNew();
        for (int k = 0; k < seeds; k++) reports.Add(Graders.Grade(submission, firstSeed + (uint)k, only));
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

    private static uint ParseUInt(string option, string text, uint minimum = 0)
    {
        if (!uint.TryParse(text, NumberStyles.None, CultureInfo.InvariantCulture, out uint value) || value < minimum)
            throw new ArgumentException($"{option} '{text}': expected a whole number of at least {minimum}");
        return value;
    }
}
