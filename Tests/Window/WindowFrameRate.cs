using System.Diagnostics;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Rendering.Window;
using PathTracing.Scenes;
using Xunit;

namespace PathTracing.Tests.Window;

/// <summary>
/// Measures, and only prints, frames per second on the lecture scene at 640x360 with one sample per pixel
/// per frame: FrameRenderer alone on two threads, and what the live window shows (render, tone map,
/// upload, draw). Besides wall-clock rates it prints rates per two cores of CPU time, since a shared
/// machine rarely gives the process both cores. Runs only when asked:
/// <c>PATHTRACER_WINDOW_FPS=1 .ci/with-display dotnet test Tests -c Release --filter FullyQualifiedName~WindowFrameRate</c>.
/// </summary>
[Trait("Category", "Window")]
[Collection(nameof(RealWindow))]
public sealed class WindowFrameRate
{
    [Theory]
    [InlineData("method2")]
    [InlineData("pathtracer")]
    public void Frames_per_second_at_640x360(string kernelName)
    {
        if (Environment.GetEnvironmentVariable("PATHTRACER_WINDOW_FPS") != "1") Assert.Skip("set PATHTRACER_WINDOW_FPS=1 to measure frame rates");
        ITestOutputHelper? output = TestContext.Current.TestOutputHelper;
        Scene scene = SceneLibrary.Load("lecture");
        IKernel kernel = KernelRegistry.Create(kernelName, scene);
        var accumulator = new Accumulator(640, 360);
        var settings = new RenderSettings { MaxThreads = 2 };
        FrameRenderer.RenderFrame(kernel, scene.Camera, accumulator, settings, TestContext.Current.CancellationToken);
        (double frames, double wall, double cpu) = Measure(8, () => FrameRenderer.RenderFrame(kernel, scene.Camera, accumulator, settings, TestContext.Current.CancellationToken));
        output?.WriteLine($"FrameRenderer {kernelName}: {frames / wall:F1} fps wall, {2 * frames / cpu:F1} fps per 2 cores of CPU time");
        if (DisplayProbe.Probe(out string why) != DisplayProbe.Answer.Yes)
        {
            output?.WriteLine($"window not measured: {why}");
            return;
        }
        LiveWindow.RunForTest(new WindowOptions("lecture", kernelName, 640, 360, 1, () => 1), driver =>
        {
            Assert.True(driver.RunUntil(() => driver.Session.Stats.SamplesPerPixel >= 2, 300));
            long first = driver.Session.PublishedSerial;
            (_, wall, cpu) = Measure(8, () => driver.RunFor(8));
            frames = driver.Session.PublishedSerial - first;
            output?.WriteLine($"live window {kernelName}: {frames / wall:F1} fps wall, {2 * frames / cpu:F1} fps per 2 cores of CPU time");
        });
    }

    /// <summary>
    /// The lecture hall's cases at a 640x360 render: the split screen (two kernels a frame, method1 | method2), and
    /// projector mode, a 1920x1080 window showing the 640x360 render scaled 3x (the X screen should be that large).
    /// </summary>
    [Theory]
    [InlineData("split", "method2", 640, 360)]
    [InlineData("projector", "method2", 1920, 1080)]
    [InlineData("projector", "pathtracer", 1920, 1080)]
    [InlineData("projector split", "method2", 1920, 1080)]
    public void Frames_per_second_in_the_lecture_hall(string mode, string kernelName, int windowWidth, int windowHeight)
    {
        if (Environment.GetEnvironmentVariable("PATHTRACER_WINDOW_FPS") != "1") Assert.Skip("set PATHTRACER_WINDOW_FPS=1 to measure frame rates");
        if (DisplayProbe.Probe(out string why) != DisplayProbe.Answer.Yes) Assert.Skip($"no display: {why}");
        ITestOutputHelper? output = TestContext.Current.TestOutputHelper;
        LiveWindow.RunForTest(new WindowOptions("lecture", kernelName, 640, 360, 1, () => 1), driver =>
        {
            if (windowWidth != 640) driver.Resize(windowWidth, windowHeight);
            if (mode.Contains("split", StringComparison.Ordinal)) driver.SendKey(OpenTK.Input.Key.F);
            Assert.True(driver.RunUntil(() => driver.Session.Stats.SamplesPerPixel >= 2, 300));
            long first = driver.Session.PublishedSerial;
            (_, double wall, double cpu) = Measure(8, () => driver.RunFor(8));
            double frames = driver.Session.PublishedSerial - first;
            output?.WriteLine($"live window {mode} {driver.Session.Stats.Kernel} (window {driver.ClientWidth}x{driver.ClientHeight}, render 640x360): " +
                $"{frames / wall:F1} fps wall, {2 * frames / cpu:F1} fps per 2 cores of CPU time");
        });
    }

    private static (double Count, double WallSeconds, double CpuSeconds) Measure(double seconds, Action step)
    {
        var clock = Stopwatch.StartNew();
        TimeSpan cpu = Process.GetCurrentProcess().TotalProcessorTime;
        int count = 0;
        do
        {
            step();
            count++;
        }
        while (clock.Elapsed.TotalSeconds < seconds);
        return (count, clock.Elapsed.TotalSeconds, (Process.GetCurrentProcess().TotalProcessorTime - cpu).TotalSeconds);
    }
}
