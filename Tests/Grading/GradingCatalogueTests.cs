using PathTracing.Assignments.Grading;
using PathTracing.Tests.Grading.Solutions;
using Xunit;

namespace PathTracing.Tests.Grading;

/// <summary>
/// Proof that the graders are right: every wrong solution of the catalogue loses points, and the failure message of
/// some grader names its mistake; every correct alternative earns full marks. Fixed seed 1, as CI runs it; the
/// robustness run (<see cref="GraderRobustnessTests"/>) repeats this over many seeds.
/// </summary>
[Trait("Category", "Grading")]
public sealed class GradingCatalogueTests(ITestOutputHelper output)
{
    public const uint Seed = 1;

    public static TheoryData<string> WrongSolutions => new(Catalogue.Wrong.Select(e => e.Name));
    public static TheoryData<string> CorrectSolutions => new(Catalogue.Correct.Select(e => e.Name));

    [Theory]
    [MemberData(nameof(WrongSolutions))]
    public void A_wrong_solution_loses_points_and_is_named(string name)
    {
        CatalogueEntry entry = Catalogue.Find(name);
        GradeReport report = Graders.Grade(entry.Submission, Seed, [entry.Exercise.Number]);
        var failed = report.Results.Where(r => r.Status == CheckStatus.Failed).ToList();
        foreach (CheckResult r in report.Results) output.WriteLine($"[{r.Status}] {r.Check.Id}: {r.Message}");
        Assert.True(report.Score < report.MaxScore, $"'{name}' earned full marks ({report.Score}/{report.MaxScore}): no grader caught it");
        Assert.DoesNotContain(report.Results, r => r.Status == CheckStatus.NotAttempted);
        if (entry.Diagnosis is { } phrase)
            Assert.True(failed.Any(r => r.Message.Contains(phrase, StringComparison.OrdinalIgnoreCase)),
                $"'{name}' was caught by {string.Join(", ", failed.Select(f => f.Check.Name))}, but no message says '{phrase}':\n" +
                string.Join("\n", failed.Select(f => f.Message)));
    }

    [Theory]
    [MemberData(nameof(CorrectSolutions))]
    public void A_correct_alternative_earns_full_marks(string name)
    {
        CatalogueEntry entry = Catalogue.Find(name);
        GradeReport report = Graders.Grade(entry.Submission, Seed, [entry.Exercise.Number]);
        foreach (CheckResult r in report.Results) output.WriteLine($"[{r.Status}] {r.Check.Id}: {r.Message}");
        Assert.All(report.Results, r => Assert.True(r.Status == CheckStatus.Passed, $"{r.Check.Id} failed a correct solution: {r.Message}"));
        Assert.Equal(report.MaxScore, report.Score);
    }
}
