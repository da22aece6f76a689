using OpenTK.Input;
using Xunit;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Rendering.Window;
using PathTracing.Scenes;
using static PathTracing.Tests.Window.SessionHelpers;

namespace PathTracing.Tests.Window;

/// <summary>Window key B: the shutter closed (the still picture at its opening) or open (motion blur), restarting the average.</summary>
[Trait("Category", "Window")]
public sealed class ShutterKeyTests : IDisposable
{
    private const int W = 40, H = 24;
    private readonly string folder = Directory.CreateTempSubdirectory("pathtracer-window-").FullName;

    public void Dispose() => Directory.Delete(folder, recursive: true);

    private LiveSession Session(string scene) => new(SceneLibrary.Load(scene), "method2", W, H, seed: 7, outputFolder: folder);

    [Fact]
    public void B_closes_the_shutter_at_its_opening_and_opens_it_again()
    {
        using var session = Session("motion");
        Steps(session, 2);
        Assert.Equal(new Shutter(0, 1), session.Camera.Shutter);
        Assert.True(session.HandleKey(Key.B));
        Assert.Equal(Shutter.Instant(0), session.Camera.Shutter);
        Assert.Contains(session.OverlayLines(), line => line.Contains("motion blur off", StringComparison.Ordinal));
        session.Step();
        // the average restarted, with the still picture at time 0
        Scene scene = session.Scene;
        IKernel kernel = KernelRegistry.Create("method2", scene);
        Assert.Equal(FrameRenderer.Render(kernel, scene.Camera.WithShutter(Shutter.Instant(0)), W, H, 1, seed: 7).ToImage().Pixels,
            session.LeftAccumulator.ToImage().Pixels);

        session.HandleKey(Key.B);
        Assert.Equal(new Shutter(0, 1), session.Camera.Shutter);
        Assert.Contains(session.OverlayLines(), line => line.Contains("motion blur on", StringComparison.Ordinal));
        session.Step();
        Assert.Equal(FrameRenderer.Render(kernel, scene.Camera, W, H, 1, seed: 7).ToImage().Pixels, session.LeftAccumulator.ToImage().Pixels);
        // moving the camera keeps the shutter as it is; Home brings back the scene's own camera, shutter and all
        session.HandleKey(Key.B);
        session.HandleKey(Key.W);
        Assert.Equal(Shutter.Instant(0), session.Camera.Shutter);
        session.HandleKey(Key.Home);
        Assert.Equal(new Shutter(0, 1), session.Camera.Shutter);
    }

    /// <summary>On a scene whose shutter is closed B opens it for one unit of time; where nothing moves the picture stays the same bytes.</summary>
    [Fact]
    public void B_on_a_still_scene_opens_the_shutter_and_changes_nothing_else()
    {
        using var session = Session("cornell");
        Steps(session, 2);
        byte[] before = Shown(session);
        session.HandleKey(Key.B);
        Assert.Equal(new Shutter(0, 1), session.Camera.Shutter);
        Assert.Contains(session.OverlayLines(), line => line.Contains("nothing in this scene moves", StringComparison.Ordinal));
        Steps(session, 2);
        Assert.Equal(2, session.LeftAccumulator.SamplesPerPixel);
        Assert.Equal(before, Shown(session));
    }

    [Fact]
    public void A_held_B_acts_once()
    {
        using var session = Session("motion");
        var router = new KeyRouter(session);
        Assert.True(router.KeyDown(Key.B, shift: false));
        Assert.False(router.KeyDown(Key.B, shift: false, isRepeat: true));
        Assert.False(router.KeyPress('b'));
        Assert.Equal(Shutter.Instant(0), session.Camera.Shutter);
    }
}

/// <summary>B typed into the real window (under an X server; skipped without a display), as the other keys are in <see cref="LiveWindowTests"/>.</summary>
[Trait("Category", "Window")]
[Collection(nameof(RealWindow))]
public sealed class ShutterKeyWindowTests : IDisposable
{
    private const int W = 64, H = 64;
    private readonly string folder = Directory.CreateTempSubdirectory("pathtracer-window-").FullName;

    public void Dispose() => Directory.Delete(folder, recursive: true);

    [Fact]
    public void B_in_the_window_shows_the_still_picture_and_then_the_blurred_one_again()
    {
        if (DisplayProbe.Probe(out string why) != DisplayProbe.Answer.Yes) Assert.Skip($"no display: {why}");
        var options = new WindowOptions("motion", "method2", W, H, 5, () => throw new InvalidOperationException("the window should have opened"), null, folder);
        int result = LiveWindow.RunForTest(options, driver =>
        {
            LiveSession session = driver.Session;
            Assert.True(driver.RunUntil(() => session.Stats.SamplesPerPixel >= 2), "no frames rendered");
            driver.SendKey(Key.Space);
            Assert.True(driver.RunUntil(() => session.IsIdle && session.Stats.Paused));
            driver.SendKey(Key.B);
            Assert.Equal(Shutter.Instant(0), session.Camera.Shutter);
            Assert.True(driver.RunUntil(() => session.IsIdle && session.Stats.SamplesPerPixel == 0), "B did not restart the average");
            driver.SendKey(Key.Space);
            Assert.True(driver.RunUntil(() => session.Stats.SamplesPerPixel >= 2), "no frames after B");
            driver.SendKey(Key.Space);
            Assert.True(driver.RunUntil(() => session.IsIdle && session.Stats.Paused));
            Scene scene = session.Scene;
            Assert.Equal(FrameRenderer.Render(KernelRegistry.Create("method2", scene), scene.Camera.WithShutter(Shutter.Instant(0)), W, H,
                session.LeftAccumulator.SamplesPerPixel, seed: 5).ToImage().Pixels, session.LeftAccumulator.ToImage().Pixels);
            driver.SendKey(Key.B);
            Assert.Equal(new Shutter(0, 1), session.Camera.Shutter);
            driver.SendKey(Key.Escape);
            Assert.False(driver.RunUntil(() => false, 2), "Esc did not close the window");
        });
        Assert.Equal(0, result);
    }
}
