using PathTracing.Assignments.Grading;
using Xunit;

namespace PathTracing.Tests.Grading;

/// <summary>
/// The graders as xunit tests: one test per check. What is graded is the framework's reference code by default,
/// which must earn full marks (that is what proves each grader right); with <c>PATHTRACER_GRADE=student</c> it is
/// the student's code in Assignments/. A check whose code under test still throws NotImplementedException is skipped.
/// </summary>
[Trait("Category", "Grading")]
public sealed class GradingTests
{
    public static TheoryData<string> Checks => new(Graders.All.Select(c => c.Id));

    [Theory]
    [MemberData(nameof(Checks))]
    public void The_graded_submission_passes(string check)
    {
        Submission submission = Submission.FromEnvironment();
        CheckResult result = Graders.Run(Graders.Get(check), submission, GradingCatalogueTests.Seed);
        if (result.Status == CheckStatus.NotAttempted) Assert.Skip($"{submission.Name}: {result.Message}");
        Assert.True(result.Status == CheckStatus.Passed, $"{submission.Name} failed {check}: {result.Message}");
    }

    [Fact]
    public void The_points_add_up_to_100_and_every_exercise_has_checks()
    {
        Assert.Equal(100, Graders.All.Sum(c => c.Points));
        Assert.All(Graders.Exercises, e => Assert.Contains(Graders.All, c => c.Exercise == e));
        Assert.Equal(Graders.All.Count, Graders.All.Select(c => c.Id).Distinct().Count());
    }
}
