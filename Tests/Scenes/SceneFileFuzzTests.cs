using System.Diagnostics;
using System.Text;
using System.Text.RegularExpressions;
using PathTracing.Scenes;
using PathTracing.Scenes.Wavefront;
using Xunit;

namespace PathTracing.Tests.Scenes;

/// <summary>
/// Mutated versions of the shared scene files, and random bytes as OBJ files, either load (and the loaded
/// scene builds its BVH) or fail with a <see cref="SceneLoadException"/>: never another exception, never a
/// hang. The mutations are the ones a hand-edited file suffers: flipped bytes, deleted, duplicated and
/// swapped lines, truncation, swapped attribute values, and numbers replaced by garbage. Fixed seed.
/// </summary>
public sealed partial class SceneFileFuzzTests(ITestOutputHelper output) : IDisposable
{
    private const int XmlCases = 1200;
    private const int ObjCases = 400;
    /// <summary>A hang guard, not a speed test: every case takes milliseconds; a loop that never ends would exceed it.</summary>
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(1);

    private static readonly string[] Garbage =
        ["NaN", "1e39", "-1e39", "abc", "", "0", "-0", "1e-45", "99999999999", "Infinity", "-Infinity", "1,2", "$x", "0x10", "--1", "1e308", "3.4e38", "-1", "16385", "2147483648"];

    private readonly SceneFiles.TempFolder folder = new();

    public void Dispose() => folder.Dispose();

    [GeneratedRegex("-?[0-9]+(\\.[0-9]+)?")]
    private static partial Regex NumberPattern();

    [GeneratedRegex("\"[^\"]*\"")]
    private static partial Regex AttributeValuePattern();

    [Fact]
    public void Mutated_scene_files_load_or_fail_with_a_SceneLoadException()
    {
        string[] scenes = ["cbox-boxes.xml", "furnace.xml", "icosphere-mirror.xml"];
        foreach (string file in new[] { "icosphere.obj" }.Concat(scenes)) File.Copy(SceneFiles.PathOf(file), Path.Combine(folder.Path, file));
        foreach (string file in scenes) SceneLibrary.Load(Path.Combine(folder.Path, file)).Prepare(); // warm up the JIT outside the timing
        var random = new Random(20261213);
        var outcomes = new Dictionary<string, int>();
        for (int i = 0; i < XmlCases; i++)
        {
            string original = File.ReadAllText(SceneFiles.PathOf(scenes[i % scenes.Length]));
            (string mutation, byte[] bytes) = Mutate(original, random);
            string path = Path.Combine(folder.Path, $"case{i}.xml");
            File.WriteAllBytes(path, bytes);
            string outcome = Run($"case {i} ({mutation} of {scenes[i % scenes.Length]})", () => SceneLibrary.Load(path).Prepare());
            outcomes[outcome] = outcomes.GetValueOrDefault(outcome) + 1;
        }
        output.WriteLine($"{XmlCases} mutated scene files: " + string.Join(", ", outcomes.Select(o => $"{o.Value} {o.Key}")));
        Assert.True(outcomes.GetValueOrDefault("loaded") > 50 && outcomes.GetValueOrDefault("SceneLoadException") > 50,
            "the mutations should produce both loadable and broken files");
    }

    [Fact]
    public void Random_bytes_and_mutated_meshes_as_OBJ_load_or_fail_with_a_SceneLoadException()
    {
        var random = new Random(7);
        string icosphere = File.ReadAllText(SceneFiles.PathOf("icosphere.obj"));
        ObjLoader.Parse(icosphere, "warm-up.obj", false);
        var outcomes = new Dictionary<string, int>();
        const string alphabet = "vnft/ -0123456789.e#\n\r\tgso";
        for (int i = 0; i < ObjCases; i++)
        {
            byte[] bytes;
            string kind;
            switch (i % 3)
            {
                case 0:
                    kind = "random bytes";
                    bytes = new byte[random.Next(4096)];
                    random.NextBytes(bytes);
                    break;
                case 1:
                    kind = "random OBJ-like text";
                    bytes = Encoding.ASCII.GetBytes(new string(Enumerable.Range(0, random.Next(4096)).Select(_ => alphabet[random.Next(alphabet.Length)]).ToArray()));
                    break;
                default:
                    (kind, bytes) = Mutate(icosphere, random);
                    break;
            }
            string path = Path.Combine(folder.Path, $"mesh{i}.obj");
            File.WriteAllBytes(path, bytes);
            bool faceNormals = random.Next(2) == 0;
            string outcome = Run($"OBJ case {i} ({kind})", () =>
            {
                var scene = new Scene("fuzz");
                scene.Add(ObjLoader.Load(path, faceNormals), Material.Diffuse(System.Numerics.Vector3.One));
                scene.Prepare();
            });
            outcomes[outcome] = outcomes.GetValueOrDefault(outcome) + 1;
        }
        output.WriteLine($"{ObjCases} OBJ cases: " + string.Join(", ", outcomes.Select(o => $"{o.Value} {o.Key}")));
    }

    /// <summary>Runs one case: it must end, within the limit, in success or a SceneLoadException naming a file.</summary>
    private static string Run(string what, Action load)
    {
        var watch = Stopwatch.StartNew();
        string outcome;
        try
        {
            load();
            outcome = "loaded";
        }
        catch (SceneLoadException e)
        {
            Assert.False(string.IsNullOrEmpty(e.File), $"{what}: the exception names no file");
            outcome = "SceneLoadException";
        }
        catch (Exception e)
        {
            Assert.Fail($"{what}: {e.GetType().Name} instead of a SceneLoadException: {e}");
            throw;
        }
        Assert.True(watch.Elapsed < Limit, $"{what} took {watch.Elapsed.TotalSeconds:F2} s");
        return outcome;
    }

    private static (string Mutation, byte[] Bytes) Mutate(string text, Random random)
    {
        string[] lines = text.Split('\n');
        switch (random.Next(7))
        {
            case 0:
                {
                    byte[] bytes = Encoding.UTF8.GetBytes(text);
                    int flips = 1 + random.Next(4);
                    for (int k = 0; k < flips; k++) bytes[random.Next(bytes.Length)] = (byte)random.Next(256);
                    return ("byte flips", bytes);
                }
            case 1:
                {
                    var list = lines.ToList();
                    list.RemoveAt(random.Next(list.Count));
                    return ("deleted line", Encoding.UTF8.GetBytes(string.Join('\n', list)));
                }
            case 2:
                {
                    var list = lines.ToList();
                    int at = random.Next(list.Count);
                    list.Insert(at, list[at]);
                    return ("duplicated line", Encoding.UTF8.GetBytes(string.Join('\n', list)));
                }
            case 3:
                {
                    var list = lines.ToList();
                    int a = random.Next(list.Count), b = random.Next(list.Count);
                    (list[a], list[b]) = (list[b], list[a]);
                    return ("swapped lines", Encoding.UTF8.GetBytes(string.Join('\n', list)));
                }
            case 4:
                return ("truncated", Encoding.UTF8.GetBytes(text[..random.Next(text.Length)]));
            case 5:
                {
                    var values = AttributeValuePattern().Matches(text);
                    if (values.Count < 2) return ("unchanged", Encoding.UTF8.GetBytes(text));
                    Match a = values[random.Next(values.Count)], b = values[random.Next(values.Count)];
                    if (a.Index > b.Index) (a, b) = (b, a);
                    if (a.Index == b.Index) return ("unchanged", Encoding.UTF8.GetBytes(text));
                    string swapped = text[..a.Index] + b.Value + text[(a.Index + a.Length)..b.Index] + a.Value + text[(b.Index + b.Length)..];
                    return ("swapped attribute values", Encoding.UTF8.GetBytes(swapped));
                }
            default:
                {
                    var numbers = NumberPattern().Matches(text);
                    Match n = numbers[random.Next(numbers.Count)];
                    string garbage = Garbage[random.Next(Garbage.Length)];
                    return ($"number {n.Value} -> '{garbage}'", Encoding.UTF8.GetBytes(text[..n.Index] + garbage + text[(n.Index + n.Length)..]));
                }
        }
    }
}
