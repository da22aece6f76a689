using System.Numerics;
using OpenTK.Input;
using PathTracing.Rendering.Window;
using Xunit;

namespace PathTracing.Tests.Window;

/// <summary>
/// The lens in the real window, under an X server: J K N M typed through it and a right click on the picture, which
/// focuses on what is under the pointer (the left button stays look-around). Skipped when no display opens.
/// </summary>
[Trait("Category", "Window")]
[Collection(nameof(RealWindow))]
public sealed class LensWindowTests : IDisposable
{
    private const int W = 160, H = 90;
    private readonly string folder = Directory.CreateTempSubdirectory("pathtracer-window-").FullName;

    public void Dispose() => Directory.Delete(folder, recursive: true);

    [Fact]
    public void The_lens_keys_and_a_right_click_focus_in_the_real_window()
    {
        if (DisplayProbe.Probe(out string why) != DisplayProbe.Answer.Yes) Assert.Skip($"no display: {why}");
        var options = new WindowOptions("cornell", "method2", W, H, 11, () => throw new InvalidOperationException("the window should have opened"), null, folder);
        string paths = "";
        int result = LiveWindow.RunForTest(options, driver =>
        {
            LiveSession session = driver.Session;
            Assert.True(driver.RunUntil(() => session.Stats.SamplesPerPixel >= 1), "no frames rendered");
            Camera start = session.Camera;
            driver.SendKey(Key.K);
            // K on the pinhole focuses on what the middle of the picture shows, then opens to a two-hundredth of that distance
            Camera opened = session.Camera;
            Assert.Equal(Autofocus.AtCentre(session.Scene, start)!.Value, opened.FocusDistance);
            Assert.Equal(LiveSession.SmallestAperture(opened), opened.ApertureRadius);
            driver.SendKey(Key.K);
            driver.SendKey(Key.J);
            Assert.Equal(LiveSession.SmallestAperture(opened), session.Camera.ApertureRadius, 6);
            driver.SendKey(Key.M);
            Assert.Equal(opened.FocusDistance * LiveSession.FocusStep, session.Camera.FocusDistance, 4);
            driver.SendKey(Key.N);
            Assert.Equal(opened.FocusDistance, session.Camera.FocusDistance, 4);

            // The floor at the bottom centre: the pinhole's ray through that pixel sets the focus; the camera does not turn.
            (int x, int y) = (W / 2, H - 4);
            Camera before = session.Camera;
            Ray ray = before.ForImage(W, H).Generate(x + 0.5f, y + 0.5f);
            session.Scene.Intersect(ref ray);
            Assert.True(ray.Hit);
            driver.RightClick(x, y);
            Assert.Equal(Vector3.Dot(ray.I - before.Position, before.Forward), session.Camera.FocusDistance, 3);
            Assert.Equal(before.Forward, session.Camera.Forward);
            Assert.True(driver.RunUntil(() => session.Stats.SamplesPerPixel >= 1 && session.OverlayLines().Any(l => l.StartsWith("focus ", StringComparison.Ordinal))));
            paths = $"keys: {driver.KeyPath}; mouse: {driver.MousePath}";
            driver.SendKey(Key.Escape);
        });
        Assert.Equal(0, result);
        TestContext.Current.TestOutputHelper?.WriteLine(paths);
    }
}
