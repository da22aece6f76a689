using PathTracing.Imaging;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Scenes;
using Xunit;

namespace PathTracing.Tests.Cli;

public sealed partial class RenderCommandTests
{
    /// <summary>
    /// <c>--shutter OPEN,CLOSE</c> replaces the scene's shutter, and one time T closes it at that instant: on <c>motion</c>
    /// <c>--shutter 0</c> is the still picture at time 0, the same bytes as the frame renderer's with <see cref="Shutter.Instant"/>;
    /// a shutter that closes before it opens, or is no time, is a usage error naming the option.
    /// </summary>
    [Fact]
    public void Shutter_sets_when_the_shutter_is_open_and_one_time_closes_it()
    {
        using var folder = new TemporaryFolder();
        string[] common = ["render", "--scene", "motion", "--kernel", "method2", "--spp", "2", "--size", "16x16"];
        Assert.Equal(0, CliRun.Of([.. common, "--shutter", "0", "--out", folder.File("still.pfm")]).ExitCode);
        Assert.Equal(0, CliRun.Of([.. common, "--shutter", "0,1", "--out", folder.File("blurred.pfm")]).ExitCode);
        Scene scene = SceneLibrary.Load("motion");
        Camera still = scene.Camera.WithShutter(Shutter.Instant(0));
        Image expected = FrameRenderer.Render(KernelRegistry.Create("method2", scene), still, 16, 16, 2, seed: 1).ToImage();
        Assert.Equal(expected.Pixels, Pfm.Read(folder.File("still.pfm")).Pixels);
        Assert.NotEqual(expected.Pixels, Pfm.Read(folder.File("blurred.pfm")).Pixels);
        foreach (string bad in new[] { "1,0", "soon", "0,1,2" })
        {
            CliRun run = CliRun.Of([.. common, "--shutter", bad, "--out", folder.File("bad.png")]);
            Assert.Equal(2, run.ExitCode);
            Assert.Contains("--shutter", run.Error);
        }
    }
}
