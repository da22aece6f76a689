using System.Numerics;
using System.Text.Json;
using PathTracing.Assignments.Grading;
using PathTracing.Kernels;
using Xunit;

namespace PathTracing.Tests.Grading;

/// <summary>How grading treats code that is not written yet, code that crashes, and how it writes Gradescope's results.json.</summary>
[Trait("Category", "Grading")]
public sealed class NotAttemptedTests
{
    private sealed class Unwritten(Scene scene) : Kernel(scene)
    {
        public override Vector3 Sample(Ray ray, ref Rng rng) => throw new NotImplementedException("not written");
    }

    private sealed class Crashing(Scene scene) : Kernel(scene)
    {
        public override Vector3 Sample(Ray ray, ref Rng rng) => throw new IndexOutOfRangeException("index 7");
    }

    private static readonly Submission NothingWritten = new("nothing written",
        (Vector3 _, ref Rng _) => throw new NotImplementedException("not written"),
        s => new Unwritten(s), s => new Unwritten(s), s => new Unwritten(s), s => new Unwritten(s), s => new Unwritten(s));

    [Fact]
    public void Unwritten_exercises_are_not_attempted_and_earn_nothing()
    {
        GradeReport report = Graders.Grade(NothingWritten, 1);
        Assert.Equal(0, report.Score);
        Assert.Equal(100, report.MaxScore);
        Assert.All(report.Results, r => Assert.Equal(CheckStatus.NotAttempted, r.Status));
        Assert.All(report.Results, r => Assert.StartsWith("not attempted", r.Message));
    }

    [Fact]
    public void The_shipped_stubs_compile_register_and_grade_without_crashing()
    {
        KernelRegistry.AddAssembly(typeof(Assignments.AssignmentsAssembly).Assembly);
        foreach (string name in new[] { "student.method1", "student.method2", "student.pathtracer", "student.mirrors", "student.glass" })
            Assert.True(KernelRegistry.Contains(name), $"{name} is not registered");
        GradeReport report = Graders.Grade(Submission.Student, 1, [1, 2]);
        Assert.DoesNotContain(report.Results, r => r.Message.Contains("threw NotImplementedException", StringComparison.Ordinal));
    }

    [Fact]
    public void A_crashing_kernel_fails_with_the_exception_named()
    {
        Submission crashing = Submission.Reference with { Name = "crashing", Method1 = s => new Crashing(s) };
        GradeReport report = Graders.Grade(crashing, 1, [2]);
        Assert.All(report.Results, r => Assert.Equal(CheckStatus.Failed, r.Status));
        Assert.All(report.Results, r => Assert.Contains("IndexOutOfRangeException: index 7", r.Message));
        // The student's file and line, not the framework's or the graders'.
        Assert.All(report.Results, r => Assert.Contains("in Crashing.Sample, NotAttemptedTests.cs line", r.Message));
    }

    private static volatile bool stopLooping;

    [Fact]
    public void An_endless_loop_fails_its_check_instead_of_hanging_the_grading()
    {
        stopLooping = false;
        HemisphereSampler endless = (Vector3 N, ref Rng rng) =>
        {
            while (!stopLooping) rng.RandomFloat();
            return N;
        };
        try
        {
            Check check = Graders.All.First(c => c.Exercise == Graders.DiffuseReflection);
            CheckResult result = Graders.Run(check, Submission.Reference with { DiffuseReflection = endless }, 1, TimeSpan.FromSeconds(1));
            Assert.Equal(CheckStatus.Failed, result.Status);
            Assert.Contains("endless loop", result.Message);
        }
        finally
        {
            stopLooping = true;
        }
    }

    [Fact]
    public void Results_json_has_Gradescope_fields_and_adds_up()
    {
        Submission partly = Submission.Reference with { Name = "partly", Glass = s => new Unwritten(s) };
        GradeReport report = Graders.Grade(partly, 1, [5, 6]);
        string path = Path.Combine(Path.GetTempPath(), $"results-{Guid.NewGuid():N}.json");
        try
        {
            GradescopeResults.Write(report, path, TimeSpan.FromSeconds(2.5));
            using JsonDocument json = JsonDocument.Parse(File.ReadAllText(path));
            JsonElement root = json.RootElement;
            JsonElement[] tests = root.GetProperty("tests").EnumerateArray().ToArray();
            Assert.Equal(report.Results.Count, tests.Length);
            Assert.Equal(15, root.GetProperty("score").GetInt32());
            Assert.Equal(root.GetProperty("score").GetInt32(), tests.Sum(t => t.GetProperty("score").GetInt32()));
            Assert.Equal(35, tests.Sum(t => t.GetProperty("max_score").GetInt32()));
            Assert.All(tests, t => Assert.False(string.IsNullOrWhiteSpace(t.GetProperty("name").GetString())));
            Assert.Contains(tests, t => t.GetProperty("output").GetString()!.StartsWith("not attempted", StringComparison.Ordinal));
            // Gradescope's optional fields, set on purpose: the tests visible at once, the autograder's own output hidden.
            Assert.Equal(3, root.GetProperty("execution_time").GetInt32());
            Assert.Equal("visible", root.GetProperty("visibility").GetString());
            Assert.Equal("hidden", root.GetProperty("stdout_visibility").GetString());
            Assert.All(tests, t => Assert.Equal("visible", t.GetProperty("visibility").GetString()));
            Assert.All(tests, t => Assert.Contains(t.GetProperty("status").GetString(), new[] { "passed", "failed" }));
            Assert.Equal("5.1", tests[0].GetProperty("number").GetString());
        }
        finally
        {
            File.Delete(path);
        }
    }

    [Fact]
    public void An_unknown_PATHTRACER_GRADE_value_is_an_error_naming_the_accepted_ones()
    {
        var e = Assert.Throws<ArgumentException>(() => Submission.FromSetting("students"));
        Assert.Contains("'student' or 'reference'", e.Message);
        Assert.Same(Submission.Student, Submission.FromSetting(" Student "));
        Assert.Same(Submission.Reference, Submission.FromSetting(null));
    }
}
