using System.Text;
using System.Text.RegularExpressions;

namespace PathTracing.Assignments.Handout;

/// <summary>What a file becomes in the student edition: left out, or copied as it is, or rewritten.</summary>
public enum FileFate { Copied, Rewritten, Solution, InstructorOnly }

/// <summary>
/// The rules that turn the instructor's repository into the student edition. Solutions are found by markers in the
/// source, not by a list of today's files, so a kernel or a file added later follows the same rules:
/// <list type="bullet">
/// <item>a file whose first lines say <c>// handout: solution</c> is a solution, and left out;</item>
/// <item>every file under <c>Framework/Kernels/</c> is a solution (a reference kernel) unless its first lines say
/// <c>// handout: framework</c>;</item>
/// <item>inside a kept C# file, <c>#if HANDOUT</c> ... <c>#else</c> ... <c>#endif</c> keeps the first branch and drops the
/// other (the solution), and <c>#if !HANDOUT</c> ... <c>#endif</c> drops its body; the directives go too;</item>
/// <item>a file whose first lines say <c>handout: instructor only</c>, or under one of <see cref="InstructorOnly"/>, is left out;
/// in Markdown, <c>&lt;!-- handout: instructor only --&gt;</c> ... <c>&lt;!-- handout: end --&gt;</c> is left out;</item>
/// <item>the students' kernels take the lecture's names: <c>[Kernel("student.method2", ...)]</c> becomes
/// <c>[Kernel("method2", ...)]</c>, and the documentation says <c>method2</c> where it said <c>student.method2</c>.</item>
/// </list>
/// </summary>
public static partial class HandoutRules
{
    public const string SolutionMarker = "// handout: solution";
    public const string FrameworkMarker = "// handout: framework";
    public const string InstructorOnlyMarker = "handout: instructor only";
    public const string RegionEnd = "<!-- handout: end -->";
    public const string KernelFolder = "Framework/Kernels/";

    /// <summary>
    /// Left out whole: the framework's test suite (it tests the reference kernels, and holds the graders' catalogue of
    /// mistakes and the robustness tests), CI, this tool, the Gradescope autograder and the robustness report.
    /// </summary>
    public static readonly string[] InstructorOnly =
        ["Tests/", ".ci/", "Assignments/Handout/", "Assignments/Gradescope/", "Assignments/robustness-20-seeds.txt"];

    /// <summary>How many first lines a file marker may sit in.</summary>
    private const int MarkerLines = 5;

    /// <summary>The fate of the file at <paramref name="path"/> (relative, with '/') whose text is <paramref name="text"/>.</summary>
    public static FileFate Classify(string path, string? text)
    {
        if (InstructorOnly.Any(prefix => path.StartsWith(prefix, StringComparison.Ordinal) || path == prefix.TrimEnd('/'))) return FileFate.InstructorOnly;
        if (text is null) return FileFate.Copied;
        string[] head = text.Split('\n').Take(MarkerLines).ToArray();
        if (head.Any(l => l.Contains(InstructorOnlyMarker, StringComparison.Ordinal))) return FileFate.InstructorOnly;
        if (head.Any(l => l.TrimStart().StartsWith(SolutionMarker, StringComparison.Ordinal))) return FileFate.Solution;
        bool framework = head.Any(l => l.TrimStart().StartsWith(FrameworkMarker, StringComparison.Ordinal));
        if (path.StartsWith(KernelFolder, StringComparison.Ordinal) && path.EndsWith(".cs", StringComparison.Ordinal) && !framework)
            return FileFate.Solution;
        return Rewrite(path, text) == text ? FileFate.Copied : FileFate.Rewritten;
    }

    /// <summary>The student edition's text of a kept file.</summary>
    public static string Rewrite(string path, string text)
    {
        if (path.EndsWith(".cs", StringComparison.Ordinal))
            return StudentKernelName().Replace(ResolveConditionals(path, DropMarkerLines(text)), "[Kernel(\"");
        if (path.EndsWith(".md", StringComparison.Ordinal))
            return StudentNameInText().Replace(DropRegions(path, text), "$1");
        return text;
    }

    /// <summary>True when <paramref name="text"/> still holds a handout directive or marker (the student edition must hold none).</summary>
    public static bool HasMarkers(string text) =>
        text.Contains(SolutionMarker, StringComparison.Ordinal) || text.Contains(FrameworkMarker, StringComparison.Ordinal) ||
        text.Contains(InstructorOnlyMarker, StringComparison.Ordinal) || HandoutDirective().IsMatch(text);

    private static string DropMarkerLines(string text) =>
        string.Concat(Lines(text).Where(l => !l.TrimStart().StartsWith("// handout:", StringComparison.Ordinal)));

    /// <summary>Keeps the <c>HANDOUT</c> side of every <c>#if HANDOUT</c> / <c>#if !HANDOUT</c>; other directives pass through.</summary>
    public static string ResolveConditionals(string path, string text)
    {
        var output = new StringBuilder(text.Length);
        // One entry per open #if: whether it is a HANDOUT one, and whether its current branch is kept.
        var open = new Stack<(bool Handout, bool Keep)>();
        bool Kept() => open.All(o => o.Keep);
        int number = 0;
        foreach (string line in Lines(text))
        {
            number++;
            string directive = line.Trim();
            if (HandoutIf().Match(directive) is { Success: true } m)
            {
                open.Push((true, m.Groups[1].Value != "!"));
                continue;
            }
            if (directive.StartsWith("#if", StringComparison.Ordinal)) open.Push((false, true));
            else if (directive.StartsWith("#elif", StringComparison.Ordinal) && open.TryPeek(out var e) && e.Handout)
                throw new InvalidDataException($"{path} line {number}: #elif inside #if HANDOUT is not supported");
            else if (directive.StartsWith("#else", StringComparison.Ordinal) && open.TryPeek(out var top) && top.Handout)
            {
                open.Pop();
                open.Push((true, !top.Keep));
                continue;
            }
            else if (directive.StartsWith("#endif", StringComparison.Ordinal))
            {
                if (!open.TryPop(out var closed)) throw new InvalidDataException($"{path} line {number}: #endif without #if");
                if (closed.Handout) continue;
                if (Kept()) output.Append(line);
                continue;
            }
            if (Kept()) output.Append(line);
        }
        if (open.Count > 0) throw new InvalidDataException($"{path}: an #if is not closed");
        return output.ToString();
    }

    private static string DropRegions(string path, string text)
    {
        var output = new StringBuilder(text.Length);
        bool inside = false;
        foreach (string line in Lines(text))
        {
            if (line.Contains(InstructorOnlyMarker, StringComparison.Ordinal)) inside = true;
            else if (line.Contains(RegionEnd, StringComparison.Ordinal))
            {
                if (!inside) throw new InvalidDataException($"{path}: {RegionEnd} without {InstructorOnlyMarker}");
                inside = false;
            }
            else if (!inside) output.Append(line);
        }
        if (inside) throw new InvalidDataException($"{path}: {InstructorOnlyMarker} is not closed by {RegionEnd}");
        return output.ToString();
    }

    /// <summary>The lines of <paramref name="text"/>, each with its line break.</summary>
    private static IEnumerable<string> Lines(string text)
    {
        int start = 0;
        while (start < text.Length)
        {
            int end = text.IndexOf('\n', start);
            end = end < 0 ? text.Length : end + 1;
            yield return text[start..end];
            start = end;
        }
    }

    [GeneratedRegex(@"^#if\s+(!?)HANDOUT\s*$")]
    private static partial Regex HandoutIf();

    [GeneratedRegex(@"^\s*#(if|elif)\s+!?HANDOUT\b", RegexOptions.Multiline)]
    private static partial Regex HandoutDirective();

    [GeneratedRegex(@"\[Kernel\(""student\.")]
    private static partial Regex StudentKernelName();

    [GeneratedRegex(@"\bstudent\.([a-z][a-z0-9]*)")]
    private static partial Regex StudentNameInText();
}
