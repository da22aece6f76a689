using System.Numerics;
using OpenTK.Input;
using PathTracing.Imaging;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Rendering.Window;
using Xunit;
using static PathTracing.Tests.Window.SessionHelpers;

namespace PathTracing.Tests.Window;

/// <summary>The real window and the process-wide DISPLAY variable are one per process: these tests never run in parallel.</summary>
[CollectionDefinition(nameof(RealWindow), DisableParallelization = true)]
public sealed class RealWindow;

/// <summary>
/// The live window itself, under an X server (CI: <c>.ci/with-display dotnet test</c>): it opens, shows the
/// accumulator's tone-mapped image, and acts on keys typed through the X server. Skipped when no display opens.
/// </summary>
[Trait("Category", "Window")]
[Collection(nameof(RealWindow))]
public sealed class LiveWindowTests : IDisposable
{
    private const int W = 160, H = 90;
    private readonly string folder = Directory.CreateTempSubdirectory("pathtracer-window-").FullName;

    public void Dispose() => Directory.Delete(folder, recursive: true);

    private WindowOptions Options(string kernel, int w = W, int h = H) =>
        new("cornell", kernel, w, h, 11, () => throw new InvalidOperationException("the window should have opened"), null, folder);

    private static void SkipWithoutDisplay()
    {
        if (DisplayProbe.Probe(out string why) != DisplayProbe.Answer.Yes) Assert.Skip($"no display: {why}");
    }

    private static void WaitIdle(WindowDriver driver) =>
        Assert.True(driver.RunUntil(() => driver.Session.IsIdle && driver.Session.Stats.Paused), "the worker did not go idle after pausing");

    /// <summary>
    /// One window for all checks, since OpenTK's state is per process. Keys go through xdotool (the real
    /// X KeyDown path) when it is installed, else through the KeyDown handler; the test output says which.
    /// </summary>
    [Fact]
    public void The_window_shows_the_average_and_answers_keys()
    {
        SkipWithoutDisplay();
        string keyPath = "";
        int result = LiveWindow.RunForTest(Options("method2"), driver =>
        {
            LiveSession session = driver.Session;
            Assert.Equal((W, H), (driver.ClientWidth, driver.ClientHeight));
            Assert.True(driver.RunUntil(() => session.Stats.SamplesPerPixel >= 3), "no frames rendered");

            // Overlay off, pause: the framebuffer read back before the swap is the accumulator's tone-mapped image.
            driver.SendKey(Key.O);
            driver.SendKey(Key.Space);
            WaitIdle(driver);
            int paused = session.LeftAccumulator.SamplesPerPixel;
            (byte[] pixels, int w, int h) = driver.ReadFramebuffer();
            Assert.Equal((W, H), (w, h));
            Assert.True(LargestDifference(ToneMapper.ToRgba8(session.LeftAccumulator.ToImage(), session.Exposure), pixels) <= 1,
                "framebuffer differs from the tone-mapped average by more than 1/255");

            // Paused: the sample count stays.
            driver.RunFor(0.3);
            Assert.Equal(paused, session.Stats.SamplesPerPixel);
            Assert.Equal(paused, session.LeftAccumulator.SamplesPerPixel);

            // Exposure changes the picture, not the average.
            driver.SendKey(Key.Plus);
            Assert.True(driver.RunUntil(() => session.IsIdle && session.Stats.Exposure > 1.4f));
            Assert.Equal(paused, session.LeftAccumulator.SamplesPerPixel);
            (pixels, _, _) = driver.ReadFramebuffer();
            Assert.True(LargestDifference(ToneMapper.ToRgba8(session.LeftAccumulator.ToImage(), session.Exposure), pixels) <= 1);
            driver.SendKey(Key.Minus);

            // A number key switches the kernel and restarts the average (paused: it stays at 0).
            driver.SendKey(Key.Number1);
            Assert.Equal(KernelRegistry.All[0].Name, session.KernelName);
            Assert.True(driver.RunUntil(() => session.IsIdle && session.Stats.Kernel == KernelRegistry.All[0].Name));
            Assert.Equal(0, session.Stats.SamplesPerPixel);
            driver.SendKey(Key.Space);
            Assert.True(driver.RunUntil(() => session.Stats.SamplesPerPixel >= 2), "rendering did not continue after Space");

            // R restarts the count.
            int before = session.Stats.SamplesPerPixel;
            driver.SendKey(Key.Space);
            WaitIdle(driver);
            driver.SendKey(Key.R);
            Assert.True(driver.RunUntil(() => session.IsIdle && session.Stats.SamplesPerPixel == 0), $"R did not reset {before} spp");
            driver.SendKey(Key.Space);

            // Split screen: method1 on the left, method2 on the right, each the whole frame in its own accumulator.
            driver.SendKey(Key.F);
            Assert.True(driver.RunUntil(() => session.Stats.Kernel == "method1 | method2" && session.Stats.SamplesPerPixel >= 2));
            driver.SendKey(Key.Space);
            WaitIdle(driver);
            int spp = session.LeftAccumulator.SamplesPerPixel;
            Scene scene = session.Scene;
            Image method1 = FrameRenderer.Render(KernelRegistry.Create("method1", scene), scene.Camera, W, H, spp, seed: 11).ToImage();
            Image method2 = FrameRenderer.Render(KernelRegistry.Create("method2", scene), scene.Camera, W, H, spp, seed: 11).ToImage();
            var expected = new Image(W, H);
            for (int y = 0; y < H; y++)
                for (int x = 0; x < W; x++)
                {
                    Assert.Equal(method1[x, y], session.LeftAccumulator.Average(x, y));
                    Assert.Equal(method2[x, y], session.RightAccumulator.Average(x, y));
                    expected[x, y] = x < W / 2 ? method1[x, y] : method2[x, y];
                }
            (pixels, _, _) = driver.ReadFramebuffer();
            Assert.True(LargestDifference(ToneMapper.ToRgba8(expected, session.Exposure), pixels) <= 1, "split screen halves are not method1 | method2");

            // P: a PNG and a PFM named after scene, kernels and samples, complete.
            driver.SendKey(Key.P);
            Assert.True(driver.RunUntil(() => session.SavedPaths.Count == 2));
            string name = $"cornell-method1-vs-method2-{spp}spp";
            Assert.Equal([Path.Combine(folder, name + ".png"), Path.Combine(folder, name + ".pfm")], session.SavedPaths.Select(Path.GetFullPath));
            using (var png = SixLabors.ImageSharp.Image.Load<SixLabors.ImageSharp.PixelFormats.Rgba32>(session.SavedPaths[0]))
                Assert.Equal((W, H), (png.Width, png.Height));
            Assert.Equal(expected.Pixels, Pfm.Read(session.SavedPaths[1]).Pixels);
            Assert.Equal(2, Directory.GetFiles(folder).Length);

            // A resize keeps the render's size (projector mode): the picture is scaled into the window.
            driver.SendKey(Key.F);
            driver.SendKey(Key.Space);
            driver.Resize(120, 80);
            Assert.True(driver.RunUntil(() => session.Stats.SamplesPerPixel >= 1 && session.Letterbox.WindowWidth == 120));
            Assert.Equal((W, H), (session.LeftAccumulator.Width, session.Size.Height));
            (_, w, h) = driver.ReadFramebuffer();
            Assert.Equal((120, 80), (w, h));

            keyPath = driver.KeyPath;
            driver.SendKey(Key.Escape);
            Assert.False(driver.RunUntil(() => false, 2), "Esc did not close the window");
        });
        Assert.Equal(0, result);
        TestContext.Current.TestOutputHelper?.WriteLine($"keys delivered through: {keyPath}");
    }

    [Fact]
    public void Without_a_display_one_line_explains_and_the_headless_fallback_runs()
    {
        string? display = Environment.GetEnvironmentVariable("DISPLAY");
        TextWriter error = Console.Error;
        var captured = new StringWriter();
        try
        {
            Environment.SetEnvironmentVariable("DISPLAY", null);
            Console.SetError(captured);
            int calls = 0;
            int result = LiveWindow.Run(new WindowOptions("cornell", null, W, H, 1, () => ++calls + 41, "cornell-pathtracer.png"));
            Assert.Equal((42, 1), (result, calls));
        }
        finally
        {
            Console.SetError(error);
            Environment.SetEnvironmentVariable("DISPLAY", display);
        }
        string[] lines = captured.ToString().Split('\n', StringSplitOptions.RemoveEmptyEntries);
        Assert.Equal(["No display available (DISPLAY is not set); rendering headless to cornell-pathtracer.png instead"], lines);
    }
}
