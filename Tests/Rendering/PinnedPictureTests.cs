using System.Security.Cryptography;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Scenes;

namespace PathTracing.Tests.Rendering;

/// <summary>
/// Every built-in scene and every shipped scene file, with every framework kernel, renders the bytes pinned in
/// <c>PinnedPictures.txt</c>: a redesign of the code behind the kernels must not change a single picture.
/// </summary>
/// <remarks>
/// A small image (40x30, 4 samples per pixel, seed 7) reaches every kind of surface the scenes hold and takes
/// about a second for all of them. A picture that changes on purpose (a fixed bug, a new sampling routine) is
/// pinned again from the message, which prints its new line.
/// </remarks>
public class PinnedPictureTests
{
    private const int Width = 40, Height = 30, SamplesPerPixel = 4;
    private const uint Seed = 7;

    public static TheoryData<string> Scenes()
    {
        var data = new TheoryData<string>();
        foreach (SceneInfo info in SceneLibrary.BuiltIn) data.Add(info.Name);
        string folder = Path.Combine(SceneLibrary.DataFolder, "mitsuba");
        foreach (string file in Directory.EnumerateFiles(folder, "*.xml", SearchOption.AllDirectories).Order(StringComparer.Ordinal))
            data.Add(Path.GetRelativePath(folder, file).Replace('\\', '/'));
        return data;
    }

    [Theory]
    [MemberData(nameof(Scenes))]
    public void Every_kernel_renders_the_pinned_bytes(string scene)
    {
        Dictionary<string, string> pinned = Pinned();
        var wrong = new List<string>();
        foreach (KernelInfo kernel in FrameworkKernels())
        {
            string key = $"{scene} {kernel.Name}";
            string hash = Hash(scene, kernel.Name);
            if (!pinned.TryGetValue(key, out string? expected) || expected != hash) wrong.Add($"{key} {hash}   (pinned: {expected ?? "none"})");
        }
        Assert.True(wrong.Count == 0, "pictures differ from PinnedPictures.txt:\n" + string.Join("\n", wrong));
    }

    [Fact]
    public void The_hash_sees_a_change_of_one_sample()
    {
        // The pin must be able to fail: another seed is another picture, hence another hash.
        Scene scene = SceneLibrary.Load("cornell");
        IKernel kernel = KernelRegistry.Create("method2", scene);
        Assert.NotEqual(Hash(FrameRenderer.Render(kernel, scene.Camera, Width, Height, SamplesPerPixel, Seed).ToImage().Pixels),
            Hash(FrameRenderer.Render(kernel, scene.Camera, Width, Height, SamplesPerPixel, Seed + 1).ToImage().Pixels));
    }

    /// <summary>The kernels the framework itself registers (not a student's, which may change freely).</summary>
    private static IEnumerable<KernelInfo> FrameworkKernels()
    {
        Scene probe = SceneLibrary.Load("furnace");
        return KernelRegistry.All.Where(k => k.Create(probe).GetType().Assembly == typeof(Scene).Assembly);
    }

    private static string Hash(string scene, string kernel)
    {
        string path = Path.Combine(SceneLibrary.DataFolder, "mitsuba", scene);
        Scene loaded = SceneLibrary.Load(File.Exists(path) ? path : scene);
        IKernel made = KernelRegistry.Create(kernel, loaded);
        return Hash(FrameRenderer.Render(made, loaded.Camera, Width, Height, SamplesPerPixel, Seed).ToImage().Pixels);
    }

    private static string Hash(float[] pixels) =>
        Convert.ToHexString(SHA256.HashData(System.Runtime.InteropServices.MemoryMarshal.AsBytes(pixels.AsSpan())))[..16].ToLowerInvariant();

    private static Dictionary<string, string> Pinned()
    {
        string file = Path.Combine(AppContext.BaseDirectory, "PinnedPictures.txt");
        var pinned = new Dictionary<string, string>();
        foreach (string line in File.ReadAllLines(file))
        {
            if (line.Length == 0 || line.StartsWith('#')) continue;
            string[] parts = line.Split(' ', StringSplitOptions.RemoveEmptyEntries);
            pinned[$"{parts[0]} {parts[1]}"] = parts[2];
        }
        return pinned;
    }
}
