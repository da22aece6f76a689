using PathTracing.Imaging;
using PathTracing.Rendering.Cli;

namespace PathTracing.Tests.Cli;

/// <summary>
/// SIGINT (Ctrl+C), SIGTERM (<c>timeout</c>, Docker, CI) and SIGHUP (a closing terminal) on the real
/// program: during the render they save what was rendered, during the write they let it finish, each
/// exits 128 + the signal's number, and a second one ends the process at once; no temporary file stays.
/// The write is held open by the <c>PATHTRACER_TEST_PAUSE_WRITE_MS</c> hook (Renderer/Cli/TestHooks.cs).
/// </summary>
public sealed class SignalTests
{
    private static readonly TimeSpan Patience = TimeSpan.FromSeconds(60);

    public static TheoryData<string, int> Signals => new()
    {
        { "INT", ExitCodes.Interrupted },
        { "TERM", ExitCodes.Terminated },
        { "HUP", ExitCodes.HangUp },
    };

    [Theory]
    [MemberData(nameof(Signals))]
    public void A_signal_during_the_render_saves_what_was_rendered_and_exits_with_its_code(string signal, int expected)
    {
        SkipUnlessUnix();
        using var folder = new TemporaryFolder();
        using var program = new RendererProcess(["render", "--scene", "furnace", "--size", "64x48", "--time", "60s", "--out", folder.File("r.pfm")]);
        Assert.True(program.WaitForError("10%", Patience), program.ToString());

        program.Signal(signal);

        Assert.True(program.WaitForExit(Patience) == expected, program.ToString());
        AssertWholePfm(folder.File("r.pfm"), 64, 48);
        Assert.Equal(["r.pfm"], folder.Entries());
    }

    [Theory]
    [MemberData(nameof(Signals))]
    public void A_signal_during_the_write_lets_it_finish_and_leaves_no_temporary_file(string signal, int expected)
    {
        SkipUnlessUnix();
        using var folder = new TemporaryFolder();
        using var program = new RendererProcess(["render", "--scene", "furnace", "--size", "512x256", "--spp", "1", "--out", folder.File("w.pfm")],
            new Dictionary<string, string> { [TestHooks.PauseWriteVariable] = "1500" });
        Assert.True(program.WaitForError("test hook: pausing the write", Patience), program.ToString());
        Assert.Contains(folder.Entries(), name => name.StartsWith(".w.pfm.", StringComparison.Ordinal) && name.EndsWith(".tmp", StringComparison.Ordinal));

        program.Signal(signal);

        Assert.True(program.WaitForExit(Patience) == expected, program.ToString());
        AssertWholePfm(folder.File("w.pfm"), 512, 256);
        Assert.Equal(["w.pfm"], folder.Entries());
    }

    [Theory]
    [MemberData(nameof(Signals))]
    public void A_second_signal_during_the_write_ends_at_once_and_deletes_the_temporary_file(string signal, int expected)
    {
        SkipUnlessUnix();
        using var folder = new TemporaryFolder();
        using var program = new RendererProcess(["render", "--scene", "furnace", "--size", "512x256", "--spp", "1", "--out", folder.File("w.pfm")],
            new Dictionary<string, string> { [TestHooks.PauseWriteVariable] = "120000" });
        Assert.True(program.WaitForError("test hook: pausing the write", Patience), program.ToString());
        program.Signal(signal);
        Assert.True(program.WaitForError("stopping after this frame", Patience), program.ToString());

        program.Signal(signal);

        Assert.True(program.WaitForExit(TimeSpan.FromSeconds(20)) == expected, program.ToString());
        Assert.Empty(folder.Entries());
    }

    [Fact]
    public void An_image_larger_than_the_memory_is_refused_before_rendering_with_exit_2()
    {
        using var folder = new TemporaryFolder();
        // 512 MB for the runtime: 4096x4096 needs about 1.1 GB (the accumulator alone 0.8 GB).
        using var program = new RendererProcess(["render", "--scene", "furnace", "--size", "4096x4096", "--spp", "1", "--out", folder.File("big.pfm")],
            new Dictionary<string, string> { ["DOTNET_GCHeapHardLimit"] = "0x20000000" });
        Assert.True(program.WaitForExit(Patience) == ExitCodes.Usage, program.ToString());
        Assert.Contains("--size 4096x4096", program.Error);
        Assert.Contains("GB", program.Error);
        Assert.DoesNotContain("%", program.Error.Replace("% of", "", StringComparison.Ordinal));
        Assert.Empty(folder.Entries());
    }

    [Fact]
    public void The_window_refuses_an_image_larger_than_the_memory_before_opening_with_exit_2()
    {
        // Without a display the headless fallback refuses it as render does; this is the window's own check.
        if (PathTracing.Rendering.Window.DisplayProbe.Probe(out string why) != PathTracing.Rendering.Window.DisplayProbe.Answer.Yes)
            Assert.Skip($"no display: {why}");
        using var folder = new TemporaryFolder();
        using var program = new RendererProcess(["window", "--scene", "furnace", "--size", "4096x4096"],
            new Dictionary<string, string> { ["DOTNET_GCHeapHardLimit"] = "0x20000000" }, folder.Path);
        Assert.True(program.WaitForExit(Patience) == ExitCodes.Usage, program.ToString());
        Assert.Contains("--size 4096x4096", program.Error);
        Assert.Empty(folder.Entries());
    }

    [Fact]
    public void A_scene_files_film_larger_than_the_memory_is_refused_with_exit_3_naming_the_file()
    {
        using var folder = new TemporaryFolder();
        string scene = folder.File("huge.xml");
        File.WriteAllText(scene, """
            <scene version="3.0.0">
              <sensor type="perspective">
                <float name="fov" value="40"/>
                <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
                <film type="hdrfilm"><integer name="width" value="4096"/><integer name="height" value="4096"/></film>
              </sensor>
              <shape type="sphere"><bsdf type="diffuse"/></shape>
              <emitter type="constant"><rgb name="radiance" value="1, 1, 1"/></emitter>
            </scene>
            """);
        using var program = new RendererProcess(["render", "--scene", scene, "--spp", "1", "--out", folder.File("big.pfm")],
            new Dictionary<string, string> { ["DOTNET_GCHeapHardLimit"] = "0x20000000" });
        Assert.True(program.WaitForExit(Patience) == ExitCodes.Scene, program.ToString());
        Assert.Contains("huge.xml", program.Error);
        Assert.Contains("4096x4096", program.Error);
        Assert.Equal(["huge.xml"], folder.Entries());
    }

    private static void AssertWholePfm(string path, int width, int height)
    {
        Image image = Pfm.Read(path);
        Assert.Equal((width, height), (image.Width, image.Height));
        long header = $"PF\n{width} {height}\n-1.0\n".Length;
        Assert.Equal(header + 12L * width * height, new FileInfo(path).Length);
        Assert.True(image.MeanLuminance() > 0);
    }

    private static void SkipUnlessUnix()
    {
        if (OperatingSystem.IsWindows()) Assert.Skip("POSIX signals sent with kill(1): Linux and macOS only");
    }
}
