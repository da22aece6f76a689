using System.Diagnostics;
using PathTracing.Assignments.Grading;

namespace PathTracing.Assignments.Grade;

/// <summary>
/// Gradescope's autograder (<c>--autograde --submission DIR --results FILE --framework DIR</c>, called by
/// Assignments/Gradescope/run_autograder): finds the six exercise files in the submission, builds them in a scratch folder
/// against the framework as already built, grades them in worker processes and writes results.json. It always writes
/// results.json: a file that does not compile gives 0 points and, per exercise, a visible test with the compiler's
/// messages at the student's file and line; a missing file is an exercise not attempted; a failure of the autograder
/// itself is said as such.
/// </summary>
internal static class Autograder
{
    /// <param name="configuration">The configuration the framework and this program were built in (Release on Gradescope).</param>
    public static int Run(string submission, string results, string framework, string configuration, uint seed, TimeLimitPolicy policy)
    {
        var clock = Stopwatch.StartNew();
        Console.WriteLine($"autograder: grading {submission} with the framework in {framework}");
        string scratch = Directory.CreateTempSubdirectory("pathtracer-autograder-").FullName;
        GradescopeResults.Results outcome;
        try
        {
            outcome = Grade(Path.GetFullPath(submission), Path.GetFullPath(framework), configuration, scratch, seed, policy, clock);
        }
        catch (Exception e)
        {
            Console.WriteLine($"autograder: failed: {e}");
            outcome = Failure($"The autograder itself failed ({e.GetType().Name}: {e.Message}); this is not a judgement of your code. " +
                "Please tell your instructor.", clock.Elapsed);
        }
        finally
        {
            try
            {
                Directory.Delete(scratch, recursive: true);
            }
            catch (IOException)
            {
                // a worker's file still open: the system's temporary folder keeps it
            }
        }
        Directory.CreateDirectory(Path.GetDirectoryName(Path.GetFullPath(results))!);
        GradescopeResults.Write(outcome, results);
        Console.WriteLine($"autograder: {outcome.Score} points; wrote {results} in {clock.Elapsed.TotalSeconds:F1} s");
        return 0;
    }

    private static GradescopeResults.Results Grade(string submission, string framework, string configuration, string scratch, uint seed,
        TimeLimitPolicy policy, Stopwatch clock)
    {
        var notes = new List<string>();
        if (!Directory.Exists(submission)) notes.Add($"The submission folder ({submission}) does not exist.");
        IReadOnlyList<SubmittedFile> files = SubmissionFiles.Find(submission, notes);
        string sources = Path.Combine(scratch, "src");
        var byBuildPath = new Dictionary<string, SubmittedFile>();
        foreach (SubmittedFile file in files)
        {
            string target = Path.GetFullPath(Path.Combine(sources, file.Exercise.File));
            Directory.CreateDirectory(Path.GetDirectoryName(target)!);
            // A missing file is the framework's stub, which throws NotImplementedException: not attempted.
            File.Copy(file.Path ?? Path.Combine(framework, "Assignments", file.Exercise.File), target);
            byBuildPath[target] = file;
        }
        if (files.All(f => f.Path is null))
            return GradescopeResults.From(NotAttempted(files, [], seed), clock.Elapsed, Preface(notes, [], byBuildPath));

        StudentBuild.Result build = StudentBuild.Run(framework, sources, Path.Combine(scratch, "build"), configuration);
        Console.WriteLine(build.Log);
        if (!build.Succeeded) return CompileFailure(files, build, notes, byBuildPath, clock.Elapsed);

        // The report command as built, with the student's assembly in place of the stubs'.
        string run = Path.Combine(scratch, "run");
        CopyFolder(AppContext.BaseDirectory, run);
        foreach (string name in new[] { "PathTracing.Assignments.dll", "PathTracing.Assignments.pdb" })
            File.Copy(Path.Combine(scratch, "build", "bin", name), Path.Combine(run, name), overwrite: true);
        int[] present = files.Where(f => f.Path is not null).Select(f => f.Exercise.Number).ToArray();
        GradeReport graded = new Supervisor(WorkerCommand.InFolder(run), Submission.Student.Name, seed, policy) { Log = Console.WriteLine }.Grade(present);
        return GradescopeResults.From(NotAttempted(files, graded.Results, seed), clock.Elapsed, Preface(notes, build.Warnings, byBuildPath));
    }

    /// <summary>The graded results, and for each exercise without a file its checks as not attempted.</summary>
    private static GradeReport NotAttempted(IReadOnlyList<SubmittedFile> files, IReadOnlyList<CheckResult> graded, uint seed)
    {
        var results = new List<CheckResult>();
        foreach (Check check in Graders.All)
        {
            SubmittedFile file = files.Single(f => f.Exercise == check.Exercise);
            results.Add(file.Path is null
                ? new CheckResult(check, CheckStatus.NotAttempted, 0, $"not attempted: the submission has no {file.Name}")
                : graded.Single(r => r.Check == check));
        }
        return new GradeReport(Submission.Student.Name, seed, results);
    }

    private static string Preface(List<string> notes, IEnumerable<Diagnostic> warnings, Dictionary<string, SubmittedFile> byBuildPath)
    {
        var lines = new List<string>(notes);
        string[] said = warnings.Select(w => "  " + w.Describe(Shown(w, byBuildPath))).Distinct().ToArray();
        if (said.Length > 0) lines.Add($"The compiler's warnings (they cost no points, but often point at a mistake):\n{string.Join("\n", said)}");
        return string.Join("\n", lines);
    }

    /// <summary>How a diagnostic's file is shown: the path the student submitted it under.</summary>
    private static string Shown(Diagnostic d, Dictionary<string, SubmittedFile> byBuildPath) =>
        d.File is not null && byBuildPath.TryGetValue(d.File, out SubmittedFile? f) ? f.Relative ?? f.Name : Path.GetFileName(d.File ?? "");

    /// <summary>
    /// Nothing was graded: per exercise a visible test worth nothing, whose output is the compiler's errors in that
    /// exercise's file (or, for a file that compiled, which file stopped it).
    /// </summary>
    private static GradescopeResults.Results CompileFailure(IReadOnlyList<SubmittedFile> files, StudentBuild.Result build, List<string> notes,
        Dictionary<string, SubmittedFile> byBuildPath, TimeSpan elapsed)
    {
        ILookup<Exercise?, Diagnostic> errors = build.Errors.ToLookup(d => d.File is not null && byBuildPath.TryGetValue(d.File, out SubmittedFile? f) ? f.Exercise : null);
        string[] broken = files.Where(f => errors[f.Exercise].Any()).Select(f => f.Relative ?? f.Name).ToArray();
        string elsewhere = errors[null].Any()
            ? "\n\nThe autograder's list of what it calls in your files did not compile either: did you rename a class or change a method's " +
                "signature? The graders call StudentSampling.DiffuseReflection(Vector3 N, ref Rng rng) and the constructors (Scene scene) of " +
                "StudentMethod1, StudentMethod2, StudentPathTracer, StudentMirrorPathTracer and StudentGlassPathTracer.\n" +
                string.Join("\n", errors[null].Select(d => "  " + d.Describe(Shown(d, byBuildPath))))
            : "";
        string stopped = $"The six files are built together, so nothing could be graded: fix the errors and submit again.";
        var tests = new List<GradescopeResults.TestEntry>();
        foreach (SubmittedFile file in files)
        {
            Exercise e = file.Exercise;
            string shown = file.Relative ?? file.Name;
            string output = errors[e].Any()
                ? $"{shown} does not compile:\n{string.Join("\n", errors[e].Select(d => "  " + d.Describe(shown)))}\n\n{stopped}"
                : file.Path is null
                    ? $"not attempted: the submission has no {file.Name} (and {Broken(broken)} does not compile, so nothing else could be graded either)"
                    : $"{shown} compiles, but {Broken(broken)} does not, and the six files are built together: nothing could be graded.";
            tests.Add(new GradescopeResults.TestEntry($"Exercise {e.Number}: {e.Title}: compiling {file.Name}", $"{e.Number}", 0,
                Graders.All.Where(c => c.Exercise == e).Sum(c => c.Points), "failed", output + elsewhere));
        }
        var summary = new List<string>(notes) { $"The submission does not compile ({string.Join(", ", broken.DefaultIfEmpty("see below"))}): 0 points." };
        string warnings = Preface([], build.Warnings, byBuildPath);
        if (warnings.Length > 0) summary.Add(warnings);
        return GradescopeResults.Of(tests, string.Join("\n", summary), elapsed);
    }

    private static string Broken(string[] broken) => broken.Length == 0 ? "the autograder's list of what it calls" : string.Join(" and ", broken);

    /// <summary>The results when the autograder could not grade at all: each exercise's test says why.</summary>
    public static GradescopeResults.Results Failure(string why, TimeSpan elapsed) => GradescopeResults.Of(
        Graders.Exercises.Select(e => new GradescopeResults.TestEntry($"Exercise {e.Number}: {e.Title}", $"{e.Number}", 0,
            Graders.All.Where(c => c.Exercise == e).Sum(c => c.Points), "failed", why)).ToList(), why, elapsed);

    private static void CopyFolder(string from, string to)
    {
        foreach (string folder in Directory.EnumerateDirectories(from, "*", SearchOption.AllDirectories))
            Directory.CreateDirectory(Path.Combine(to, Path.GetRelativePath(from, folder)));
        Directory.CreateDirectory(to);
        foreach (string file in Directory.EnumerateFiles(from, "*", SearchOption.AllDirectories))
            File.Copy(file, Path.Combine(to, Path.GetRelativePath(from, file)), overwrite: true);
    }

    /// <summary>The framework's root above this program's folder: the first folder up that holds Assignments/Assignments.csproj.</summary>
    public static string FindFramework()
    {
        for (var folder = new DirectoryInfo(AppContext.BaseDirectory); folder is not null; folder = folder.Parent)
            if (File.Exists(Path.Combine(folder.FullName, "Assignments", "Assignments.csproj"))) return folder.FullName;
        throw new IOException($"no framework (a folder with Assignments/Assignments.csproj) above {AppContext.BaseDirectory}: pass --framework DIR");
    }
}
