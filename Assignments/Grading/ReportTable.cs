using System.Globalization;
using System.Text;

namespace PathTracing.Assignments.Grading;

/// <summary>The report as text: per exercise its points, then each check passed, failed or not attempted, with its message.</summary>
public static class ReportTable
{
    public static string Format(GradeReport report)
    {
        var text = new StringBuilder();
        text.AppendLine(CultureInfo.InvariantCulture, $"Grading the {report.Submission} submission (seed {report.Seed})");
        text.AppendLine();
        foreach (var group in report.Results.GroupBy(r => r.Check.Exercise))
        {
            Exercise e = group.Key;
            int score = group.Sum(r => r.Score), max = group.Sum(r => r.MaxScore);
            string state = group.All(r => r.Status == CheckStatus.NotAttempted) ? "  (not attempted)" : "";
            text.AppendLine(CultureInfo.InvariantCulture, $"Exercise {e.Number}: {e.Title} ({e.SlidesText})   {score,3} / {max,-3}{state}");
            text.AppendLine(CultureInfo.InvariantCulture, $"  Assignments/{e.File}");
            foreach (CheckResult r in group)
            {
                string mark = r.Status switch { CheckStatus.Passed => "PASS", CheckStatus.Failed => "FAIL", _ => "SKIP" };
                text.AppendLine(CultureInfo.InvariantCulture, $"  [{mark}] {r.Score,2}/{r.MaxScore,-2} {r.Check.Name}");
                text.AppendLine(CultureInfo.InvariantCulture, $"              {r.Message}");
            }
            text.AppendLine();
        }
        text.AppendLine(CultureInfo.InvariantCulture, $"Total: {report.Score} / {report.MaxScore}");
        return text.ToString();
    }
}
