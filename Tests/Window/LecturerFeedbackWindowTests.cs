using System.Numerics;
using OpenTK.Input;
using PathTracing.Kernels;
using PathTracing.Rendering.Window;
using Xunit;

namespace PathTracing.Tests.Window;

/// <summary>
/// The lecture hall's issues in the real window, under an X server: keys typed through it (KeyDown and
/// KeyPress, on a US and a German layout), a mouse drag, Home, a kernel that throws, and the first frame
/// after a restart. Skipped when no display opens.
/// </summary>
[Trait("Category", "Window")]
[Collection(nameof(RealWindow))]
public sealed class LecturerFeedbackWindowTests : IDisposable
{
    private const int W = 160, H = 90;
    private readonly string folder = Directory.CreateTempSubdirectory("pathtracer-window-").FullName;

    public void Dispose() => Directory.Delete(folder, recursive: true);

    [Fact]
    public void Keys_on_any_layout_the_mouse_and_a_throwing_kernel_in_the_real_window()
    {
        if (DisplayProbe.Probe(out string why) != DisplayProbe.Answer.Yes) Assert.Skip($"no display: {why}");
        KernelRegistry.AddAssembly(typeof(PathTracing.Assignments.AssignmentsAssembly).Assembly);
        var output = TestContext.Current.TestOutputHelper;
        var options = new WindowOptions("cornell", "method2", W, H, 11, () => throw new InvalidOperationException("the window should have opened"), null, folder);
        int result = LiveWindow.RunForTest(options, driver =>
        {
            LiveSession session = driver.Session;
            float step = LiveSession.ExposureStep;
            Assert.True(driver.RunUntil(() => session.Stats.SamplesPerPixel >= 1), "no frames rendered");

            // US layout: each key once, whether its KeyDown or its KeyPress decides.
            driver.SendKey(Key.BracketRight);
            Assert.Equal(2, session.SamplesPerFrame);
            driver.SendKey(Key.BracketLeft);
            Assert.Equal(1, session.SamplesPerFrame);
            driver.SendKey(Key.Plus);
            Assert.Equal((step, 1), (session.Exposure, session.SamplesPerFrame));
            driver.SendKey(Key.Minus);
            Assert.Equal(1f, session.Exposure, 5);
            if (driver.KeyPath == "xdotool")
            {
                Assert.True(driver.TypeKeysym("plus"), "Shift+= (+) did nothing"); // Shift+=
                Assert.Equal(step, session.Exposure, 5);
                Assert.True(driver.TypeKeysym("KP_Subtract"));
                Assert.Equal(1f, session.Exposure, 5);
                Assert.Equal(1, session.SamplesPerFrame);

                // German layout: + is the key right of P, - the one left of right Shift.
                // Only from a plain US layout, which the finally block restores exactly (on a desktop's own display too).
                string[] query = (WindowDriver.Run("setxkbmap", "-query") ?? "").Split('\n', StringSplitOptions.TrimEntries);
                bool plainUs = query.Any(line => line.Replace(" ", "") == "layout:us") && !query.Any(line => line.StartsWith("variant:", StringComparison.Ordinal));
                if (!plainUs) output?.WriteLine("the X layout is not plain us (or setxkbmap is missing): the German layout was not tried");
                else if (WindowDriver.Run("setxkbmap", "de") is not null)
                {
                    try
                    {
                        driver.RunFor(0.3);
                        Assert.True(driver.TypeKeysym("plus"), "+ on a German layout did nothing");
                        Assert.Equal((step, 1), (session.Exposure, session.SamplesPerFrame));
                        Assert.True(driver.TypeKeysym("minus"), "- on a German layout did nothing");
                        Assert.Equal((1f, 1), (session.Exposure, session.SamplesPerFrame));
                    }
                    finally
                    {
                        WindowDriver.Run("setxkbmap", "us");
                        driver.RunFor(0.3);
                    }
                }
                else output?.WriteLine("setxkbmap unavailable: the German layout was not tried");
            }

            // The first frame after a restart has one sample per pixel even at 16 a frame: 1, 17, 33, ...
            for (int i = 0; i < 15; i++) driver.SendKey(Key.PageUp);
            Assert.Equal(16, session.SamplesPerFrame);
            driver.SendKey(Key.Space);
            driver.SendKey(Key.R);
            Assert.True(driver.RunUntil(() => session.IsIdle && session.Stats.Paused && session.Stats.SamplesPerPixel == 0), "R did not restart");
            driver.SendKey(Key.Space);
            Assert.True(driver.RunUntil(() => session.Stats.SamplesPerPixel >= 1));
            Assert.Equal(1, session.Stats.SamplesPerPixel % 16);
            for (int i = 0; i < 15; i++) driver.SendKey(Key.PageDown);

            // A drag with the left button turns the camera; Home brings back the scene's own.
            Vector3 forward = session.Camera.Forward, right = session.Camera.Right;
            driver.Drag(W / 2, H / 2, W / 2 - 30, H / 2);
            Assert.True(Vector3.Dot(session.Camera.Forward, right) > 0.05f, "dragging left did not turn the view right");
            Assert.True(driver.RunUntil(() => session.Stats.SamplesPerPixel >= 1));
            driver.SendKey(Key.W);
            driver.SendKey(Key.Home);
            Assert.Same(session.Scene.Camera, session.Camera);
            Assert.Equal(forward, session.Camera.Forward);

            // A student's kernel that throws: black, with its message; the next kernel renders on.
            int student = session.Kernels.ToList().FindIndex(k => k.Name == "student.method1");
            Assert.InRange(student, 0, 8);
            driver.SendKey(Key.Number1 + student);
            Assert.True(driver.RunUntil(() => session.Failure is not null && session.IsIdle), "the failure was not reported");
            Assert.Contains("student.method1", session.Failure);
            Assert.False(session.Stats.Paused);
            driver.SendKey(Key.O);
            (byte[] black, _, _) = driver.ReadFramebuffer();
            Assert.All(black.Where((_, i) => i % 4 != 3), b => Assert.Equal(0, b));
            driver.SendKey(Key.Number2);
            Assert.Null(session.Failure);
            Assert.True(driver.RunUntil(() => session.Stats.Kernel == "method2" && session.Stats.SamplesPerPixel >= 2), "rendering did not go on");
            Assert.False(session.Stats.Paused);
            (byte[] image, _, _) = driver.ReadFramebuffer();
            Assert.Contains(image.Where((_, i) => i % 4 != 3), b => b > 0);
            output?.WriteLine($"keys: {driver.KeyPath}; mouse: {driver.MousePath}");
            driver.SendKey(Key.Escape);
        });
        Assert.Equal(0, result);
    }
}
