using System.Diagnostics;
using System.Text.Json;
using PathTracing.Tests.Windows;
using Xunit;

namespace PathTracing.Tests.Grading;

/// <summary>
/// What one run of Assignments/Gradescope/run_autograder on a temporary AUTOGRADER_ROOT wrote and took: results.json,
/// its log, its time.
/// </summary>
public sealed record AutograderRun(JsonElement Results, string Log, TimeSpan Elapsed, int ExitCode)
{
    public JsonElement[] Tests => Results.GetProperty("tests").EnumerateArray().ToArray();

    public int Score => Results.GetProperty("score").GetInt32();

    public string Output => Results.GetProperty("output").GetString() ?? "";

    /// <summary>The tests of exercise <paramref name="exercise"/> (their number is "N.k", or "N" when the submission did not compile).</summary>
    public JsonElement[] Of(int exercise) => Tests.Where(t => t.GetProperty("number").GetString()!.Split('.')[0] == $"{exercise}").ToArray();

    public static string Text(JsonElement test, string property) => test.GetProperty(property).GetString() ?? "";

    public override string ToString() => $"exit {ExitCode} after {Elapsed.TotalSeconds:F1} s\n{Results}\nlog:\n{Log}";
}

/// <summary>
/// The three submissions the autograder tests grade, each once per test run (each run builds the student's files):
/// the correct six files; the same with a compile error; and a mixed one, zipped in folders, with a missing file, a
/// broken duplicate, warnings, an exercise that loops for ever and one that overflows the stack.
/// </summary>
public sealed class AutograderRuns : IDisposable
{
    private readonly List<string> roots = [];
    private readonly Lazy<AutograderRun> correct, broken, mixed;

    public AutograderRuns()
    {
        correct = new(() => Grade(Correct()));
        broken = new(() => Grade(With(Correct(), "StudentPathTracer.cs", "return PI * 2.0f * BRDF * Ei;", "return PI * 2.0f * BRDF * Ei2;")));
        mixed = new(() => Grade(Mixed(), "--time-floor", "6", "--time-factor", "5"));
    }

    public AutograderRun CorrectFiles => correct.Value;
    public AutograderRun CompileError => broken.Value;
    public AutograderRun MixedSubmission => mixed.Value;

    /// <summary>The line of StudentPathTracer.cs that <see cref="CompileError"/> breaks.</summary>
    public static int BrokenLine => Array.FindIndex(File.ReadAllLines(Path.Combine(Folder, "StudentPathTracer.cs")), l => l.Contains("BRDF * Ei;")) + 1;

    private static string Folder => Path.Combine(WindowsBuild.RepositoryRoot(), "Tests", "Grading", "Submissions", "Correct");

    /// <summary>The correct files: name to text.</summary>
    private static Dictionary<string, string> Correct() =>
        Directory.GetFiles(Folder, "*.cs").ToDictionary(f => Path.GetFileName(f), File.ReadAllText);

    private static Dictionary<string, string> With(Dictionary<string, string> files, string file, string find, string replace)
    {
        Assert.Contains(find, files[file]);
        files[file] = files[file].Replace(find, replace);
        return files;
    }

    private static Dictionary<string, string> Mixed()
    {
        Dictionary<string, string> files = Correct();
        var zipped = new Dictionary<string, string>
        {
            // Zipped from a clone of the repository: in its exercise's folder, deep down; a broken copy higher up is ignored.
            ["repo/Assignments/Exercise2-Method1/StudentMethod1.cs"] = files["StudentMethod1.cs"],
            ["backup/StudentMethod1.cs"] = "this does not compile",
            // Loops for ever (and the compiler warns: an unused variable, unreachable code).
            ["src/StudentMethod2.cs"] = files["StudentMethod2.cs"].Replace("        Vector3 I = ray.I;",
                "        int unused = 42;\n        while (true) rng.RandomFloat();\n        Vector3 I = ray.I;"),
            ["src/deeper/still/StudentPathTracer.cs"] = files["StudentPathTracer.cs"],
            // A recursion that never traces a ray: a real stack overflow, which ends the process it runs in.
            ["StudentMirrorPathTracer.cs"] = files["StudentMirrorPathTracer.cs"]
                .Replace("    public override Vector3 Sample(Ray ray, ref Rng rng) => Sample(ray, ref rng, 0);",
                    "    public override Vector3 Sample(Ray ray, ref Rng rng) => Deeper(0) < 0 ? BLACK : Sample(ray, ref rng, 0);\n\n" +
                    "    private static int Deeper(int n) => Deeper(n + 1) + 1;"),
            ["StudentGlassPathTracer.cs"] = files["StudentGlassPathTracer.cs"],
            ["Notes.cs"] = "// not an exercise file",
        };
        return zipped;
    }

    /// <summary>Runs run_autograder on a fresh root whose submission/ holds <paramref name="files"/> (relative path to text).</summary>
    private AutograderRun Grade(Dictionary<string, string> files, params string[] arguments)
    {
        string root = Directory.CreateTempSubdirectory("pathtracer-autograder-test-").FullName;
        lock (roots) roots.Add(root);
        foreach ((string name, string text) in files)
        {
            string path = Path.Combine(root, "submission", name);
            Directory.CreateDirectory(Path.GetDirectoryName(path)!);
            File.WriteAllText(path, text);
        }
        var info = new ProcessStartInfo("bash") { RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false };
        info.ArgumentList.Add(Path.Combine(WindowsBuild.RepositoryRoot(), "Assignments", "Gradescope", "run_autograder"));
        foreach (string argument in arguments) info.ArgumentList.Add(argument);
        info.Environment["AUTOGRADER_ROOT"] = root;
        // The configuration these tests were built in: the framework is built in it already, so only the autograder's own program is.
        info.Environment["AUTOGRADER_CONFIGURATION"] = AppContext.BaseDirectory.Contains($"{Path.DirectorySeparatorChar}Release{Path.DirectorySeparatorChar}") ? "Release" : "Debug";
        var clock = Stopwatch.StartNew();
        using Process process = Process.Start(info)!;
        Task<string> stdout = process.StandardOutput.ReadToEndAsync(), stderr = process.StandardError.ReadToEndAsync();
        Assert.True(process.WaitForExit(TimeSpan.FromMinutes(5)), "run_autograder did not finish within 5 minutes");
        process.WaitForExit();
        string results = Path.Combine(root, "results", "results.json");
        string log = stdout.Result + stderr.Result;
        Assert.True(File.Exists(results), $"no results.json; log:\n{log}");
        using JsonDocument json = JsonDocument.Parse(File.ReadAllText(results));
        return new AutograderRun(json.RootElement.Clone(), log, clock.Elapsed, process.ExitCode);
    }

    public void Dispose()
    {
        foreach (string root in roots)
        {
            try
            {
                Directory.Delete(root, recursive: true);
            }
            catch (IOException)
            {
            }
        }
    }
}

/// <summary>
/// Gradescope's autograder, run as Gradescope runs it (run_autograder, with AUTOGRADER_ROOT for /autograder): results.json is
/// always written, in Gradescope's format, and says in the student's terms what happened to every exercise.
/// </summary>
[Trait("Category", "Autograder")]
public sealed class AutograderTests(AutograderRuns runs) : IClassFixture<AutograderRuns>
{
    [Fact]
    public void Correct_files_earn_full_marks_in_Gradescopes_format()
    {
        AutograderRun run = runs.CorrectFiles;
        Assert.True(run.Score == 100, run.ToString());
        Assert.All(run.Tests, t => Assert.Equal("passed", AutograderRun.Text(t, "status")));
        Assert.Equal(100, run.Tests.Sum(t => t.GetProperty("max_score").GetInt32()));
        Assert.Equal("visible", run.Results.GetProperty("visibility").GetString());
        Assert.Equal("hidden", run.Results.GetProperty("stdout_visibility").GetString());
        Assert.All(run.Tests, t => Assert.Equal("visible", AutograderRun.Text(t, "visibility")));
        Assert.InRange(run.Results.GetProperty("execution_time").GetInt32(), 1, 300);
    }

    [Fact]
    public void A_compile_error_gives_zero_and_per_exercise_the_compilers_message_at_the_students_line()
    {
        AutograderRun run = runs.CompileError;
        Assert.True(run.Score == 0, run.ToString());
        Assert.Equal(6, run.Tests.Length);
        Assert.All(run.Tests, t => Assert.Equal("failed", AutograderRun.Text(t, "status")));
        Assert.All(run.Tests, t => Assert.Equal("visible", AutograderRun.Text(t, "visibility")));
        Assert.Equal(100, run.Tests.Sum(t => t.GetProperty("max_score").GetInt32()));
        string broken = AutograderRun.Text(run.Of(4).Single(), "output");
        Assert.Contains($"StudentPathTracer.cs line {AutograderRuns.BrokenLine}, column", broken);
        Assert.Contains("error CS0103: The name 'Ei2' does not exist", broken);
        Assert.All(new[] { 1, 2, 3, 5, 6 }, e => Assert.Contains("compiles, but StudentPathTracer.cs does not", AutograderRun.Text(run.Of(e).Single(), "output")));
    }

    [Fact]
    public void A_missing_file_is_not_attempted_and_the_rest_is_graded()
    {
        AutograderRun run = runs.MixedSubmission;
        Assert.All(run.Of(1), t =>
        {
            Assert.Equal(0, t.GetProperty("score").GetInt32());
            Assert.Equal("not attempted: the submission has no StudentSampling.cs", AutograderRun.Text(t, "output"));
        });
        Assert.Contains("Exercise 1: no StudentSampling.cs in the submission", run.Output);
        Assert.All(run.Of(6), t => Assert.True(AutograderRun.Text(t, "status") == "passed", run.ToString()));
    }

    [Fact]
    public void Files_in_subfolders_are_found_and_of_two_with_one_name_the_one_in_its_exercise_folder_is_graded()
    {
        AutograderRun run = runs.MixedSubmission;
        Assert.All(run.Of(2).Concat(run.Of(4)), t => Assert.True(AutograderRun.Text(t, "status") == "passed", run.ToString()));
        Assert.Contains("graded repo/Assignments/Exercise2-Method1/StudentMethod1.cs (the one in the exercise's folder), ignored backup/StudentMethod1.cs", run.Output);
        Assert.Contains("Ignored 1 other .cs file (only the six exercise files are graded): Notes.cs", run.Output);
    }

    [Fact]
    public void The_students_warnings_are_shown_with_file_and_line_and_cost_nothing()
    {
        AutograderRun run = runs.MixedSubmission;
        Assert.Contains("src/StudentMethod2.cs line", run.Output);
        Assert.Contains("warning CS0219", run.Output);
        Assert.Contains("warning CS0162", run.Output);
        Assert.Equal(15 + 20 + 20, run.Score);
    }

    [Fact]
    public void A_looping_exercise_costs_one_time_limit_and_a_crashing_one_fails_alone()
    {
        AutograderRun run = runs.MixedSubmission;
        JsonElement[] looping = run.Of(3), crashing = run.Of(5);
        Assert.Contains("endless loop", AutograderRun.Text(looping[0], "output"));
        Assert.Contains("the code under test was still running when this check's time was up, after 6 s", AutograderRun.Text(looping[0], "output"));
        Assert.All(looping.Skip(1), t => Assert.StartsWith("skipped: an earlier check timed out", AutograderRun.Text(t, "output")));
        Assert.Contains("Stack overflow", AutograderRun.Text(crashing[0], "output"));
        Assert.All(crashing.Skip(1), t => Assert.StartsWith("skipped: the grading process ended during an earlier check", AutograderRun.Text(t, "output")));
        // Building, grading four exercises and one loop of 6 s: well within a minute. (A floor of 2 s was too short on a loaded
        // machine for the stack overflow, whose runtime walks a million frames before the process ends, to end first.)
        Assert.True(run.Elapsed < TimeSpan.FromSeconds(60), run.ToString());
    }
}
