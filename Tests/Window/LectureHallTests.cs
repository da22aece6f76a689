using System.Numerics;
using System.Reflection.Metadata;
using System.Text.Json;
using OpenTK.Input;
using PathTracing.Imaging;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Rendering.Window;
using PathTracing.Scenes;
using Xunit;
using static PathTracing.Tests.Window.SessionHelpers;

namespace PathTracing.Tests.Window;

/// <summary>
/// The lecture hall's features without a window: projector mode (a fixed render size scaled into the window,
/// letterboxed; the font scales; the mouse maps back), the split screen's whole-frame renders, the error
/// against the reference with its plot, and the restart after a hot reload.
/// </summary>
[Trait("Category", "Window")]
public sealed class LectureHallTests
{
    private static LiveSession Session(string scene = "cornell", string? kernel = "method2", int w = 40, int h = 24) =>
        new(SceneLibrary.Load(scene), kernel, w, h, seed: 7, outputFolder: Path.GetTempPath());

    [Fact]
    public void The_letterbox_scales_keeping_the_aspect_ratio_and_maps_the_mouse_back()
    {
        var projector = new Letterbox(640, 360, 1920, 1080);
        Assert.Equal((1920, 1080, 0, 0), (projector.PictureWidth, projector.PictureHeight, projector.Left, projector.Top));
        Assert.Equal(3, projector.FontScale);
        Assert.Equal(2, new Letterbox(640, 360, 1280, 720).FontScale);
        Assert.Equal(1, new Letterbox(640, 360, 640, 360).FontScale);
        Assert.Equal(1, new Letterbox(160, 90, 160, 90).FontScale);
        Assert.Equal((639, 359), projector.ToImage(1919, 1079));
        Assert.Equal((213, 120), projector.ToImage(641, 362));

        // A square image in a wide window: bars left and right.
        var square = new Letterbox(200, 200, 1920, 1080);
        Assert.Equal((1080, 1080, 420, 0), (square.PictureWidth, square.PictureHeight, square.Left, square.Top));
        Assert.Equal((-1, -1), square.ToImage(419, 500));
        Assert.Equal((0, 0), square.ToImage(420, 0));
        Assert.Equal((199, 199), square.ToImage(1499, 1079));
        Assert.Equal((-1, -1), square.ToImage(1500, 10));
        // A wide image in a tall window: bars above and below.
        var wide = new Letterbox(160, 90, 400, 300);
        Assert.Equal((400, 225, 0, 37), (wide.PictureWidth, wide.PictureHeight, wide.Left, wide.Top));
    }

    [Fact]
    public void The_window_shows_each_pixel_the_mouse_would_probe()
    {
        var box = new Letterbox(7, 5, 23, 11);
        var image = new byte[4 * 7 * 5];
        for (int i = 0; i < 7 * 5; i++) (image[4 * i], image[4 * i + 1], image[4 * i + 2], image[4 * i + 3]) = ((byte)i, 1, 2, 255);
        var window = new byte[4 * 23 * 11];
        box.Draw(image, window);
        for (int y = 0; y < 11; y++)
            for (int x = 0; x < 23; x++)
            {
                (int ix, int iy) = box.ToImage(x, y);
                int p = 4 * (y * 23 + x);
                if (ix < 0) Assert.Equal([0, 0, 0, 255], window[p..(p + 4)]);
                else Assert.Equal(image[(4 * (iy * 7 + ix))..(4 * (iy * 7 + ix) + 4)], window[p..(p + 4)]);
            }
    }

    [Fact]
    public void A_projector_sized_window_shows_the_same_render_enlarged_and_keeps_the_average()
    {
        using var session = Session();
        session.HandleKey(Key.O); // no overlay: the picture alone
        Steps(session, 2);
        session.Resize(120, 100);
        session.Step();
        Assert.Equal(3, session.LeftAccumulator.SamplesPerPixel); // no restart
        var frame = new DisplayFrame();
        session.Compose(frame);
        Assert.Equal((120, 100), (frame.Width, frame.Height));
        byte[] image = ToneMapper.ToRgba8(session.LeftAccumulator.ToImage(), 1);
        var box = new Letterbox(40, 24, 120, 100);
        Assert.Equal((120, 72, 14), (box.PictureWidth, box.PictureHeight, box.Top));
        for (int y = 0; y < 100; y++)
            for (int x = 0; x < 120; x++)
            {
                int p = 4 * (y * 120 + x);
                if (y < 14 || y >= 86) Assert.Equal([0, 0, 0], frame.Rgba[p..(p + 3)]);
                else
                {
                    int q = 4 * ((y - 14) / 3 * 40 + x / 3);
                    Assert.Equal(image[q..(q + 3)], frame.Rgba[p..(p + 3)]);
                }
            }
        // The I probe names the image pixel under the mouse, through the letterbox.
        session.HandleKey(Key.I);
        session.SetWindowPointer(61, 50);
        Assert.EndsWith(session.Probe(20, 12)!, session.Title());
        session.SetWindowPointer(61, 5);
        Assert.EndsWith("move the mouse over the image", session.Title());
    }

    [Fact]
    public void The_overlay_font_grows_with_the_window()
    {
        using var session = Session(w: 64, h: 36);
        Steps(session, 1);
        int Lit(int scale, int windowWidth, int windowHeight)
        {
            session.Resize(windowWidth, windowHeight);
            var frame = new DisplayFrame();
            session.Compose(frame);
            // The overlay's first line of text: white pixels in the top rows of the window.
            int white = 0;
            for (int y = 0; y < 12 * scale; y++)
                for (int x = 0; x < frame.Width; x++)
                    if (frame.Rgba[4 * (y * frame.Width + x)] == 255 && frame.Rgba[4 * (y * frame.Width + x) + 2] == 255) white++;
            return white;
        }
        int small = Lit(1, 640, 360), large = Lit(3, 1920, 1080);
        Assert.True(large > 6 * small, $"at 1920x1080 the text should be drawn 3x: {large} white pixels vs {small} at 640x360");
    }

    [Fact]
    public void F11_asks_for_fullscreen_and_back()
    {
        using var session = Session();
        Assert.False(session.Fullscreen);
        Assert.True(session.HandleKey(Key.F11));
        Assert.True(session.Fullscreen);
        session.HandleKey(Key.F11);
        Assert.False(session.Fullscreen);
    }

    [Fact]
    public void The_split_screen_gives_both_kernels_energy_over_the_same_whole_image()
    {
        using var session = Session("cornell", "method2", 48, 48);
        session.HandleKey(Key.F);
        Steps(session, 4);
        Scene scene = session.Scene;
        Accumulator method1 = FrameRenderer.Render(KernelRegistry.Create("method1", scene), scene.Camera, 48, 48, 4, seed: 7);
        Accumulator method2 = FrameRenderer.Render(KernelRegistry.Create("method2", scene), scene.Camera, 48, 48, 4, seed: 7);
        Assert.Equal(method1.MeanRadiance(), session.Stats.Energy);
        Assert.Equal(method2.MeanRadiance(), session.Stats.RightEnergy);
        Assert.Equal(method1.ToImage().Pixels, session.LeftAccumulator.ToImage().Pixels);
        Assert.Equal(method2.ToImage().Pixels, session.RightAccumulator.ToImage().Pixels);
    }

    [Fact]
    public void References_are_of_what_each_kernel_estimates()
    {
        Scene cornell = SceneLibrary.Load("cornell");
        Assert.Equal(TestData.Mitsuba("cbox-boxes.direct.pfm"), ReferenceImages.FileFor(cornell, "method1"));
        Assert.Equal(TestData.Mitsuba("cbox-boxes.direct.pfm"), ReferenceImages.FileFor(cornell, "student.method2"));
        Assert.Equal(TestData.Mitsuba("cbox-boxes.path.pfm"), ReferenceImages.FileFor(cornell, "pathtracer.nee"));
        Assert.NotNull(ReferenceImages.Find(cornell, "method2", 200, 200));
        Assert.Null(ReferenceImages.Find(cornell, "method2", 160, 90)); // only at the reference's size
        Assert.Null(ReferenceImages.FileFor(SceneLibrary.Load("lecture"), "method2"));
        Assert.Null(ReferenceImages.FileFor(SceneLibrary.Load("furnace"), "pathtracer"));

        Scene file = SceneLibrary.Load(TestData.Mitsuba("cbox-boxes.xml"));
        Assert.Equal(TestData.Mitsuba("cbox-boxes.path.pfm"), ReferenceImages.FileFor(file, "pathtracer"));
        Scene direct = SceneLibrary.Load(TestData.Mitsuba(Path.Combine("checks", "check-direct.xml")));
        Assert.Equal(TestData.Mitsuba(Path.Combine("checks", "check-direct.pfm")), ReferenceImages.FileFor(direct, "method1"));
        Assert.Null(ReferenceImages.FileFor(direct, "pathtracer")); // that file's reference is of direct light
    }

    [Fact]
    public void The_relative_error_against_the_reference_falls_and_restarts_with_the_average()
    {
        using var session = Session("cornell", "method2", 200, 200);
        Steps(session, 2);
        Image reference = TestData.Reference("cbox-boxes.direct.pfm");
        Assert.Equal(ReferenceImages.RelativeError(session.LeftAccumulator, reference), session.Stats.Error);
        Assert.Contains("error ", session.Title());
        double early = session.Stats.Error!.Value;
        Steps(session, 30);
        Assert.True(session.Stats.Error < early * 0.5, $"error {session.Stats.Error} after 32 spp, {early} after 2");
        // Points are spaced by rendering time, and a stalled first frame can take most of it: two at least.
        Assert.True(session.ErrorCurves[0].Length >= 2);
        Assert.Empty(session.ErrorCurves[1]);
        session.HandleKey(Key.R);
        session.Step();
        Assert.True(session.ErrorCurves[0].Length <= 1, "the plot restarts with the average");
        // The reference is of the scene's own camera: after a move there is no error to show, after Home again.
        session.HandleKey(Key.W);
        Steps(session, 2);
        Assert.Null(session.Stats.Error);
        Assert.Empty(session.ErrorCurves[0]);
        session.HandleKey(Key.Home);
        Steps(session, 2);
        Assert.NotNull(session.Stats.Error);
    }

    [Fact]
    public void The_error_plot_is_drawn_and_scenes_without_a_reference_show_nothing_extra()
    {
        using var lecture = Session("lecture", "method2", 64, 36);
        Steps(lecture, 2);
        Assert.Null(lecture.Stats.Error);
        Assert.DoesNotContain("error", lecture.Title());
        Assert.Empty(lecture.ErrorCurves[0]);

        using var session = Session("cornell", "method1", 200, 200);
        session.HandleKey(Key.F); // method1 | method2: two curves
        Steps(session, 12);
        Assert.NotNull(session.Stats.Error);
        Assert.NotNull(session.Stats.RightError);
        Assert.True(session.Stats.Error > session.Stats.RightError, "Method 2 leads");
        var frame = new DisplayFrame();
        session.Compose(frame);
        (int x, int y, int w, int h) = ErrorPlot.Box(0, 0, 200, 200, 1);
        int[] colours = new int[2];
        for (int py = y; py < y + h; py++)
            for (int px = x; px < x + w; px++)
                for (int c = 0; c < 2; c++)
                {
                    int p = 4 * (py * 200 + px);
                    if ((frame.Rgba[p], frame.Rgba[p + 1], frame.Rgba[p + 2]) == ErrorPlot.Colours[c]) colours[c]++;
                }
        Assert.True(colours[0] > 0 && colours[1] > 0, $"curve pixels: {colours[0]} and {colours[1]}");
    }

#if DEBUG
    [Fact]
    public void Debug_builds_of_the_renderer_allow_metadata_updates()
    {
        string config = Path.Combine(AppContext.BaseDirectory, "PathTracing.Renderer.runtimeconfig.json");
        using JsonDocument json = JsonDocument.Parse(File.ReadAllText(config));
        JsonElement properties = json.RootElement.GetProperty("runtimeOptions").GetProperty("configProperties");
        Assert.True(properties.TryGetProperty("System.Reflection.Metadata.MetadataUpdater.IsSupported", out JsonElement supported)
            && supported.GetBoolean(), config);
    }
#endif
}

/// <summary>
/// The hot reload handler restarts every live session of the process, so its test runs alone (the collection
/// that runs after all others, one test at a time).
/// </summary>
[Trait("Category", "Window")]
[Collection(nameof(RealWindow))]
public sealed class HotReloadTests
{
    [Fact]
    public void A_hot_reload_drops_the_kernels_and_restarts_the_average()
    {
        using var session = new LiveSession(SceneLibrary.Load("cornell"), "method2", 40, 24, seed: 7);
        for (int i = 0; i < 3; i++) session.Step();
        Assert.Equal(3, session.LeftAccumulator.SamplesPerPixel);
        int index = session.Kernels.ToList().FindIndex(k => k.Name == "method2");
        IKernel? before = session.CachedKernel(index);
        Assert.NotNull(before);
        var handler = typeof(LiveSession).Assembly.GetCustomAttributes(typeof(MetadataUpdateHandlerAttribute), false)
            .Cast<MetadataUpdateHandlerAttribute>().Single().HandlerType;
        handler.GetMethod("ClearCache")!.Invoke(null, [null]);
        handler.GetMethod("UpdateApplication")!.Invoke(null, [null]);
        Assert.Equal(1, session.Reloads);
        session.Step();
        Assert.Equal(1, session.LeftAccumulator.SamplesPerPixel);
        Assert.NotNull(session.CachedKernel(index));
        Assert.NotSame(before, session.CachedKernel(index));
        Assert.Contains("hot reload", string.Join(" ", session.OverlayLines()));
    }
}
