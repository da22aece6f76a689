using OpenTK.Input;
using PathTracing.Rendering.Window;
using SixLabors.ImageSharp;
using SixLabors.ImageSharp.PixelFormats;
using Xunit;

namespace PathTracing.Tests.Window;

/// <summary>
/// Regenerates docs/window-lecture.png and docs/window-split.png from the real window (what glReadPixels
/// reads back, overlay included), and prints the frame times the window measured. Runs only when asked:
/// <c>PATHTRACER_WINDOW_SCREENSHOTS=docs .ci/with-display dotnet test --filter FullyQualifiedName~WindowScreenshots</c>.
/// </summary>
[Trait("Category", "Window")]
[Collection(nameof(RealWindow))]
public sealed class WindowScreenshots
{
    [Fact]
    public void Screenshots_of_the_lecture_scene_for_the_docs()
    {
        string? folder = Environment.GetEnvironmentVariable("PATHTRACER_WINDOW_SCREENSHOTS");
        if (string.IsNullOrEmpty(folder)) Assert.Skip("set PATHTRACER_WINDOW_SCREENSHOTS to a folder to regenerate the docs screenshots");
        if (DisplayProbe.Probe(out string why) != DisplayProbe.Answer.Yes) Assert.Skip($"no display: {why}");
        // Enough samples that the picture shows what each kernel converges to; on a loaded machine that takes minutes.
        int samples = int.TryParse(Environment.GetEnvironmentVariable("PATHTRACER_WINDOW_SPP"), out int n) ? n : 16;
        var options = new WindowOptions("lecture", "pathtracer", 640, 360, 1, () => 1, null, folder);
        int result = LiveWindow.RunForTest(options, driver =>
        {
            LiveSession session = driver.Session;
            driver.SendKey(Key.BracketRight);
            driver.SendKey(Key.BracketRight);
            driver.SendKey(Key.BracketRight);
            Assert.True(driver.RunUntil(() => session.Stats.SamplesPerPixel >= samples, 900));
            Save(driver, Path.Combine(folder, "window-lecture.png"));
            TestContext.Current.TestOutputHelper?.WriteLine($"pathtracer: {session.Stats}");

            driver.SendKey(Key.Number2);
            Assert.True(driver.RunUntil(() => session.Stats.Kernel == "method2" && session.Stats.SamplesPerPixel >= samples, 900));
            TestContext.Current.TestOutputHelper?.WriteLine($"method2: {session.Stats}");

            driver.SendKey(Key.F);
            Assert.True(driver.RunUntil(() => session.Stats.Kernel == "method1 | method2" && session.Stats.SamplesPerPixel >= samples, 900));
            Save(driver, Path.Combine(folder, "window-split.png"));
            TestContext.Current.TestOutputHelper?.WriteLine($"split: {session.Stats}");
        });
        Assert.Equal(0, result);
    }

    private static void Save(WindowDriver driver, string path)
    {
        (byte[] rgba, int w, int h) = driver.ReadFramebuffer();
        using var image = SixLabors.ImageSharp.Image.LoadPixelData<Rgba32>(rgba, w, h);
        image.SaveAsPng(path);
    }
}
