using System.Diagnostics;
using PathTracing.Assignments.Handout;

namespace PathTracing.Tests.Handout;

/// <summary>
/// The student edition, made as an instructor makes it and used as a student uses it: it holds no solution, builds, grades
/// the stubs as not attempted and the correct solutions as full marks, and runs the students' kernels under the lecture's
/// names. One Debug build of the edition, then one incremental build of the students' project (about a minute on 2 cores).
/// </summary>
[Trait("Category", "Handout")]
public sealed class HandoutTests : IDisposable
{
    private readonly string root = Path.Combine(Path.GetTempPath(), "pathtracer-handout-" + Guid.NewGuid().ToString("N"));
    private static readonly string Repository = HandoutWriter.FindRepository(AppContext.BaseDirectory);

    /// <summary>Lines of the reference solutions (the bodies the brief names), none of which the student edition may hold.</summary>
    private static readonly string[] SolutionFingerprints =
    [
        "MathF.Sqrt(1f - cosTheta * cosTheta)",                              // RTTools.DiffuseReflection (Exercise 1)
        "return 2.0f * PI * BRDF * lightColor * cos_i;",                     // Method1 (Exercise 2)
        "(light.cos_o * light.LIGHTAREA) / (light.dist * light.dist)",       // Method2's area light (Exercise 3)
        "LightPoint light = scene.RandomPointOnLight(ref rng);",             // Method2.VisibleLight (Exercise 3)
        "class Method1(", "class PathTracer(", "class IterativePathTracer(", "class NextEventPathTracer(", // the kernels (2, 4-6)
        "rng.RandomFloat() >= reflectance",                                  // Scattering.ThroughDielectric's Fresnel choice (Exercise 6)
    ];

    public void Dispose()
    {
        try { Directory.Delete(root, true); }
        catch (IOException) { }
    }

    [Fact]
    public void The_student_edition_holds_no_solution_builds_and_grades_stubs_as_not_attempted_and_correct_code_as_full_marks()
    {
        HandoutReport report = HandoutWriter.Write(Repository, root);
        Assert.Contains("Framework/Kernels/Method1.cs", report.Solutions);
        Assert.Contains("Framework/Kernels/PathTracer.cs", report.Solutions);

        foreach (string file in Directory.EnumerateFiles(root, "*", SearchOption.AllDirectories).Where(f => f.EndsWith(".cs") || f.EndsWith(".md")))
        {
            string text = File.ReadAllText(file);
            Assert.False(HandoutRules.HasMarkers(text), $"{file} still holds a handout marker");
            foreach (string fingerprint in SolutionFingerprints)
                Assert.False(text.Contains(fingerprint, StringComparison.Ordinal), $"{file} still holds a solution: {fingerprint}");
        }
        Assert.False(Directory.Exists(Path.Combine(root, "Tests")), "the tests (and the mistake catalogue in them) are instructor-only");
        Assert.False(Directory.Exists(Path.Combine(root, "Assignments", "Gradescope")), "the autograder is instructor-only");

        Run("build", "-c", "Debug", "PathTracer.sln", "-nologo", "-v", "q").AssertSucceeded("the student edition builds");

        (int code, string output) stubs = Grade();
        Assert.Equal(0, stubs.code);
        Assert.Contains("Total: 0 / 100", stubs.output);
        Assert.Contains("not attempted: Exercise 3: StudentMethod2.AreaLight is not written yet", stubs.output);
        Result notWritten = Renderer("render", "--scene", "cornell", "--kernel", "method2", "--spp", "1", "--out", Path.Combine(root, "stub.png"));
        Assert.NotEqual(0, notWritten.Code);
        Assert.Contains("not written yet", notWritten.Output);

        // A student's correct files, as a student would have written them into the edition (under the lecture's names).
        foreach (string correct in Directory.EnumerateFiles(Path.Combine(Repository, "Tests", "Grading", "Submissions", "Correct"), "*.cs"))
        {
            string target = Directory.EnumerateFiles(Path.Combine(root, "Assignments"), Path.GetFileName(correct), SearchOption.AllDirectories).Single();
            File.WriteAllText(target, HandoutRules.Rewrite(target, File.ReadAllText(correct)));
        }
        Run("build", "-c", "Debug", "Assignments/Grade", "-nologo", "-v", "q").AssertSucceeded("the students' project builds");
        Run("build", "-c", "Debug", "Renderer", "-nologo", "-v", "q", "--no-dependencies").AssertSucceeded("the renderer builds");
        (int code, string output) correctFiles = Grade();
        Assert.Equal(0, correctFiles.code);
        Assert.Contains("Total: 100 / 100", correctFiles.output);
        string png = Path.Combine(root, "method2.png");
        Renderer("render", "--scene", "cornell", "--kernel", "method2", "--spp", "2", "--size", "32x32", "--out", png).AssertSucceeded("the student's Method 2 renders as method2");
        Assert.True(File.Exists(png));
    }

    private (int, string) Grade()
    {
        Result r = Exec(Path.Combine(root, "Assignments", "Grade", "bin", "Debug", "net10.0", "PathTracing.Grade.dll"));
        return (r.Code, r.Output);
    }

    private Result Renderer(params string[] args) =>
        Exec(Path.Combine(root, "Renderer", "bin", "Debug", "net10.0", "PathTracing.Renderer.dll"), args);

    private Result Exec(string dll, params string[] args) => Run(["exec", dll, .. args]);

    private sealed record Result(int Code, string Output)
    {
        public void AssertSucceeded(string what) => Assert.True(Code == 0, $"{what}: exit code {Code}\n{Output}");
    }

    private Result Run(params string[] args)
    {
        var start = new ProcessStartInfo("dotnet", args)
        {
            WorkingDirectory = root,
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            UseShellExecute = false,
        };
        start.Environment["DOTNET_CLI_TELEMETRY_OPTOUT"] = "1";
        start.Environment["DISPLAY"] = "";
        using Process process = Process.Start(start)!;
        Task<string> output = process.StandardOutput.ReadToEndAsync(), error = process.StandardError.ReadToEndAsync();
        if (!process.WaitForExit(TimeSpan.FromMinutes(5)))
        {
            process.Kill(true);
            throw new TimeoutException($"dotnet {string.Join(' ', args)} took more than 5 minutes");
        }
        return new Result(process.ExitCode, output.Result + error.Result);
    }
}
