using PathTracing.Rendering;
using PathTracing.Rendering.Window;
using Xunit;

namespace PathTracing.Tests.Window;

/// <summary>
/// The real window takes the job it is given: it shows the very scene the command line loaded, with the kernel it
/// picked, and loads nothing itself. Skipped when no display opens.
/// </summary>
[Trait("Category", "Window")]
[Collection(nameof(RealWindow))]
public sealed class WindowJobTests : IDisposable
{
    private readonly string folder = Directory.CreateTempSubdirectory("pathtracer-window-").FullName;

    public void Dispose() => Directory.Delete(folder, recursive: true);

    [Fact]
    public void The_window_shows_the_scene_of_its_job_without_loading_it_again()
    {
        if (DisplayProbe.Probe(out string why) != DisplayProbe.Answer.Yes) Assert.Skip($"no display: {why}");
        RenderJob job = RenderJob.Load("cornell", "method2", 160, 90, 11);
        var options = new WindowOptions(job, () => throw new InvalidOperationException("the window should have opened"), null, folder);
        int result = LiveWindow.RunForTest(options, driver =>
        {
            Assert.Same(job.Scene, driver.Session.Scene);
            Assert.Equal(("method2", (160, 90)), (driver.Session.KernelName, driver.Session.Size));
        });
        Assert.Equal(0, result);
    }
}
