using OpenTK.Input;
using PathTracing.Imaging;
using PathTracing.Rendering.Window;
using Xunit;
using static PathTracing.Tests.Window.SessionHelpers;

namespace PathTracing.Tests.Window;

/// <summary>
/// Projector mode in the real window (under an X server): a larger window shows the same fixed-size render
/// scaled and letterboxed, without restarting it; the mouse probes through the letterbox; F11 goes fullscreen.
/// </summary>
[Trait("Category", "Window")]
[Collection(nameof(RealWindow))]
public sealed class ProjectorWindowTests
{
    private const int W = 160, H = 90;

    [Fact]
    public void A_larger_window_shows_the_same_render_scaled_and_the_mouse_probes_through_the_letterbox()
    {
        if (DisplayProbe.Probe(out string why) != DisplayProbe.Answer.Yes) Assert.Skip($"no display: {why}");
        var options = new WindowOptions("cornell", "method2", W, H, 11, () => throw new InvalidOperationException("the window should have opened"));
        string paths = "";
        int result = LiveWindow.RunForTest(options, driver =>
        {
            LiveSession session = driver.Session;
            Assert.True(driver.RunUntil(() => session.Stats.SamplesPerPixel >= 2), "no frames rendered");
            driver.SendKey(Key.O);
            driver.SendKey(Key.Space);
            Assert.True(driver.RunUntil(() => session.IsIdle && session.Stats.Paused));
            int spp = session.LeftAccumulator.SamplesPerPixel;

            // Three times as wide and a little more than three times as tall: a 480x270 picture with bars of 15 rows.
            driver.Resize(3 * W, 3 * H + 30);
            Assert.True(driver.RunUntil(() => session.Letterbox.WindowWidth == 3 * W && session.Letterbox.WindowHeight == 3 * H + 30));
            Letterbox box = session.Letterbox;
            Assert.Equal((3 * W, 3 * H, 0, 15), (box.PictureWidth, box.PictureHeight, box.Left, box.Top));
            Assert.Equal((W, H, spp), (session.LeftAccumulator.Width, session.LeftAccumulator.Height, session.LeftAccumulator.SamplesPerPixel));
            (byte[] pixels, int w, int h) = driver.ReadFramebuffer();
            Assert.Equal((3 * W, 3 * H + 30), (w, h));
            var expected = new byte[4 * w * h];
            box.Draw(ToneMapper.ToRgba8(session.LeftAccumulator.ToImage(), session.Exposure), expected);
            Assert.True(LargestDifference(expected, pixels) <= 1, "the window is not the render scaled 3x with black bars");

            // The mouse over window pixel (301, 100) is over image pixel (100, 28): the I probe says so.
            driver.SendKey(Key.I);
            driver.MoveMouse(301, 100);
            Assert.Equal((100, 28), box.ToImage(301, 100));
            Assert.EndsWith(session.Probe(100, 28)!, session.Title());
            driver.MoveMouse(301, 5); // in the bar
            Assert.EndsWith("move the mouse over the image", session.Title());

            // F11: fullscreen (the X screen's size), the render still 160x90; F11 again: back.
            driver.SendKey(Key.F11);
            Assert.True(session.Fullscreen);
            bool grew = driver.RunUntil(() => driver.ClientWidth > 3 * W, 5);
            TestContext.Current.TestOutputHelper?.WriteLine($"fullscreen: {driver.ClientWidth}x{driver.ClientHeight} (grew: {grew})");
            Assert.True(grew, "F11 did not make the window fullscreen");
            Assert.True(driver.RunUntil(() => session.Letterbox.WindowWidth == driver.ClientWidth));
            Assert.Equal((W, H), session.Size);
            driver.SendKey(Key.F11);
            Assert.False(session.Fullscreen);
            paths = $"keys: {driver.KeyPath}, mouse: {driver.MousePath}";
        });
        Assert.Equal(0, result);
        TestContext.Current.TestOutputHelper?.WriteLine(paths);
    }
}
