using System.Text;
using PathTracing.Assignments.Grading;
using PathTracing.Tests.Grading.Solutions;
using Xunit;

namespace PathTracing.Tests.Grading;

/// <summary>
/// How often the graders are wrong by chance: every correct solution (the reference and the catalogue's alternatives)
/// and every wrong one is graded with seeds 1 .. N. Goal: no correct solution ever loses a point, no wrong one ever
/// earns full marks or is graded without a message that names its mistake. Off in CI (fixed seeds there): run with
/// <c>PATHTRACER_GRADING_SEEDS=20 dotnet test Tests --filter Category=GradingRobustness</c>.
/// </summary>
[Trait("Category", "GradingRobustness")]
public sealed class GraderRobustnessTests(ITestOutputHelper output)
{
    public const string SeedsVariable = "PATHTRACER_GRADING_SEEDS";

    [Fact]
    public void Over_many_seeds_no_correct_solution_fails_and_no_wrong_one_passes()
    {
        string? setting = Environment.GetEnvironmentVariable(SeedsVariable);
        if (string.IsNullOrEmpty(setting)) Assert.Skip($"set {SeedsVariable}=20 to grade every catalogue solution with 20 seeds");
        if (!int.TryParse(setting, out int seeds) || seeds < 1) throw new ArgumentException($"{SeedsVariable}={setting}: expected a positive whole number");

        var correct = new List<CatalogueEntry>(Catalogue.Correct);
        correct.AddRange(Graders.Exercises.Select(e => new CatalogueEntry($"reference, exercise {e.Number}", e, Submission.Reference)));
        var report = new StringBuilder();
        int correctFailures = 0, wrongPasses = 0;
        report.AppendLine($"Correct solutions: gradings that lost points, of {seeds} seeds (goal 0)");
        foreach (CatalogueEntry entry in correct)
        {
            var lost = new Dictionary<string, int>();
            int failedGradings = 0;
            for (uint seed = 1; seed <= seeds; seed++)
            {
                GradeReport r = Graders.Grade(entry.Submission, seed, [entry.Exercise.Number]);
                if (r.Score < r.MaxScore) failedGradings++;
                foreach (CheckResult c in r.Results.Where(c => c.Status != CheckStatus.Passed))
                    lost[c.Check.Id] = lost.GetValueOrDefault(c.Check.Id) + 1;
            }
            correctFailures += failedGradings;
            report.AppendLine($"  {failedGradings,3}/{seeds}  {entry.Name}{(lost.Count > 0 ? "  (" + string.Join("; ", lost.Select(l => $"{l.Key} x{l.Value}")) + ")" : "")}");
        }
        report.AppendLine($"Wrong solutions: gradings with full marks, of {seeds} seeds (goal 0); gradings whose messages do not name the mistake " +
            "(goal 0); the scores, lowest to highest; the checks that caught it, and how often");
        int unnamed = 0;
        foreach (CatalogueEntry entry in Catalogue.Wrong)
        {
            var caught = new Dictionary<string, int>();
            int passedGradings = 0, unnamedGradings = 0, lowest = int.MaxValue, highest = 0, max = 0;
            for (uint seed = 1; seed <= seeds; seed++)
            {
                GradeReport r = Graders.Grade(entry.Submission, seed, [entry.Exercise.Number]);
                if (r.Score == r.MaxScore) passedGradings++;
                (lowest, highest, max) = (Math.Min(lowest, r.Score), Math.Max(highest, r.Score), r.MaxScore);
                var failed = r.Results.Where(c => c.Status == CheckStatus.Failed).ToList();
                if (entry.Diagnosis is { } phrase && !failed.Any(c => c.Message.Contains(phrase, StringComparison.OrdinalIgnoreCase))) unnamedGradings++;
                foreach (CheckResult c in failed) caught[c.Check.Name] = caught.GetValueOrDefault(c.Check.Name) + 1;
            }
            wrongPasses += passedGradings;
            unnamed += unnamedGradings;
            report.AppendLine($"  {passedGradings,3}/{seeds}  {unnamedGradings,3}/{seeds}  {(lowest == highest ? $"{lowest}" : $"{lowest}-{highest}"),5}/{max,-3} {entry.Name}  " +
                $"({string.Join("; ", caught.Select(c => $"{c.Key} x{c.Value}"))})");
        }
        report.AppendLine($"Total: {correctFailures} failed gradings of correct solutions, {wrongPasses} passed gradings of wrong ones, " +
            $"{unnamed} gradings of wrong ones that did not name the mistake");
        output.WriteLine(report.ToString());
        string? file = Environment.GetEnvironmentVariable("PATHTRACER_GRADING_ROBUSTNESS_REPORT");
        if (!string.IsNullOrEmpty(file)) File.WriteAllText(file, report.ToString());
        Assert.True(correctFailures == 0 && wrongPasses == 0 && unnamed == 0, report.ToString());
    }
}
