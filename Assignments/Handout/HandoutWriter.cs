using System.Diagnostics;
using System.Text;
using PathTracing.Assignments.Grading;

namespace PathTracing.Assignments.Handout;

/// <summary>What <see cref="HandoutWriter.Write"/> did.</summary>
public sealed record HandoutReport(int Copied, IReadOnlyList<string> Solutions, IReadOnlyList<string> Fenced, int InstructorOnly);

/// <summary>
/// Writes the student edition of the repository (<see cref="HandoutRules"/>): its files, a solution file without the
/// projects it left out, and the reference measurements the student edition's graders compare with (<see cref="StoredReferences"/>).
/// </summary>
public static class HandoutWriter
{
    public const string Solution = "PathTracer.sln";

    /// <summary>The repository this tool belongs to: the nearest folder above <paramref name="start"/> that holds <see cref="Solution"/>.</summary>
    public static string FindRepository(string start)
    {
        for (var dir = new DirectoryInfo(start); dir is not null; dir = dir.Parent)
            if (File.Exists(Path.Combine(dir.FullName, Solution)) && Directory.Exists(Path.Combine(dir.FullName, "Framework"))) return dir.FullName;
        throw new IOException($"no {Solution} with a Framework folder above {start}: run the tool from inside the repository");
    }

    /// <summary>Writes the student edition of <paramref name="repository"/> into <paramref name="output"/> (which must not exist, or be empty).</summary>
    public static HandoutReport Write(string repository, string output)
    {
        output = Path.GetFullPath(output);
        if (Directory.Exists(output) && Directory.EnumerateFileSystemEntries(output).Any())
            throw new IOException($"{output} is not empty: the student edition is written into a new or empty folder");
        if (output.StartsWith(Path.GetFullPath(repository) + Path.DirectorySeparatorChar, StringComparison.Ordinal))
            throw new IOException($"{output} is inside the repository; write the student edition elsewhere");
        int copied = 0, instructorOnly = 0;
        var solutions = new List<string>();
        var fenced = new List<string>();
        var kept = new HashSet<string>(StringComparer.Ordinal);
        foreach (string path in Files(repository))
        {
            string source = Path.Combine(repository, path);
            if (!File.Exists(source)) continue; // deleted in the work tree but still tracked
            string? text = IsText(path) ? File.ReadAllText(source) : null;
            FileFate fate = HandoutRules.Classify(path, text);
            if (fate == FileFate.InstructorOnly) instructorOnly++;
            if (fate == FileFate.Solution) solutions.Add(path);
            if (fate is FileFate.InstructorOnly or FileFate.Solution) continue;
            string target = Path.Combine(output, path);
            Directory.CreateDirectory(Path.GetDirectoryName(target)!);
            if (fate == FileFate.Rewritten)
            {
                fenced.Add(path);
                File.WriteAllText(target, HandoutRules.Rewrite(path, text!), new UTF8Encoding(false));
            }
            else File.Copy(source, target);
            kept.Add(path);
            copied++;
        }
        string solutionFile = Path.Combine(output, Solution);
        File.WriteAllText(solutionFile, WithoutProjectsLeftOut(File.ReadAllText(solutionFile), kept), new UTF8Encoding(false));
        StoredReferences.Write(Path.Combine(output, "Assignments", "Grading", StoredReferences.Folder));
        foreach (string path in kept.Where(IsText))
            if (HandoutRules.HasMarkers(File.ReadAllText(Path.Combine(output, path))))
                throw new InvalidDataException($"{path} still holds a handout marker or directive in the student edition");
        return new HandoutReport(copied, solutions, fenced, instructorOnly);
    }

    /// <summary>The repository's files, relative with '/': git's tracked files where there is a .git, else every file but bin/, obj/ and .git/.</summary>
    public static IReadOnlyList<string> Files(string repository)
    {
        if (Directory.Exists(Path.Combine(repository, ".git")) || File.Exists(Path.Combine(repository, ".git")))
        {
            var git = new ProcessStartInfo("git", ["-C", repository, "ls-files", "-z"]) { RedirectStandardOutput = true, UseShellExecute = false };
            using Process process = Process.Start(git) ?? throw new InvalidOperationException("git could not be started");
            string listing = process.StandardOutput.ReadToEnd();
            process.WaitForExit();
            if (process.ExitCode != 0) throw new InvalidOperationException($"git ls-files failed in {repository} (exit code {process.ExitCode})");
            return listing.Split('\0', StringSplitOptions.RemoveEmptyEntries);
        }
        string[] skipped = ["bin", "obj", ".git"];
        return Directory.EnumerateFiles(repository, "*", SearchOption.AllDirectories)
            .Select(f => Path.GetRelativePath(repository, f).Replace('\\', '/'))
            .Where(f => !f.Split('/').Any(part => skipped.Contains(part)))
            .Order(StringComparer.Ordinal).ToArray();
    }

    private static bool IsText(string path) =>
        Path.GetExtension(path) is ".cs" or ".md" or ".csproj" or ".props" or ".sln" or ".json" or ".txt" or ".xml" or "" or ".sh";

    /// <summary>The solution file without the projects whose files the student edition left out (the tests, this tool).</summary>
    private static string WithoutProjectsLeftOut(string solution, HashSet<string> kept)
    {
        var lines = solution.Split('\n').ToList();
        var dropped = new List<string>();
        for (int i = 0; i < lines.Count; i++)
        {
            // Project("{type}") = "Name", "Folder\Name.csproj", "{guid}"
            string[] parts = lines[i].Split('"');
            if (!lines[i].StartsWith("Project(", StringComparison.Ordinal) || parts.Length < 8) continue;
            string project = parts[5].Replace('\\', '/');
            if (!project.EndsWith("proj", StringComparison.Ordinal) || kept.Contains(project)) continue;
            dropped.Add(parts[7]);
            int end = lines.FindIndex(i, l => l.TrimEnd('\r') == "EndProject");
            lines.RemoveRange(i, end - i + 1);
            i--;
        }
        return string.Join('\n', lines.Where(l => !dropped.Any(guid => l.Contains(guid, StringComparison.OrdinalIgnoreCase))));
    }
}
