using System.Numerics;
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
/// A lecturer's findings, without a window: a kernel that throws, readable help, the noise view's legend
/// and "no estimate", keys on any keyboard layout, and the camera (Home, mouse drag, the first frame).
/// </summary>
[Trait("Category", "Window")]
public sealed class LecturerFeedbackTests : IDisposable
{
    private const int W = 40, H = 24;
    private readonly string folder = Directory.CreateTempSubdirectory("pathtracer-window-").FullName;

    public void Dispose() => Directory.Delete(folder, recursive: true);

    /// <summary>A session whose number keys reach the students' kernels too, as the program registers them.</summary>
    private LiveSession Session(string scene = "cornell", string? kernel = "method2", int w = W, int h = H)
    {
        KernelRegistry.AddAssembly(typeof(PathTracing.Assignments.AssignmentsAssembly).Assembly);
        return new(SceneLibrary.Load(scene), kernel, w, h, seed: 7, outputFolder: folder);
    }

    private static Key NumberKey(int index) => index == 9 ? Key.Number0 : Key.Number1 + index;

    private static int StudentKernel(LiveSession session)
    {
        int index = session.Kernels.ToList().FindIndex(k => k.Name == "student.method1");
        Assert.InRange(index, 0, 9);
        return index;
    }

    // 1. A kernel that throws does not wedge the window.

    [Fact]
    public void A_kernel_that_throws_says_so_and_the_next_kernel_renders_at_once()
    {
        using var session = Session();
        int student = StudentKernel(session);
        session.Step();
        Assert.True(session.HandleKey(NumberKey(student)));
        Assert.True(session.Step()); // the kernel throws inside: the step survives it
        string failure = Assert.IsType<string>(session.Failure);
        Assert.Contains("student.method1", failure);
        Assert.Contains("not written yet", failure); // the exception's own message
        Assert.Contains(failure, session.OverlayLines());
        Assert.False(session.Paused);
        Assert.False(session.Step()); // nothing to do until the settings change: no busy retrying
        Assert.True(session.IsIdle);
        Assert.All(Shown(session).Where((_, i) => i % 4 != 3), b => Assert.Equal(0, b)); // black, not the last kernel's picture

        Assert.True(session.HandleKey(Key.Number2));
        Assert.Null(session.Failure);
        Assert.DoesNotContain(session.OverlayLines(), line => line.Contains("failed")); // at once, before the next frame
        Steps(session, 2);
        Assert.DoesNotContain(session.OverlayLines(), line => line.Contains("student.method1"));
        Assert.Equal(2, session.LeftAccumulator.SamplesPerPixel);
        Scene scene = session.Scene;
        Accumulator expected = FrameRenderer.Render(KernelRegistry.Create("method2", scene), scene.Camera, W, H, 2, seed: 7);
        Assert.Equal(expected.ToImage().Pixels, session.LeftAccumulator.ToImage().Pixels);
    }

    [Fact]
    public void The_worker_thread_survives_a_throwing_kernel_and_renders_on_after_a_switch()
    {
        using var session = Session(w: 16, h: 12);
        int student = StudentKernel(session);
        session.Start();
        session.HandleKey(NumberKey(student));
        var clock = System.Diagnostics.Stopwatch.StartNew();
        while ((session.Failure is null || !session.IsIdle) && clock.Elapsed.TotalSeconds < 30) Thread.Sleep(5);
        Assert.NotNull(session.Failure);
        Assert.False(session.Stats.Paused);
        session.HandleKey(Key.Number1);
        while (!(session.Stats.Kernel == "method1" && session.Stats.SamplesPerPixel >= 2) && clock.Elapsed.TotalSeconds < 60) Thread.Sleep(5);
        Assert.Equal(("method1", false), (session.Stats.Kernel, session.Stats.Paused));
        Assert.True(session.Stats.SamplesPerPixel >= 2, "rendering did not go on after another kernel was picked");
        Assert.Null(session.Failure);
    }

    [Fact]
    public void A_throwing_kernel_in_the_split_screen_is_named_and_picking_another_goes_on()
    {
        using var session = Session();
        int student = StudentKernel(session);
        session.HandleKey(Key.F);
        session.HandleKey(NumberKey(student), shift: true);
        session.Step();
        Assert.Contains("student.method1", session.Failure);
        session.HandleKey(Key.Number2, shift: true);
        session.Step();
        Assert.Null(session.Failure);
        Assert.Equal(1, session.RightAccumulator.SamplesPerPixel);
    }

    // 2. Readable help: one key a line, a glyph for every character shown.

    [Fact]
    public void The_help_overlay_takes_one_line_per_key()
    {
        foreach ((int w, int h) in new[] { (640, 360), (160, 90) })
        {
            using var session = Session(w: w, h: h);
            session.Step();
            session.HandleKey(Key.H);
            List<string> lines = session.OverlayLayout(w, 1);
            foreach ((string keys, string action) in KeyHelp.Keys)
            {
                int first = lines.FindIndex(line => line.StartsWith($"{keys}: ", StringComparison.Ordinal));
                Assert.True(first >= 0, $"no line starts with the help for {keys} at width {w}");
                // what follows on the line, or on its indented continuation lines, is this key's action alone
                string text = lines[first];
                for (int i = first + 1; i < lines.Count && lines[i].StartsWith("    ", StringComparison.Ordinal); i++) text += " " + lines[i].Trim();
                Assert.Equal($"{keys}: {action}", text);
            }
            Assert.All(lines, line => Assert.True(BitmapFont.Measure(line.Trim(), 1) <= w - 6 || !line.Trim().Contains(' '), $"too wide: {line}"));
        }
        Assert.Equal(KeyHelp.Keys.Count, KeyHelp.Lines().Count());
    }

    [Fact]
    public void Every_character_of_every_overlay_and_help_text_has_a_glyph()
    {
        var texts = new List<string>();
        texts.AddRange(KeyHelp.Lines());
        texts.AddRange(KeyHelp.Keys.Select(k => $"{k.Keys}: {k.Action}"));
        // Readouts with representative values: single, split, paused, large and small numbers.
        texts.AddRange(new FrameStats("lecture", "pathtracer.iterative", 12345, 16, 1234.56, 0.5, 123.45, 0.12345, null, 1.414f, true).Items());
        texts.AddRange(new FrameStats("cornell", "method1 | method2", 0, 1, 0, 0, 0, 0, 1e-5, 1f / 65536, false).Items());
        texts.AddRange(NoiseHeatMap.Caption(1), NoiseHeatMap.Caption(0.001f));
        (string low, string high, string marker) = NoiseHeatMap.Labels(2);
        texts.AddRange([low, high, marker]);

        foreach (string scene in new[] { "cornell", "lecture", "furnace" })
        {
            using var session = Session(scene: scene);
            session.Step();
            session.HandleKey(Key.H);
            session.HandleKey(Key.I);
            session.HandleKey(Key.V);
            session.Step();
            // the probe over the whole image: every object's and material's name, and the misses
            for (int y = -1; y <= H; y += 2)
                for (int x = -1; x <= W; x += 3)
                {
                    session.SetPointer(x, y);
                    texts.AddRange(session.OverlayLines());
                    texts.Add(session.Title());
                }
            session.HandleKey(Key.F); // split screen, labelled at the bottom
            session.Step();
            texts.AddRange(session.Stats.Kernel.Split(" | "));
            session.HandleKey(Key.Space);
            session.HandleKey(Key.P); // the "saved ..." note
            session.Step();
            texts.AddRange(session.OverlayLines());
            // every kernel's readouts, and every student kernel's failure message
            session.HandleKey(Key.F);
            session.HandleKey(Key.Space);
            for (int i = 0; i < Math.Min(10, session.Kernels.Count); i++)
            {
                session.HandleKey(NumberKey(i));
                session.Step();
                texts.AddRange(session.OverlayLines());
            }
            Assert.Contains(texts, t => t.StartsWith("kernel student.", StringComparison.Ordinal));
        }
        using (var failing = new LiveSession(SceneLibrary.Load("furnace"), "method2", W, H, 1, Path.Combine(folder, "missing")))
        {
            failing.HandleKey(Key.P); // the "could not save ..." note
            failing.Step();
            texts.AddRange(failing.OverlayLines());
            Assert.Contains(texts, t => t.StartsWith("could not save", StringComparison.Ordinal));
        }
        Assert.Contains(texts, t => t.Contains("objIdx -1"));
        Assert.Contains(texts, t => t.Contains("material "));

        var missing = texts.SelectMany(t => t).Where(c => !BitmapFont.HasGlyph(c)).Distinct().ToList();
        Assert.True(missing.Count == 0, $"no glyph for: {string.Join(" ", missing.Select(c => $"'{c}' (U+{(int)c:X4})"))}");
        // and file names, paths and exception messages can hold any printable ASCII character
        Assert.All(Enumerable.Range(32, 95).Select(c => (char)c), c => Assert.True(BitmapFont.HasGlyph(c), $"no glyph for '{c}'"));
    }

    // 3. The noise view says what it is and marks pixels without an estimate.

    [Fact]
    public void The_noise_view_marks_pixels_without_an_estimate_and_draws_its_legend()
    {
        const int w = 160, h = 90;
        using var session = Session(scene: "lecture", kernel: "method2", w: w, h: h);
        session.HandleKey(Key.Space); // paused before the first frame: no samples at all
        session.HandleKey(Key.V);
        session.Step();
        byte[] none = Shown(session);
        for (int i = 0; i < none.Length; i += 4) Assert.Equal(NoiseHeatMap.NoEstimate, (none[i], none[i + 1], none[i + 2]));

        session.HandleKey(Key.Space);
        session.Step(); // one sample: the pixels that found light have no estimate yet; the others found nothing
        byte[] one = Shown(session);
        Accumulator accumulator = session.LeftAccumulator;
        Assert.Equal(1, accumulator.SamplesPerPixel);
        int marked = 0, dark = 0;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
            {
                int i = 4 * (y * w + x);
                bool lit = accumulator.Average(x, y) != Vector3.Zero;
                Assert.Equal(lit ? NoiseHeatMap.NoEstimate : ((byte)0, (byte)0, (byte)0), (one[i], one[i + 1], one[i + 2]));
                if (lit) marked++;
                else dark++;
            }
        Assert.True(marked > 0 && dark > 0, $"{marked} lit and {dark} unlit pixels: the scene should have both");

        Steps(session, 2); // three samples: every pixel has a standard error, none is marked
        byte[] three = Shown(session);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
            {
                int i = 4 * (y * w + x);
                float standardError = RTTools.Luminance(Vector3.SquareRoot(session.LeftAccumulator.VarianceOfMean(x, y)));
                Vector3 heat = ToneMapper.Heat(LiveSession.NoiseViewScale * standardError);
                Assert.Equal(((byte)(heat.X * 255 + 0.5f), (byte)(heat.Y * 255 + 0.5f), (byte)(heat.Z * 255 + 0.5f)), (three[i], three[i + 1], three[i + 2]));
            }

        // The overlay says it is the noise view, with the scale's end values and the marker's meaning.
        session.HandleKey(Key.O);
        string caption = Assert.Single(session.OverlayLines(), line => line.StartsWith("noise view", StringComparison.Ordinal));
        Assert.Contains("0 .. white 0.25", caption);
        Assert.Contains($"{NoiseHeatMap.NoEstimateName}: no estimate", caption);
        var frame = new DisplayFrame();
        session.Compose(frame);
        ((int bx, int by), (int mx, int my), int barWidth) = NoiseHeatMap.Layout(h, 1);
        (byte, byte, byte) At(int x, int y) => (frame.Rgba[4 * (y * w + x)], frame.Rgba[4 * (y * w + x) + 1], frame.Rgba[4 * (y * w + x) + 2]);
        Assert.Equal(((byte)0, (byte)0, (byte)0), At(bx, by + 2));
        Assert.Equal(((byte)255, (byte)255, (byte)255), At(bx + barWidth - 1, by + 2));
        Assert.Equal(255, At(bx + barWidth / 2, by + 2).Item1); // red in the middle
        Assert.Equal(NoiseHeatMap.NoEstimate, At(mx + 2, my + 2));

        // With exposure up the same colours mean a smaller standard error, and the legend says so.
        session.HandleKey(Key.KeypadPlus);
        session.HandleKey(Key.KeypadPlus);
        session.Step();
        Assert.Contains("white 0.125", Assert.Single(session.OverlayLines(), line => line.StartsWith("noise view", StringComparison.Ordinal)));
        session.HandleKey(Key.V);
        session.Step();
        Assert.DoesNotContain(session.OverlayLines(), line => line.StartsWith("noise view", StringComparison.Ordinal));
    }

    // 4. Keys on any keyboard layout: the character typed decides for + - [ ], and no key acts twice.

    [Fact]
    public void The_typed_character_decides_exposure_and_samples_and_no_key_acts_twice()
    {
        using var session = Session();
        var router = new KeyRouter(session);
        float step = LiveSession.ExposureStep;

        // German layout: + is the key right of P (OpenTK's BracketRight), - the key left of right Shift (Slash).
        router.KeyDown(Key.BracketRight, false);
        router.KeyPress('+');
        Assert.Equal((step, 1), (session.Exposure, session.SamplesPerFrame));
        router.KeyDown(Key.Slash, false);
        router.KeyPress('-');
        Assert.Equal(1f, session.Exposure, 5);
        // German AltGr+8 and AltGr+9 type [ and ]: the 8 and 9 do not pick kernels.
        router.KeyDown(Key.Number9, false, altOrControl: true);
        router.KeyPress(']');
        router.KeyDown(Key.Number9, false, altOrControl: true);
        router.KeyPress(']');
        router.KeyDown(Key.Number8, false, altOrControl: true);
        router.KeyPress('[');
        Assert.Equal((2, "method2"), (session.SamplesPerFrame, session.KernelName));

        // US layout: the =/+ key, with or without Shift, and the bracket keys, once each.
        router.KeyDown(Key.Plus, false);
        router.KeyPress('=');
        Assert.Equal(step, session.Exposure, 5);
        router.KeyDown(Key.Plus, true);
        router.KeyPress('+');
        Assert.Equal(2f, session.Exposure, 5);
        router.KeyDown(Key.Minus, false);
        router.KeyPress('-');
        Assert.Equal(step, session.Exposure, 5);
        router.KeyDown(Key.BracketRight, false);
        router.KeyPress(']');
        Assert.Equal(3, session.SamplesPerFrame);
        router.KeyDown(Key.BracketLeft, false);
        router.KeyPress('[');
        Assert.Equal(2, session.SamplesPerFrame);

        // Keypad + and - and PageUp/PageDown by their key codes; the keypad's own character is not a second step.
        router.KeyDown(Key.KeypadPlus, false);
        router.KeyPress('+');
        Assert.Equal(2f, session.Exposure, 5);
        router.KeyDown(Key.KeypadMinus, false);
        router.KeyPress('-');
        Assert.Equal(step, session.Exposure, 5);
        router.KeyDown(Key.PageUp, false);
        Assert.Equal(3, session.SamplesPerFrame);
        router.KeyDown(Key.PageDown, false);
        Assert.Equal(2, session.SamplesPerFrame);

        // French layout: the 1 key types & and the 6 key - ; a number key picks its kernel and leaves the exposure alone. W types w: one step.
        int keys = session.KeysHandled;
        router.KeyDown(Key.Number1, false);
        router.KeyPress('-');
        Assert.Equal(("method1", step), (session.KernelName, session.Exposure));
        Camera before = session.Camera;
        router.KeyDown(Key.W, false);
        router.KeyPress('w');
        Assert.Equal(keys + 2, session.KeysHandled);
        Assert.NotEqual(before.Position, session.Camera.Position);
        // a held Space does not flicker
        router.KeyDown(Key.Space, false);
        router.KeyDown(Key.Space, false, isRepeat: true);
        Assert.True(session.Paused);
    }

    // 5. The camera: Home, dragging with the mouse, and the first frame after a restart.

    [Fact]
    public void Home_goes_back_to_the_scenes_own_camera_and_restarts()
    {
        using var session = Session();
        Camera own = session.Scene.Camera;
        session.HandleKey(Key.W);
        session.HandleKey(Key.Left);
        session.Look(10, -4);
        Steps(session, 3);
        Assert.NotEqual(own.Target, session.Camera.Target);
        Assert.True(session.HandleKey(Key.Home));
        Assert.Same(own, session.Camera);
        session.Step();
        Assert.Equal(1, session.LeftAccumulator.SamplesPerPixel);
        Accumulator expected = FrameRenderer.Render(KernelRegistry.Create("method2", session.Scene), own, W, H, 1, seed: 7);
        Assert.Equal(expected.ToImage().Pixels, session.LeftAccumulator.ToImage().Pixels);
    }

    [Fact]
    public void Dragging_with_the_mouse_turns_the_camera_so_the_scene_follows_and_restarts()
    {
        using var session = Session();
        Camera start = session.Camera;
        Steps(session, 3);
        var look = new MouseLook(session);
        look.Move(10, 10, W, H); // no button: only the pointer moves
        Assert.Same(start, session.Camera);
        look.Press(10, 10, 2 * W, 2 * H); // a window twice the image's size
        look.Move(30, 10, 2 * W, 2 * H); // 20 window pixels right: 10 image pixels
        Assert.Equal(start.Position, session.Camera.Position);
        Assert.True(Vector3.Dot(session.Camera.Forward, start.Right) < -0.05f, "dragging right turns the view left");
        float degrees = MathF.Acos(Math.Clamp(Vector3.Dot(session.Camera.Forward, start.Forward), -1, 1)) * 180 / MathF.PI;
        Assert.Equal(10 * LiveSession.DegreesPerPixel(start, W, H), degrees, 1);
        session.Step();
        Assert.Equal(1, session.LeftAccumulator.SamplesPerPixel);
        Camera turned = session.Camera;
        look.Move(30, 20, 2 * W, 2 * H); // down: the view turns up
        Assert.True(Vector3.Dot(session.Camera.Forward - turned.Forward, turned.Up) > 0);
        look.Release();
        Camera released = session.Camera;
        look.Move(60, 60, 2 * W, 2 * H);
        Assert.Same(released, session.Camera);
    }

    [Fact]
    public void A_drag_in_a_letterboxed_window_turns_by_the_pictures_own_scale()
    {
        using var session = Session();
        Camera start = session.Camera;
        var look = new MouseLook(session);
        look.Press(10, 30, 2 * W, 4 * H); // the picture is 2W x 2H, with bars above and below
        look.Move(10, 50, 2 * W, 4 * H); // 20 window pixels down: 10 image pixels, as 20 across would be
        float degrees = MathF.Acos(Math.Clamp(Vector3.Dot(session.Camera.Forward, start.Forward), -1, 1)) * 180 / MathF.PI;
        Assert.Equal(10 * LiveSession.DegreesPerPixel(start, W, H), degrees, 1);
    }

    [Fact]
    public void The_first_frame_after_a_restart_takes_one_sample_per_pixel_and_the_average_stays_the_same()
    {
        using var session = Session();
        for (int i = 0; i < 15; i++) session.HandleKey(Key.PageUp);
        Assert.Equal(LiveSession.MaxSamplesPerFrame, session.SamplesPerFrame);
        session.Step();
        Assert.Equal(1, session.LeftAccumulator.SamplesPerPixel);
        Assert.Equal((1, 16), (session.Stats.SamplesPerPixel, session.Stats.SamplesPerFrame));
        session.Step();
        Assert.Equal(17, session.LeftAccumulator.SamplesPerPixel);
        // Samples are keyed by their index: 1 + 16 samples are the same bytes as 17 frames of one.
        Scene scene = session.Scene;
        Accumulator expected = FrameRenderer.Render(KernelRegistry.Create("method2", scene), scene.Camera, W, H, 17, seed: 7);
        Assert.Equal(expected.ToImage().Pixels, session.LeftAccumulator.ToImage().Pixels);
        foreach (Key restart in new[] { Key.D, Key.R, Key.Number1, Key.Home })
        {
            session.HandleKey(restart);
            session.Step();
            Assert.Equal(1, session.LeftAccumulator.SamplesPerPixel);
            session.Step();
            Assert.Equal(17, session.LeftAccumulator.SamplesPerPixel);
        }
        session.Look(5, 0);
        session.Step();
        Assert.Equal(1, session.LeftAccumulator.SamplesPerPixel);
    }
}
