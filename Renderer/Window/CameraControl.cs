using OpenTK.Input;

namespace PathTracing.Rendering.Window;

/// <summary>
/// The session's typed characters and camera controls beyond the keys: Home (the scene's own view) and
/// looking around by dragging with the left mouse button.
/// </summary>
public sealed partial class LiveSession
{
    /// <summary>
    /// Acts on a typed character, as the window's KeyPress event does (see <see cref="KeyRouter"/>): + or =
    /// and - change the exposure, [ and ] the samples per frame, whatever key typed them. Returns false
    /// for characters the window does not use.
    /// </summary>
    public bool HandleChar(char typed) => typed switch
    {
        '+' or '=' => HandleKey(Key.KeypadPlus),
        '-' => HandleKey(Key.KeypadMinus),
        '[' => HandleKey(Key.PageDown),
        ']' => HandleKey(Key.PageUp),
        _ => false,
    };

    /// <summary>Home: back to the scene's own camera (restarts).</summary>
    private void ResetView()
    {
        camera = Scene.Camera;
        Restart();
    }

    /// <summary>
    /// A drag with the left mouse button by (<paramref name="dx"/>, <paramref name="dy"/>) image pixels turns
    /// the camera so that the scene follows the pointer: dragging right turns the view left, dragging down
    /// turns it up, by about the field of view per image width. Restarts the average.
    /// </summary>
    public void Look(float dx, float dy)
    {
        if (dx == 0 && dy == 0) return;
        lock (gate)
        {
            float degreesPerPixel = DegreesPerPixel(camera, width, height);
            camera = camera.Turned(-dx * degreesPerPixel, dy * degreesPerPixel);
            KeysHandled++;
            idle = false;
            Restart();
        }
        wake.Set();
    }

    /// <summary>The angle one pixel spans at the image's centre, roughly: the field of view over the pixels of its axis.</summary>
    internal static float DegreesPerPixel(Camera camera, int width, int height)
    {
        float pixels = camera.Axis switch
        {
            FovAxis.X => width,
            FovAxis.Y => height,
            FovAxis.Diagonal => MathF.Sqrt((float)width * width + (float)height * height),
            FovAxis.Smaller => Math.Min(width, height),
            _ => Math.Max(width, height),
        };
        return camera.FovDegrees / Math.Max(1, pixels);
    }

    /// <summary>
    /// Samples per pixel for the next frame: one for the first frame after a restart, so a move or a new
    /// kernel shows at once however many samples a frame are set; the setting after that. The samples'
    /// random streams are keyed by their index, so the average is the same bytes either way.
    /// </summary>
    private static int FrameSamples(Accumulator accumulator, int samplesPerFrame) =>
        accumulator.SamplesPerPixel == 0 ? 1 : samplesPerFrame;
}

/// <summary>
/// The left mouse button's drag, in window pixels, turned into <see cref="LiveSession.Look"/> calls in image
/// pixels (the image may be smaller than the window, and of another aspect ratio: see <see cref="Letterbox"/>).
/// </summary>
internal sealed class MouseLook(LiveSession session)
{
    private bool dragging;
    private float lastX, lastY;

    public bool Dragging => dragging;

    public void Press(int x, int y, int clientWidth, int clientHeight)
    {
        dragging = true;
        (lastX, lastY) = ToImage(x, y, clientWidth, clientHeight);
    }

    public void Move(int x, int y, int clientWidth, int clientHeight)
    {
        if (!dragging) return;
        (float ix, float iy) = ToImage(x, y, clientWidth, clientHeight);
        session.Look(ix - lastX, iy - lastY);
        (lastX, lastY) = (ix, iy);
    }

    public void Release() => dragging = false;

    /// <summary>Window pixels to image pixels through the letterbox the picture is drawn with: one scale for both axes, so the scene follows the pointer.</summary>
    private (float X, float Y) ToImage(int x, int y, int clientWidth, int clientHeight)
    {
        (int w, int h) = session.Size;
        var box = new Letterbox(w, h, Math.Max(1, clientWidth), Math.Max(1, clientHeight));
        return ((float)(x - box.Left) * w / box.PictureWidth, (float)(y - box.Top) * h / box.PictureHeight);
    }
}
