using PathTracing.Assignments.Grading;

namespace PathTracing.Assignments.Grade;

/// <summary>The file a submission holds for one exercise: where it is (relative to the submission), or null when it has none.</summary>
internal sealed record SubmittedFile(Exercise Exercise, string? Path, string? Relative)
{
    /// <summary>The exercise file's name, as the graders know it: <c>StudentMethod2.cs</c>.</summary>
    public string Name => System.IO.Path.GetFileName(Exercise.File);
}

/// <summary>
/// Finds the six exercise files in a submission, whatever folders the student zipped them in: by name (ignoring case), at
/// any depth. Of several files with one name the one in its exercise's folder (Exercise3-Method2/, as in the repository)
/// is graded, else the shallowest, then the first in ordinal order of its path; the others are listed as ignored, and so
/// are other .cs files: only the six files are graded (a helper class in a file of its own does not compile).
/// </summary>
internal static class SubmissionFiles
{
    public static IReadOnlyList<SubmittedFile> Find(string submission, List<string> notes)
    {
        var options = new EnumerationOptions { RecurseSubdirectories = true, IgnoreInaccessible = true, MatchCasing = MatchCasing.CaseInsensitive };
        string[] all = Directory.Exists(submission)
            ? Directory.EnumerateFiles(submission, "*.cs", options)
                .Where(f => !Relative(submission, f).Split('/').Any(part => part == "__MACOSX" || part.StartsWith("._", StringComparison.Ordinal)))
                .ToArray()
            : [];
        var used = new HashSet<string>();
        var found = new List<SubmittedFile>();
        foreach (Exercise exercise in Graders.Exercises)
        {
            string name = Path.GetFileName(exercise.File);
            string[] candidates = all.Where(f => string.Equals(Path.GetFileName(f), name, StringComparison.OrdinalIgnoreCase))
                .OrderBy(f => InItsFolder(f, exercise) ? 0 : 1)
                .ThenBy(f => Relative(submission, f).Count(c => c == '/'))
                .ThenBy(f => Relative(submission, f), StringComparer.Ordinal).ToArray();
            used.UnionWith(candidates);
            if (candidates.Length == 0)
            {
                found.Add(new SubmittedFile(exercise, null, null));
                notes.Add($"Exercise {exercise.Number}: no {name} in the submission, so the exercise is not attempted.");
                continue;
            }
            found.Add(new SubmittedFile(exercise, candidates[0], Relative(submission, candidates[0])));
            if (candidates.Length > 1)
                notes.Add($"Exercise {exercise.Number}: {candidates.Length} files are named {name}; graded {Relative(submission, candidates[0])} " +
                    $"({(InItsFolder(candidates[0], exercise) ? "the one in the exercise's folder" : "the one nearest the top")}), ignored " +
                    $"{string.Join(", ", candidates.Skip(1).Select(f => Relative(submission, f)))}.");
        }
        string[] others = all.Where(f => !used.Contains(f)).Select(f => Relative(submission, f)).Order(StringComparer.Ordinal).ToArray();
        if (others.Length > 0)
            notes.Add($"Ignored {others.Length} other .cs file{(others.Length == 1 ? "" : "s")} (only the six exercise files are graded): " +
                string.Join(", ", others.Take(10)) + (others.Length > 10 ? ", ..." : "") + ".");
        return found;
    }

    /// <summary>True when <paramref name="file"/> is in a folder named as its exercise's in the repository (Exercise3-Method2).</summary>
    private static bool InItsFolder(string file, Exercise exercise) =>
        string.Equals(Path.GetFileName(Path.GetDirectoryName(file)), Path.GetDirectoryName(exercise.File), StringComparison.OrdinalIgnoreCase);

    public static string Relative(string root, string path) => Path.GetRelativePath(root, path).Replace('\\', '/');
}
