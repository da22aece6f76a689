using System.Numerics;
using OpenTK.Input;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Rendering.Window;
using PathTracing.Scenes;
using Xunit;
using static PathTracing.Tests.Window.SessionHelpers;

namespace PathTracing.Tests.Window;

/// <summary>
/// The window's lens without a window (slide 11, depth of field): J and K close and open the aperture, N and M move the
/// focus, a right click focuses on what is under the pointer; each restarts the average, and the overlay shows the lens.
/// </summary>
[Trait("Category", "Window")]
public sealed class LensKeysTests : IDisposable
{
    private const int W = 40, H = 24;
    private readonly string folder = Directory.CreateTempSubdirectory("pathtracer-window-").FullName;

    public void Dispose() => Directory.Delete(folder, recursive: true);

    private LiveSession Session(string scene = "cornell") => new(SceneLibrary.Load(scene), "method2", W, H, seed: 7, outputFolder: folder);

    [Fact]
    public void J_and_K_close_and_open_the_aperture_a_stop_at_a_time_and_restart_the_average()
    {
        using var session = Session();
        Camera start = session.Camera;
        Assert.Equal(0f, start.ApertureRadius);
        Steps(session, 2);
        Assert.True(session.HandleKey(Key.K));
        // K on a pinhole focuses on what the middle of the picture shows, and opens to a two-hundredth of that distance
        float focus = session.Camera.FocusDistance, smallest = 0.005f * focus;
        Assert.Equal(Autofocus.AtCentre(session.Scene, start)!.Value, focus);
        Assert.NotEqual(start.FocusDistance, focus);
        Assert.Equal(smallest, session.Camera.ApertureRadius, 6);
        session.Step();
        Assert.Equal(1, session.LeftAccumulator.SamplesPerPixel);
        session.HandleKey(Key.K);
        session.HandleKey(Key.K);
        Assert.Equal(2 * smallest, session.Camera.ApertureRadius, 5);
        Assert.Equal((start.Position, start.Target, focus), (session.Camera.Position, session.Camera.Target, session.Camera.FocusDistance));
        Steps(session, 2);
        Assert.True(session.HandleKey(Key.J));
        Assert.Equal(MathF.Sqrt(2) * smallest, session.Camera.ApertureRadius, 5);
        session.Step();
        Assert.Equal(1, session.LeftAccumulator.SamplesPerPixel);
        session.HandleKey(Key.J);
        Assert.Equal(smallest, session.Camera.ApertureRadius, 6);
        session.HandleKey(Key.J);
        Assert.Equal(0f, session.Camera.ApertureRadius); // the smallest closes to the pinhole
        session.HandleKey(Key.J);
        Assert.Equal(0f, session.Camera.ApertureRadius);
        // Closed again, the picture is the pinhole's, the same bytes as a fresh render of the scene's camera.
        Steps(session, 2);
        Scene scene = session.Scene;
        Accumulator pinhole = FrameRenderer.Render(KernelRegistry.Create("method2", scene), scene.Camera, W, H, 2, seed: 7);
        Assert.Equal(pinhole.ToImage().Pixels, session.LeftAccumulator.ToImage().Pixels);
    }

    [Fact]
    public void N_and_M_move_the_focus_nearer_and_farther_and_the_frames_after_are_that_lens_s_own_render()
    {
        using var session = Session();
        session.HandleKey(Key.K);
        float focus = session.Camera.FocusDistance;
        Steps(session, 2);
        Assert.True(session.HandleKey(Key.M));
        Assert.Equal(focus * LiveSession.FocusStep, session.Camera.FocusDistance, 4);
        for (int i = 0; i < 4; i++) session.HandleKey(Key.N);
        Assert.Equal(focus / LiveSession.FocusStep / LiveSession.FocusStep / LiveSession.FocusStep, session.Camera.FocusDistance, 4);
        Steps(session, 3);
        Assert.Equal(3, session.LeftAccumulator.SamplesPerPixel);
        // Same seed, same samples: the bytes of a fresh render through that lens, which blurs (it is not the pinhole's).
        Scene scene = session.Scene;
        Accumulator expected = FrameRenderer.Render(KernelRegistry.Create("method2", scene), session.Camera, W, H, 3, seed: 7);
        Assert.Equal(expected.ToImage().Pixels, session.LeftAccumulator.ToImage().Pixels);
        Accumulator pinhole = FrameRenderer.Render(KernelRegistry.Create("method2", scene), scene.Camera, W, H, 3, seed: 7);
        Assert.NotEqual(pinhole.ToImage().Pixels, session.LeftAccumulator.ToImage().Pixels);
        // Home brings back the scene's own camera, pinhole and all.
        session.HandleKey(Key.Home);
        Assert.Same(scene.Camera, session.Camera);
    }

    /// <summary>
    /// A right click focuses at the distance, along the view direction, of what the pinhole's ray through that pixel's centre
    /// hits (computed here from the ray itself); where that ray hits nothing the focus stays, and the overlay and console say so.
    /// </summary>
    [Fact]
    public void A_right_click_focuses_on_what_is_under_the_pointer_and_a_miss_keeps_the_focus()
    {
        using var session = Session();
        session.HandleKey(Key.K);
        Steps(session, 2);
        Camera camera = session.Camera;
        foreach ((int x, int y) in new[] { (W / 2, H - 2), (3, H / 2), (W / 2, H / 3) })
        {
            Ray ray = camera.ForImage(W, H).Generate(x + 0.5f, y + 0.5f);
            session.Scene.Intersect(ref ray);
            Assert.True(ray.Hit);
            Assert.True(session.FocusAt(x, y));
            Assert.Equal(Vector3.Dot(ray.I - camera.Position, camera.Forward), session.Camera.FocusDistance, 4);
            Assert.Equal(camera.ApertureRadius, session.Camera.ApertureRadius);
            session.Step();
            Assert.Equal(1, session.LeftAccumulator.SamplesPerPixel);
            Assert.Contains(session.OverlayLines(), line => line.StartsWith(FormattableString.Invariant($"focus {session.Camera.FocusDistance:0.###} on objIdx {ray.objIdx}"), StringComparison.Ordinal));
        }
        Assert.False(session.FocusAt(-1, 0));
        Assert.False(session.FocusAt(W, H));

        using var furnace = Session("furnace"); // a sphere under the sky: the image's corner sees nothing
        float focus = furnace.Camera.FocusDistance;
        Steps(furnace, 2);
        var console = new StringWriter();
        TextWriter before = Console.Error;
        Console.SetError(console);
        try
        {
            Assert.False(furnace.FocusAt(0, 0));
        }
        finally
        {
            Console.SetError(before);
        }
        Assert.Equal(focus, furnace.Camera.FocusDistance);
        Assert.Contains("nothing under the pointer at (0,0)", console.ToString());
        Assert.Contains(furnace.OverlayLines(), line => line.StartsWith("nothing under the pointer", StringComparison.Ordinal));
        furnace.Step();
        Assert.Equal(3, furnace.LeftAccumulator.SamplesPerPixel); // a miss restarts nothing
    }

    [Fact]
    public void The_overlay_and_the_title_show_the_lens_and_the_help_lists_its_keys()
    {
        using var session = Session();
        session.Step();
        float focus = session.Camera.FocusDistance;
        Assert.Contains(session.OverlayLines(), line => line == FormattableString.Invariant($"pinhole (focus {focus:0.###})"));
        session.HandleKey(Key.K);
        string readout = FormattableString.Invariant($"aperture {session.Camera.ApertureRadius:0.####} focus {session.Camera.FocusDistance:0.###}");
        Assert.Contains(session.OverlayLines(), line => line == readout);
        Assert.Contains(readout, session.Title());
        string[] keys = [.. KeyHelp.Keys.Select(k => k.Keys)];
        Assert.Contains("J / K", keys);
        Assert.Contains("N / M", keys);
        Assert.Contains("right click", keys);
        string windowDoc = File.ReadAllText(Path.Combine(PathTracing.Tests.Style.SourceFileTests.RepositoryRoot(), "docs", "WINDOW.md"));
        foreach (string documented in new[] { "| J / K |", "| N / M |", "| right mouse button |" }) Assert.Contains(documented, windowDoc);
    }
}
