using Xunit;
using System.Text.RegularExpressions;
using PathTracing.Imaging;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Rendering.Cli;
using PathTracing.Scenes;
using SixLabors.ImageSharp.PixelFormats;

namespace PathTracing.Tests.Cli;

/// <summary><c>render</c> end to end, in-process, on small images so the whole class runs in seconds.</summary>
public sealed partial class RenderCommandTests
{
    [Fact]
    public void A_png_render_is_a_png_of_the_requested_size_and_the_summary_says_what_was_done()
    {
        using var folder = new TemporaryFolder();
        string path = folder.File("cornell.png");
        CliRun run = CliRun.Of("render", "--scene", "cornell", "--kernel", "method2", "--spp", "4", "--size", "32x24", "--seed", "1", "--out", path);

        Assert.True(run.ExitCode == 0, run.ToString());
        using var png = SixLabors.ImageSharp.Image.Load<Rgba32>(path);
        Assert.Equal(32, png.Width);
        Assert.Equal(24, png.Height);
        Assert.Equal(["cornell.png"], folder.Entries());
        string summary = Assert.Single(run.Out.Split('\n', StringSplitOptions.RemoveEmptyEntries));
        foreach (string part in new[] { "cornell", "method2", "32x24", "4 spp", " s ", "Mrays/s", "energy", path })
            Assert.Contains(part, summary);
    }

    [Fact]
    public void Exposure_brightens_the_png_but_not_the_pfm()
    {
        using var folder = new TemporaryFolder();
        string[] common = ["render", "--scene", "cornell", "--kernel", "method2", "--spp", "2", "--size", "16x16"];
        Assert.Equal(0, CliRun.Of([.. common, "--out", folder.File("1.png")]).ExitCode);
        Assert.Equal(0, CliRun.Of([.. common, "--exposure", "4", "--out", folder.File("4.png")]).ExitCode);
        Assert.Equal(0, CliRun.Of([.. common, "--out", folder.File("1.pfm")]).ExitCode);
        Assert.Equal(0, CliRun.Of([.. common, "--exposure", "4", "--out", folder.File("4.pfm")]).ExitCode);
        Assert.True(MeanGreen(folder.File("4.png")) > MeanGreen(folder.File("1.png")) + 10);
        Assert.Equal(File.ReadAllBytes(folder.File("1.pfm")), File.ReadAllBytes(folder.File("4.pfm")));
    }

    /// <summary>
    /// --aperture and --focus-distance give the scene's camera a lens: 0 is the pinhole, the same bytes as without; a lens
    /// blurs what the focus leaves out, so the picture changes; a focus for a pinhole is said to do nothing.
    /// </summary>
    [Fact]
    public void Aperture_and_focus_distance_give_the_camera_a_lens_and_zero_is_the_pinhole()
    {
        using var folder = new TemporaryFolder();
        string[] common = ["render", "--scene", "cornell", "--kernel", "method2", "--spp", "2", "--size", "16x16"];
        Assert.Equal(0, CliRun.Of([.. common, "--out", folder.File("pinhole.pfm")]).ExitCode);
        Assert.Equal(0, CliRun.Of([.. common, "--aperture", "0", "--out", folder.File("zero.pfm")]).ExitCode);
        CliRun lens = CliRun.Of([.. common, "--aperture", "0.2", "--focus-distance", "2.5", "--out", folder.File("lens.pfm")]);
        Assert.True(lens.ExitCode == 0, lens.ToString());
        Assert.Equal(File.ReadAllBytes(folder.File("pinhole.pfm")), File.ReadAllBytes(folder.File("zero.pfm")));
        Assert.NotEqual(File.ReadAllBytes(folder.File("pinhole.pfm")), File.ReadAllBytes(folder.File("lens.pfm")));
        CliRun focusOnly = CliRun.Of([.. common, "--focus-distance", "2.5", "--out", folder.File("focus.pfm")]);
        Assert.Equal(0, focusOnly.ExitCode);
        Assert.Contains("--focus-distance does nothing through a pinhole", focusOnly.Error);
        Assert.Equal(File.ReadAllBytes(folder.File("pinhole.pfm")), File.ReadAllBytes(folder.File("focus.pfm")));
    }

    /// <summary>
    /// A scene file's perspective sensor keeps no distance to a target (its focus is 1, whatever the scene's scale), so a lens
    /// given by --aperture alone focuses on what the middle of the picture shows; a --focus-distance given wins.
    /// </summary>
    [Fact]
    public void An_aperture_alone_on_a_pinhole_focuses_on_the_middle_of_the_picture()
    {
        Scene scene = PathTracing.Tests.Scenes.SceneFiles.Load(Path.Combine("checks", "check-direct.xml")).Prepare();
        Assert.Equal(1f, scene.Camera.FocusDistance);
        float centre = Autofocus.AtCentre(scene, scene.Camera)!.Value;
        Assert.InRange(centre, 1.5f, 1000);
        SceneSetup.SetLens(scene, 0.1f, null, TextWriter.Null);
        Assert.Equal((0.1f, centre), (scene.Camera.ApertureRadius, scene.Camera.FocusDistance));
        SceneSetup.SetLens(scene, 0.2f, 7, TextWriter.Null);
        Assert.Equal((0.2f, 7f), (scene.Camera.ApertureRadius, scene.Camera.FocusDistance));
        // a lens already open keeps its focus when only its radius changes
        SceneSetup.SetLens(scene, 0.3f, null, TextWriter.Null);
        Assert.Equal(7f, scene.Camera.FocusDistance);
    }

    private static double MeanGreen(string png)
    {
        using var image = SixLabors.ImageSharp.Image.Load<Rgba32>(png);
        double total = 0;
        for (int y = 0; y < image.Height; y++)
            for (int x = 0; x < image.Width; x++)
                total += image[x, y].G;
        return total / (image.Width * image.Height);
    }

    [Fact]
    public void A_pfm_render_round_trips_to_the_accumulators_average()
    {
        using var folder = new TemporaryFolder();
        string path = folder.File("cornell.pfm");
        CliRun run = CliRun.Of("render", "--scene", "cornell", "--kernel", "method2", "--spp", "3", "--size", "20x16", "--seed", "7", "--out", path);
        Assert.True(run.ExitCode == 0, run.ToString());

        Scene scene = SceneLibrary.Load("cornell");
        Accumulator expected = FrameRenderer.Render(KernelRegistry.Create("method2", scene), scene.Camera, 20, 16, 3, seed: 7);
        Image written = Pfm.Read(path);
        Assert.Equal(20, written.Width);
        Assert.Equal(16, written.Height);
        Assert.Equal(expected.ToImage().Pixels, written.Pixels);
    }

    [Fact]
    public void One_thread_and_two_threads_write_the_same_bytes()
    {
        using var folder = new TemporaryFolder();
        string one = folder.File("one.pfm"), two = folder.File("two.pfm");
        string[] common = ["render", "--scene", "cornell", "--kernel", "pathtracer", "--spp", "2", "--spf", "2", "--size", "24x24", "--seed", "3"];
        Assert.Equal(0, CliRun.Of([.. common, "--threads", "1", "--out", one]).ExitCode);
        Assert.Equal(0, CliRun.Of([.. common, "--threads", "2", "--out", two]).ExitCode);
        Assert.Equal(File.ReadAllBytes(one), File.ReadAllBytes(two));
    }

    [Fact]
    public void A_timed_render_renders_at_least_one_frame()
    {
        using var folder = new TemporaryFolder();
        string path = folder.File("timed.pfm");
        CliRun run = CliRun.Of("render", "--scene", "furnace", "--time", "100ms", "--size", "16x16", "--out", path);
        Assert.True(run.ExitCode == 0, run.ToString());
        Assert.True(SamplesPerPixel(run.Out) >= 1, run.Out);
        Assert.True(Pfm.Read(path).MeanLuminance() > 0);
    }

    [Fact]
    public void Samples_per_frame_add_up_to_exactly_the_samples_asked_for()
    {
        using var folder = new TemporaryFolder();
        CliRun run = CliRun.Of("render", "--scene", "furnace", "--spp", "5", "--spf", "2", "--size", "8x8", "--out", folder.File("f.pfm"));
        Assert.True(run.ExitCode == 0, run.ToString());
        Assert.Equal(5, SamplesPerPixel(run.Out));
    }

    [Fact]
    public void Without_size_and_spp_the_scene_defaults_are_used()
    {
        using var folder = new TemporaryFolder();
        string path = folder.File("furnace.pfm");
        CliRun run = CliRun.Of("render", "--scene", "furnace", "--out", path);
        Assert.True(run.ExitCode == 0, run.ToString());
        Scene scene = SceneLibrary.Load("furnace");
        Image written = Pfm.Read(path);
        Assert.Equal((scene.DefaultWidth, scene.DefaultHeight), (written.Width, written.Height));
        Assert.Equal(scene.DefaultSamplesPerPixel, SamplesPerPixel(run.Out));
    }

    [Fact]
    public void Ctrl_c_stops_after_the_current_frame_and_still_writes_the_image()
    {
        using var folder = new TemporaryFolder();
        string path = folder.File("stopped.pfm");
        using var cancel = new CancellationTokenSource();
        cancel.Cancel();
        var output = new StringWriter();
        var error = new StringWriter();
        int code = global::PathTracing.Rendering.Cli.Cli.Run(
            ["render", "--scene", "furnace", "--spp", "100", "--size", "8x8", "--out", path],
            new CliContext(output, error, Interactive: false, cancel.Token));

        Assert.Equal(ExitCodes.Interrupted, code);
        Assert.Contains("interrupted", error.ToString());
        Assert.Equal(1, SamplesPerPixel(output.ToString()));
        Assert.True(Pfm.Read(path).MeanLuminance() > 0);
    }

    private static int SamplesPerPixel(string summary) => int.Parse(SppPattern().Match(summary).Groups[1].Value);

    [GeneratedRegex(@"(\d+) spp")]
    private static partial Regex SppPattern();
}
