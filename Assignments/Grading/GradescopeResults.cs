using System.Text.Encodings.Web;
using System.Text.Json;
using System.Text.Json.Serialization;
using PathTracing.Imaging;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// Gradescope's autograder results file (results.json, https://gradescope-autograders.readthedocs.io/en/latest/specs/):
/// the total <c>score</c>, the <c>execution_time</c> in seconds, and one entry per check in <c>tests</c>, each with
/// <c>name</c>, <c>number</c>, <c>score</c>, <c>max_score</c>, <c>status</c>, <c>output</c> and <c>visibility</c>.
/// </summary>
/// <remarks>
/// Visibility, chosen on purpose: every test is <c>visible</c> at once, because its message is the feedback a student
/// learns from and tells nothing a student may not know (no hidden scenes, no solution); the autograder's own
/// standard output is <c>hidden</c>, because it holds the build log with the autograder's paths and whatever the
/// submission printed, which only an instructor debugging the autograder needs.
/// </remarks>
public static class GradescopeResults
{
    public const string Visible = "visible";
    public const string Hidden = "hidden";

    public sealed record TestEntry(
        [property: JsonPropertyName("name")] string Name,
        [property: JsonPropertyName("number")] string Number,
        [property: JsonPropertyName("score")] int Score,
        [property: JsonPropertyName("max_score")] int MaxScore,
        [property: JsonPropertyName("status")] string Status,
        [property: JsonPropertyName("output")] string Output,
        [property: JsonPropertyName("visibility")] string Visibility = Visible);

    public sealed record Results(
        [property: JsonPropertyName("score")] int Score,
        [property: JsonPropertyName("execution_time")] int ExecutionTime,
        [property: JsonPropertyName("output")] string Output,
        [property: JsonPropertyName("visibility")] string Visibility,
        [property: JsonPropertyName("stdout_visibility")] string StdoutVisibility,
        [property: JsonPropertyName("tests")] IReadOnlyList<TestEntry> Tests);

    // Gradescope shows the text as text (in a pre block), so no need to escape "<" or "'" as for HTML.
    private static readonly JsonSerializerOptions Options = new() { WriteIndented = true, Encoder = JavaScriptEncoder.UnsafeRelaxedJsonEscaping };

    /// <summary>The results of <paramref name="tests"/>: the score is their sum.</summary>
    public static Results Of(IReadOnlyList<TestEntry> tests, string output, TimeSpan elapsed) =>
        new(tests.Sum(t => t.Score), (int)Math.Ceiling(elapsed.TotalSeconds), output, Visible, Hidden, tests);

    /// <summary>The results object of a report, <paramref name="preface"/> (what the autograder did first) before its summary.</summary>
    public static Results From(GradeReport report, TimeSpan elapsed, string? preface = null)
    {
        string summary = $"Graded the {report.Submission} submission with seed {report.Seed}: {report.Score} of {report.MaxScore} points.";
        return Of(report.Results.Select(Entry).ToList(), string.IsNullOrEmpty(preface) ? summary : $"{preface}\n\n{summary}", elapsed);
    }

    /// <summary>A check's entry: passed when it earned its points; failed otherwise (failed, not attempted, or skipped after a time-out).</summary>
    public static TestEntry Entry(CheckResult r) => new(
        $"Exercise {r.Check.Id}",
        $"{r.Check.Exercise.Number}.{Graders.All.Where(c => c.Exercise == r.Check.Exercise).ToList().IndexOf(r.Check) + 1}",
        r.Score,
        r.MaxScore,
        r.Status == CheckStatus.Passed ? "passed" : "failed",
        r.Message);

    public static string ToJson(Results results) => JsonSerializer.Serialize(results, Options);

    /// <summary>Writes results.json completely or not at all.</summary>
    public static void Write(Results results, string path)
    {
        byte[] bytes = JsonSerializer.SerializeToUtf8Bytes(results, Options);
        AtomicFile.Write(path, stream => stream.Write(bytes));
    }

    /// <inheritdoc cref="Write(Results, string)"/>
    public static void Write(GradeReport report, string path, TimeSpan elapsed) => Write(From(report, elapsed), path);
}
