using System.Diagnostics;
using System.Text;
using System.Text.RegularExpressions;
using PathTracing.Scenes;
using PathTracing.Scenes.Mitsuba;
using Xunit;

namespace PathTracing.Tests.Scenes;

/// <summary>
/// Hostile scene files: deep nesting, long chains of references, includes that fan out, huge counts, DTDs and entities,
/// reflectances above 1 in every form, numbers whose products overflow. Each must be refused with one
/// <see cref="SceneLoadException"/> naming the file, a line and the problem, within <see cref="HostileLimit"/> (a generous
/// bound: each takes well under a second; the old loader crashed on some, and took minutes or forever on others). The small
/// ones are kept in <c>Data/hostile</c>, each with the message it expects in its first line's comment; the big ones are
/// made here.
/// </summary>
public sealed partial class SceneFileFuzzTests
{
    private static readonly TimeSpan HostileLimit = TimeSpan.FromSeconds(10);

    private static string HostileFolder => Path.Combine(AppContext.BaseDirectory, "Scenes", "Data", "hostile");

    [GeneratedRegex("<!-- expect: (.*) -->")]
    private static partial Regex ExpectPattern();

    public static TheoryData<string> HostileFiles() =>
        [.. Directory.GetFiles(HostileFolder, "*.xml").Select(Path.GetFileName).OfType<string>().Order(StringComparer.Ordinal)];

    [Theory]
    [MemberData(nameof(HostileFiles))]
    public void Each_hostile_file_of_the_corpus_is_refused_quickly(string name)
    {
        string path = Path.Combine(HostileFolder, name);
        string expected = ExpectPattern().Match(File.ReadAllLines(path)[0]).Groups[1].Value;
        Assert.NotEqual("", expected);
        Refused(path, expected);
    }

    [Fact]
    public void A_flat_chain_of_20000_bsdfs_each_referencing_the_next_is_refused()
    {
        const int n = 20000;
        var text = new StringBuilder("<scene version=\"3.0.0\">\n<shape type=\"sphere\"><ref id=\"b0\"/></shape>\n");
        for (int i = 0; i < n; i++) text.Append($"<bsdf type=\"twosided\" id=\"b{i}\"><ref id=\"b{i + 1}\"/></bsdf>\n");
        text.Append($"<bsdf type=\"diffuse\" id=\"b{n}\"/>\n</scene>\n");
        // The XML is flat: only the depth of the references can catch it.
        var e = Refused(folder.Write("chain.xml", text.ToString()), $"bsdfs nest deeper than {MitsubaLimits.MaxBsdfDepth}");
        Assert.Equal(3 + MitsubaLimits.MaxBsdfDepth, e.Line);
    }

    [Theory]
    [InlineData("<bsdf type=\"twosided\">", "</bsdf>", 15000)]
    [InlineData("<a>", "</a>", 120000)]
    public void Deeply_nested_elements_are_refused_at_the_depth_limit(string open, string close, int depth)
    {
        var text = new StringBuilder("<scene version=\"3.0.0\">\n");
        for (int i = 0; i < depth; i++) text.Append(open).Append('\n');
        for (int i = 0; i < depth; i++) text.Append(close).Append('\n');
        text.Append("</scene>\n");
        var e = Refused(folder.Write("deep.xml", text.ToString()), $"nest deeper than {MitsubaLimits.MaxElementDepth} levels");
        Assert.Equal(1 + MitsubaLimits.MaxElementDepth, e.Line);
    }

    [Fact]
    public void More_elements_than_the_limit_are_refused_also_across_included_files()
    {
        string many = string.Concat(Enumerable.Repeat("<integrator/>", MitsubaLimits.MaxElements / 2));
        folder.Write("half.xml", $"<scene version=\"3.0.0\">{many}</scene>");
        // Each file alone is under the limit; the two together are over it.
        Refused(folder.Write("both.xml", "<scene version=\"3.0.0\"><include filename=\"half.xml\"/><include filename=\"half.xml\"/></scene>"),
            $"more than {MitsubaLimits.MaxElements:N0} elements");
        Refused(folder.Write("flat.xml", $"<scene version=\"3.0.0\">{many}{many}</scene>"), $"more than {MitsubaLimits.MaxElements:N0} elements");
    }

    [Fact]
    public void Ten_files_that_each_include_the_next_ten_times_are_refused()
    {
        for (int i = 0; i < 10; i++)
        {
            string body = i < 9 ? string.Concat(Enumerable.Repeat($"<include filename=\"f{i + 1}.xml\"/>\n", 10)) : "<integrator type=\"path\"/>";
            folder.Write($"f{i}.xml", $"<scene version=\"3.0.0\">\n{body}</scene>\n");
        }
        Refused(Path.Combine(folder.Path, "f0.xml"), $"more than {MitsubaLimits.MaxIncludedFiles} included files");
    }

    [Fact]
    public void A_huge_DTD_is_refused_with_its_own_message_and_line()
    {
        string entities = string.Concat(Enumerable.Range(0, 20000).Select(i => $"<!ENTITY e{i} \"{new string('x', 40)}\">\n"));
        var e = Refused(folder.Write("dtd.xml", $"<?xml version=\"1.0\"?>\n<!DOCTYPE scene [\n{entities}]>\n<scene version=\"3.0.0\">&e1;</scene>\n"), "a DTD");
        Assert.Equal(2, e.Line);
    }

    /// <summary>Loads <paramref name="path"/> on another thread, which must end within the limit in a SceneLoadException naming a file, a line and <paramref name="problem"/>.</summary>
    private SceneLoadException Refused(string path, string problem)
    {
        var watch = Stopwatch.StartNew();
        Task<Exception?> load = Task.Run(() =>
        {
            try
            {
                SceneLibrary.Load(path).Prepare();
                return null;
            }
            catch (Exception e)
            {
                return e;
            }
        });
        Assert.True(load.Wait(HostileLimit), $"{Path.GetFileName(path)}: not refused within {HostileLimit.TotalSeconds} s");
        Exception? error = load.Result;
        Assert.True(error is not null, $"{Path.GetFileName(path)} loaded; it should be refused with \"{problem}\"");
        var refusal = Assert.IsType<SceneLoadException>(error);
        output.WriteLine($"{Path.GetFileName(path)}: {watch.Elapsed.TotalSeconds:F3} s: {refusal.Message}");
        Assert.False(string.IsNullOrEmpty(refusal.File), $"{path}: the exception names no file");
        Assert.True(refusal.Line > 0, $"{path}: the exception names no line: {refusal.Message}");
        Assert.Contains(problem, refusal.Message);
        return refusal;
    }
}
