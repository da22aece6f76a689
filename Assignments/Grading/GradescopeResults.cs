using System.Text.Json;
using System.Text.Json.Serialization;
using PathTracing.Imaging;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// Gradescope's autograder results file (results.json): the total <c>score</c> and one entry per check in
/// <c>tests</c>, each with <c>name</c>, <c>score</c>, <c>max_score</c>, <c>output</c> (and <c>status</c>).
/// </summary>
public static class GradescopeResults
{
    public sealed record TestEntry(
        [property: JsonPropertyName("name")] string Name,
        [property: JsonPropertyName("score")] int Score,
        [property: JsonPropertyName("max_score")] int MaxScore,
        [property: JsonPropertyName("status")] string Status,
        [property: JsonPropertyName("output")] string Output);

    public sealed record Results(
        [property: JsonPropertyName("score")] int Score,
        [property: JsonPropertyName("output")] string Output,
        [property: JsonPropertyName("tests")] IReadOnlyList<TestEntry> Tests);

    private static readonly JsonSerializerOptions Options = new() { WriteIndented = true };

    /// <summary>The results object of a report.</summary>
    public static Results From(GradeReport report) => new(report.Score,
        $"Graded the {report.Submission} submission with seed {report.Seed}: {report.Score} of {report.MaxScore} points.",
        report.Results.Select(r => new TestEntry(
            $"Exercise {r.Check.Id}",
            r.Score,
            r.MaxScore,
            r.Status == CheckStatus.Passed ? "passed" : "failed",
            r.Message)).ToList());

    public static string ToJson(GradeReport report) => JsonSerializer.Serialize(From(report), Options);

    /// <summary>Writes results.json completely or not at all.</summary>
    public static void Write(GradeReport report, string path)
    {
        byte[] bytes = JsonSerializer.SerializeToUtf8Bytes(From(report), Options);
        AtomicFile.Write(path, stream => stream.Write(bytes));
    }
}
