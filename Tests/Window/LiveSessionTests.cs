using System.Numerics;
using OpenTK.Input;
using Xunit;
using PathTracing.Imaging;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Rendering.Window;
using PathTracing.Scenes;
using static PathTracing.Tests.Window.SessionHelpers;

namespace PathTracing.Tests.Window;

/// <summary>
/// The live window's state machine without a window: keys change the session, <see cref="LiveSession.Step"/>
/// renders synchronously, and <see cref="LiveSession.Compose"/> gives the bytes the window would upload.
/// </summary>
[Trait("Category", "Window")]
public sealed class LiveSessionTests : IDisposable
{
    private const int W = 40, H = 24;
    private readonly string folder = Directory.CreateTempSubdirectory("pathtracer-window-").FullName;

    public void Dispose() => Directory.Delete(folder, recursive: true);

    private LiveSession Session(string scene = "cornell", string? kernel = "method2", int w = W, int h = H) =>
        new(SceneLibrary.Load(scene), kernel, w, h, seed: 7, outputFolder: folder);

    [Fact]
    public void Starts_with_the_named_kernel_or_the_scenes_default()
    {
        using var named = Session(kernel: "method1");
        Assert.Equal("method1", named.KernelName);
        using var byDefault = Session(kernel: null);
        Assert.Equal("pathtracer", byDefault.KernelName);
        Assert.Throws<KeyNotFoundException>(() => Session(kernel: "no-such-kernel"));
    }

    [Fact]
    public void Each_frame_adds_one_sample_per_pixel()
    {
        using var session = Session();
        Steps(session, 3);
        Assert.Equal(3, session.LeftAccumulator.SamplesPerPixel);
        Assert.Equal(3, session.Stats.SamplesPerPixel);
        Assert.True(session.Stats.Energy > 0);
        Assert.True(session.Stats.MegaRaysPerSecond > 0);
    }

    [Fact]
    public void Number_keys_pick_a_kernel_from_the_registry_and_restart_the_average()
    {
        // the students' five kernels after the framework's eight, as the program registers them: the first ten have a key
        KernelRegistry.AddAssembly(typeof(PathTracing.Assignments.AssignmentsAssembly).Assembly);
        using var session = Session();
        Steps(session, 3);
        Assert.True(session.HandleKey(Key.Number1));
        Assert.Equal(KernelRegistry.All[0].Name, session.KernelName);
        session.Step();
        Assert.Equal(1, session.LeftAccumulator.SamplesPerPixel);
        Assert.Equal(KernelRegistry.All[0].Name, session.Stats.Kernel);
        // Keys 1..9 reach the first nine kernels, and 0, after 9 on the keyboard, the tenth.
        Assert.True(session.HandleKey(Key.Number2));
        Assert.Equal(KernelRegistry.All[1].Name, session.KernelName);
        Assert.True(session.HandleKey(Key.Number9));
        Assert.Equal(KernelRegistry.All[8].Name, session.KernelName);
        Assert.True(session.HandleKey(Key.Number0));
        Assert.Equal(KernelRegistry.All[9].Name, session.KernelName);
    }

    /// <summary>The room sees each step of the next lecture's ladder on a key of its own, in order, after the slides' path tracer on 3.</summary>
    [Fact]
    public void Keys_3_to_7_step_through_the_ladder_and_the_students_kernels_follow()
    {
        KernelRegistry.AddAssembly(typeof(PathTracing.Assignments.AssignmentsAssembly).Assembly);
        using var session = Session();
        string[] ladder = ["pathtracer", "pathtracer.cosine", "pathtracer.roulette", "pathtracer.nee-nomis", "pathtracer.nee", "pathtracer.iterative"];
        for (int i = 0; i < ladder.Length; i++)
        {
            Assert.True(session.HandleKey(Key.Number3 + i));
            Assert.Equal(ladder[i], session.KernelName);
        }
        Assert.True(session.HandleKey(Key.Number9));
        Assert.Equal("student.method1", session.KernelName);
    }

    [Fact]
    public void The_frame_after_a_kernel_switch_is_that_kernels_own_render()
    {
        using var session = Session();
        Steps(session, 2);
        session.HandleKey(Key.Number3);
        Steps(session, 2);
        // Same seed, same sample indices, same pixels: the same bytes as a fresh render with that kernel.
        Scene scene = session.Scene;
        Accumulator expected = FrameRenderer.Render(KernelRegistry.Create(KernelRegistry.All[2].Name, scene), scene.Camera, W, H, 2, seed: 7);
        Assert.Equal(expected.ToImage().Pixels, session.LeftAccumulator.ToImage().Pixels);
    }

    [Fact]
    public void Space_pauses_so_the_sample_count_stops_growing()
    {
        using var session = Session();
        Steps(session, 2);
        session.HandleKey(Key.Space);
        Assert.True(session.Paused);
        session.Step();
        Assert.False(session.Step());
        Assert.True(session.IsIdle);
        Assert.Equal(2, session.LeftAccumulator.SamplesPerPixel);
        session.HandleKey(Key.Space);
        Assert.False(session.IsIdle);
        Steps(session, 2);
        Assert.Equal(4, session.LeftAccumulator.SamplesPerPixel);
    }

    [Fact]
    public void R_resets_and_exposure_does_not()
    {
        using var session = Session();
        Steps(session, 3);
        byte[] before = Shown(session);
        session.HandleKey(Key.Plus);
        Assert.Equal(LiveSession.ExposureStep, session.Exposure, 5);
        session.HandleKey(Key.Space);
        session.Step();
        Assert.Equal(3, session.LeftAccumulator.SamplesPerPixel);
        byte[] brighter = Shown(session);
        Assert.True(brighter.Sum(b => (long)b) > before.Sum(b => (long)b));
        session.HandleKey(Key.Minus);
        session.HandleKey(Key.Minus);
        Assert.Equal(1 / LiveSession.ExposureStep, session.Exposure, 5);
        session.HandleKey(Key.R);
        session.Step();
        Assert.Equal(0, session.LeftAccumulator.SamplesPerPixel);
        Assert.Equal(0, session.Stats.SamplesPerPixel);
    }

    [Fact]
    public void Samples_per_frame_stay_between_1_and_16()
    {
        using var session = Session();
        for (int i = 0; i < 20; i++) session.HandleKey(Key.BracketRight);
        Assert.Equal(LiveSession.MaxSamplesPerFrame, session.SamplesPerFrame);
        for (int i = 0; i < 20; i++) session.HandleKey(Key.PageDown);
        Assert.Equal(1, session.SamplesPerFrame);
        session.HandleKey(Key.PageUp);
        session.HandleKey(Key.BracketRight);
        session.Step(); // the first frame after a restart takes one sample (LectureHallTests)
        session.Step();
        Assert.Equal(1 + 3, session.LeftAccumulator.SamplesPerPixel);
        Assert.Equal(3, session.Stats.SamplesPerFrame);
    }

    [Fact]
    public void Camera_keys_move_and_turn_the_camera_and_restart_the_average()
    {
        using var session = Session();
        Camera start = session.Camera;
        Steps(session, 2);
        session.HandleKey(Key.W);
        Assert.True(Vector3.Dot(session.Camera.Position - start.Position, start.Forward) > 0);
        session.Step();
        Assert.Equal(1, session.LeftAccumulator.SamplesPerPixel);
        Camera moved = session.Camera;
        session.HandleKey(Key.Left);
        Assert.Equal(moved.Position, session.Camera.Position);
        Assert.True(Vector3.Dot(session.Camera.Forward, moved.Right) < -0.05f, "Left turns towards the camera's left");
        foreach (Key key in new[] { Key.A, Key.S, Key.D, Key.Q, Key.E, Key.Right, Key.Up, Key.Down })
        {
            Camera before = session.Camera;
            session.HandleKey(key);
            Assert.NotEqual((before.Position, before.Target), (session.Camera.Position, session.Camera.Target));
        }
    }

    [Fact]
    public void The_shown_frame_is_the_tone_mapped_average()
    {
        using var session = Session();
        Steps(session, 2);
        session.HandleKey(Key.Plus);
        session.Step();
        byte[] expected = ToneMapper.ToRgba8(session.LeftAccumulator.ToImage(), session.Exposure);
        Assert.Equal(expected, Shown(session));
    }

    [Fact]
    public void V_shows_the_standard_error_of_each_pixel_as_a_heat_map()
    {
        using var session = Session();
        Steps(session, 4);
        session.HandleKey(Key.V);
        session.Step();
        byte[] shown = Shown(session);
        Accumulator accumulator = session.LeftAccumulator;
        for (int y = 0; y < H; y += 5)
            for (int x = 0; x < W; x += 7)
            {
                Vector3 variance = accumulator.VarianceOfMean(x, y);
                float standardError = RTTools.Luminance(Vector3.SquareRoot(variance));
                Vector3 heat = ToneMapper.Heat(LiveSession.NoiseViewScale * standardError);
                int i = 4 * (y * W + x);
                Assert.Equal((byte)(heat.X * 255 + 0.5f), shown[i]);
                Assert.Equal((byte)(heat.Z * 255 + 0.5f), shown[i + 2]);
            }
        session.HandleKey(Key.V);
        session.Step();
        Assert.Equal(ToneMapper.ToRgba8(accumulator.ToImage(), 1), Shown(session));
    }

    [Fact]
    public void F_splits_the_screen_into_method1_left_and_method2_right()
    {
        using var session = Session(kernel: "pathtracer");
        session.HandleKey(Key.F);
        Assert.True(session.Split);
        Assert.Equal(("method1", "method2"), (session.LeftKernelName, session.RightKernelName));
        Steps(session, 3);
        Assert.Equal("method1 | method2", session.Stats.Kernel);
        Assert.NotNull(session.Stats.RightEnergy);

        // Each accumulator holds exactly its own kernel's render of the whole frame (same seed, same pixels),
        // so the two energies are of the same image.
        Scene scene = session.Scene;
        Image method1 = FrameRenderer.Render(KernelRegistry.Create("method1", scene), scene.Camera, W, H, 3, seed: 7).ToImage();
        Image method2 = FrameRenderer.Render(KernelRegistry.Create("method2", scene), scene.Camera, W, H, 3, seed: 7).ToImage();
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
            {
                Assert.Equal(method1[x, y], session.LeftAccumulator.Average(x, y));
                Assert.Equal(method2[x, y], session.RightAccumulator.Average(x, y));
            }
        Assert.Equal(session.LeftAccumulator.MeanRadiance(), session.Stats.Energy);
        Assert.Equal(session.RightAccumulator.MeanRadiance(), session.Stats.RightEnergy);
        var overlaid = new DisplayFrame();
        session.Compose(overlaid);
        int divider = 4 * (H / 2 * W + W / 2);
        Assert.Equal([255, 255, 255], overlaid.Rgba[divider..(divider + 3)]);
        byte[] shown = Shown(session);
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
            {
                Vector3 expected = x < W / 2 ? method1[x, y] : method2[x, y];
                Assert.Equal(ToneMapper.ToByte(expected.Y, 1), shown[4 * (y * W + x) + 1]);
            }

        session.HandleKey(Key.Number3, shift: true);
        Assert.Equal(KernelRegistry.All[2].Name, session.RightKernelName);
        session.HandleKey(Key.F);
        Assert.False(session.Split);
        Assert.Equal("pathtracer", session.KernelName);
    }

    [Fact]
    public void P_saves_a_png_and_a_pfm_named_after_scene_kernel_and_samples()
    {
        using var session = Session();
        Steps(session, 2);
        session.HandleKey(Key.P);
        session.Step();
        string png = Path.Combine(folder, "cornell-method2-2spp.png"), pfm = Path.Combine(folder, "cornell-method2-2spp.pfm");
        Assert.Equal([png, pfm], session.SavedPaths.Select(Path.GetFullPath));
        // The step saved the average it had (2 samples) before rendering its own frame.
        Image average = FrameRenderer.Render(KernelRegistry.Create("method2", session.Scene), session.Scene.Camera, W, H, 2, seed: 7).ToImage();
        using (var image = SixLabors.ImageSharp.Image.Load<SixLabors.ImageSharp.PixelFormats.Rgba32>(png))
        {
            Assert.Equal((W, H), (image.Width, image.Height));
            byte[] bytes = new byte[4 * W * H];
            image.CopyPixelDataTo(bytes);
            Assert.Equal(ToneMapper.ToRgba8(average, 1), bytes);
        }
        Assert.Equal(average.Pixels, Pfm.Read(pfm).Pixels);
        Assert.Equal(2, Directory.GetFiles(folder).Length); // no temporary files left behind
    }

    [Fact]
    public void A_save_into_a_missing_folder_reports_the_problem_and_writes_nothing()
    {
        string missing = Path.Combine(folder, "missing");
        using var session = new LiveSession(SceneLibrary.Load("furnace"), "method2", W, H, 1, missing);
        session.HandleKey(Key.P);
        session.Step();
        Assert.Empty(session.SavedPaths);
        Assert.False(Directory.Exists(missing));
    }

    [Fact]
    public void I_probes_the_primary_ray_under_the_pointer()
    {
        using var session = Session();
        string probe = session.Probe(W / 2, H - 1)!;
        Ray ray = session.Camera.ForImage(W, H).Generate(W / 2 + 0.5f, H - 0.5f);
        session.Scene.Intersect(ref ray);
        Assert.True(ray.Hit);
        Assert.Contains($"objIdx {ray.objIdx} {session.Scene.Objects[ray.objIdx].Name}", probe);
        Assert.Contains($"material {session.Scene.GetMaterial(ray).Name}", probe);
        Assert.Contains("t ", probe);
        Assert.Null(session.Probe(-1, 0));
        Assert.Null(session.Probe(W, 0));
        Assert.DoesNotContain("objIdx", session.Title());
        session.HandleKey(Key.I);
        Assert.True(session.ShowInfo);
        session.SetPointer(W / 2, H - 1);
        Assert.EndsWith(probe, session.Title());
    }

    [Fact]
    public void A_resize_keeps_the_render_and_its_average_and_scales_the_picture()
    {
        using var session = Session();
        Steps(session, 2);
        session.Resize(3 * W, 3 * H);
        Assert.Equal((W, H), session.Size);
        session.Step();
        Assert.Equal((W, H, 3), (session.LeftAccumulator.Width, session.LeftAccumulator.Height, session.LeftAccumulator.SamplesPerPixel));
        var frame = new DisplayFrame();
        session.Compose(frame);
        Assert.Equal((3 * W, 3 * H), (frame.Width, frame.Height));
    }

    [Fact]
    public void The_overlay_draws_the_readouts_and_O_hides_it()
    {
        using var session = Session();
        Steps(session, 2);
        var frame = new DisplayFrame();
        Assert.True(session.Compose(frame));
        byte[] withOverlay = frame.Rgba.ToArray();
        Assert.False(session.Compose(frame)); // nothing new: the window uploads nothing
        session.HandleKey(Key.O);
        Assert.True(session.Compose(frame));
        Assert.NotEqual(withOverlay, frame.Rgba);
        Assert.Equal(ToneMapper.ToRgba8(session.LeftAccumulator.ToImage(), 1), frame.Rgba);
        Assert.Contains("cornell method2", session.Title());
        Assert.Contains("2 spp", session.Title());
        Assert.Contains("energy", session.Title());
    }

    [Fact]
    public void Esc_asks_the_window_to_close_and_unknown_keys_do_nothing()
    {
        using var session = Session();
        Assert.False(session.HandleKey(Key.F12));
        Assert.Equal(0, session.KeysHandled);
        session.HandleKey(Key.Escape);
        Assert.True(session.CloseRequested);
    }

    [Fact]
    public void The_worker_renders_on_its_own_and_stops_on_dispose()
    {
        var session = Session(scene: "furnace", kernel: "pathtracer", w: 16, h: 16);
        session.Start();
        var clock = System.Diagnostics.Stopwatch.StartNew();
        while (session.Stats.SamplesPerPixel < 3 && clock.Elapsed.TotalSeconds < 30) Thread.Sleep(5);
        Assert.True(session.Stats.SamplesPerPixel >= 3);
        session.Dispose();
        long serial = session.PublishedSerial;
        Thread.Sleep(50);
        Assert.Equal(serial, session.PublishedSerial);
    }
}
