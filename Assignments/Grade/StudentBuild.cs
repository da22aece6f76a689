using System.Diagnostics;
using System.Text.RegularExpressions;

namespace PathTracing.Assignments.Grade;

/// <summary>One compiler message: where (a file under the build's sources, its line and column), how bad, and what.</summary>
internal sealed record Diagnostic(string? File, int Line, int Column, bool IsError, string Code, string Text)
{
    /// <summary>"line 23, column 9: error CS0103: The name 'x' does not exist in the current context".</summary>
    public string Describe(string fileName) =>
        File is null ? $"{(IsError ? "error" : "warning")} {Code}: {Text}" : $"{fileName} line {Line}, column {Column}: {(IsError ? "error" : "warning")} {Code}: {Text}";
}

/// <summary>
/// Builds a submission's six files as the students' project (<c>Assignments/Assignments.csproj</c>, warnings shown, not
/// errors), from a folder of their own into a folder of their own, against the framework as already built: nothing of the
/// framework's tree is written, so the same tree can grade many submissions, one after another or at once.
/// </summary>
internal static partial class StudentBuild
{
    public sealed record Result(bool Succeeded, IReadOnlyList<Diagnostic> Diagnostics, string Log)
    {
        public IEnumerable<Diagnostic> Errors => Diagnostics.Where(d => d.IsError);
        public IEnumerable<Diagnostic> Warnings => Diagnostics.Where(d => !d.IsError);
    }

    public static readonly TimeSpan TimeLimit = TimeSpan.FromMinutes(5);

    /// <param name="framework">The framework's root (the folder with Assignments/, Framework/, Scenes/), built in <paramref name="configuration"/>.</param>
    /// <param name="sources">The folder of the six files, in their Exercise*/ folders.</param>
    /// <param name="output">Where the build writes (bin/ and obj/).</param>
    public static Result Run(string framework, string sources, string output, string configuration)
    {
        var info = new ProcessStartInfo("dotnet")
        {
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            UseShellExecute = false,
        };
        foreach (string argument in new[]
        {
            "build", Path.Combine(framework, "Assignments", "Assignments.csproj"), "-c", configuration, "--no-restore", "--no-dependencies",
            "-nologo", "-v:q", "-clp:NoSummary", $"-p:StudentSources={WithSlash(sources)}", $"-p:StudentOutput={WithSlash(output)}",
        })
            info.ArgumentList.Add(argument);
        info.Environment["DOTNET_CLI_TELEMETRY_OPTOUT"] = "1";
        info.Environment["DOTNET_NOLOGO"] = "1";
        using Process process = Process.Start(info) ?? throw new InvalidOperationException("cannot start dotnet");
        Task<string> stdout = process.StandardOutput.ReadToEndAsync(), stderr = process.StandardError.ReadToEndAsync();
        if (!process.WaitForExit(TimeLimit))
        {
            process.Kill(entireProcessTree: true);
            process.WaitForExit();
            return new Result(false, [new Diagnostic(null, 0, 0, true, "TIMEOUT", $"the build did not finish within {TimeLimit.TotalMinutes} minutes")], "");
        }
        string log = stdout.Result + stderr.Result;
        var diagnostics = new List<Diagnostic>();
        var seen = new HashSet<string>();
        foreach (string line in log.Split('\n').Select(l => l.TrimEnd('\r')))
        {
            if (!seen.Add(line)) continue;
            Match m = Located().Match(line);
            if (m.Success)
                diagnostics.Add(new Diagnostic(Path.GetFullPath(m.Groups["file"].Value), int.Parse(m.Groups["line"].Value), int.Parse(m.Groups["column"].Value),
                    m.Groups["kind"].Value == "error", m.Groups["code"].Value, m.Groups["text"].Value));
            else if (Unlocated().Match(line) is { Success: true } u)
                diagnostics.Add(new Diagnostic(null, 0, 0, u.Groups["kind"].Value == "error", u.Groups["code"].Value, u.Groups["text"].Value));
        }
        bool succeeded = process.ExitCode == 0;
        if (!succeeded && !diagnostics.Any(d => d.IsError))
            diagnostics.Add(new Diagnostic(null, 0, 0, true, "BUILD", $"the build failed (exit code {process.ExitCode}) without a compiler message: {log.Trim()}"));
        return new Result(succeeded, diagnostics, log);
    }

    private static string WithSlash(string folder) => Path.EndsInDirectorySeparator(folder) ? folder : folder + Path.DirectorySeparatorChar;

    /// <summary>MSBuild's "file(line,column): error CS0103: text [project]".</summary>
    [GeneratedRegex(@"^\s*(?<file>[^(]+?)\((?<line>\d+),(?<column>\d+)(?:,\d+,\d+)?\)\s*:\s*(?<kind>error|warning)\s+(?<code>\w+)\s*:\s*(?<text>.*?)(?:\s+\[[^\]]*\])?$")]
    private static partial Regex Located();

    /// <summary>A message with no place: "error MSB1009: text", or "file : error NETSDK1004: text".</summary>
    [GeneratedRegex(@"^(?:[^:]*:\s*)?(?<kind>error|warning)\s+(?<code>[A-Z]+\d+)\s*:\s*(?<text>.*?)(?:\s+\[[^\]]*\])?$")]
    private static partial Regex Unlocated();
}
