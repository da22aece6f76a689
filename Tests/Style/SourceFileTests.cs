namespace PathTracing.Tests.Style;

/// <summary>The layout's rules that a file can break unnoticed: no source file of the program grows past 500 lines.</summary>
public class SourceFileTests
{
    /// <summary>Above this a file holds more than one idea, and a reader loses the thread (issue 18).</summary>
    private const int MostLines = 500;

    [Fact]
    public void No_source_file_of_the_program_is_longer_than_500_lines()
    {
        string root = RepositoryRoot();
        var tooLong = new List<string>();
        foreach (string folder in new[] { "Framework", "Scenes", "Renderer", "Assignments" })
            foreach (string file in Directory.EnumerateFiles(Path.Combine(root, folder), "*.cs", SearchOption.AllDirectories))
            {
                string relative = Path.GetRelativePath(root, file);
                if (relative.Split(Path.DirectorySeparatorChar).Any(part => part is "bin" or "obj")) continue;
                int lines = File.ReadLines(file).Count();
                if (lines > MostLines) tooLong.Add($"{relative}: {lines} lines");
            }
        Assert.True(tooLong.Count == 0, $"files over {MostLines} lines:\n" + string.Join("\n", tooLong));
    }

    /// <summary>The folder that holds PathTracer.sln, found upwards from the test's own folder.</summary>
    internal static string RepositoryRoot()
    {
        for (DirectoryInfo? dir = new(AppContext.BaseDirectory); dir is not null; dir = dir.Parent)
            if (File.Exists(Path.Combine(dir.FullName, "PathTracer.sln"))) return dir.FullName;
        throw new InvalidOperationException("PathTracer.sln not found above " + AppContext.BaseDirectory);
    }
}
