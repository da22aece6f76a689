using System.Diagnostics;
using System.Globalization;
using System.Numerics;

namespace PathTracing.Rendering.Window;

/// <summary>
/// The session's lens (slide 11, depth of field): J and K close and open the aperture, N and M move the plane of focus
/// nearer and farther, and a right click focuses on what lies under the pointer. Each restarts the average, as a move does.
/// </summary>
public sealed partial class LiveSession
{
    /// <summary>Each J or K divides or multiplies the aperture's radius by this (a stop of light, half the lens's area).</summary>
    public static readonly float ApertureStep = MathF.Sqrt(2);
    /// <summary>Each N or M divides or multiplies the focus distance by this (four presses double it).</summary>
    public static readonly float FocusStep = MathF.Pow(2, 0.25f);

    /// <summary>
    /// The radius K opens a pinhole to, and below which J closes it: a two-hundredth of the distance the lens focuses at,
    /// which suits any scene's scale (a slight blur; a few presses more make it plain).
    /// </summary>
    internal static float SmallestAperture(Camera camera) => MathF.Max(1e-6f, 0.005f * camera.FocusDistance);

    /// <summary>
    /// K (<paramref name="wider"/>) or J: the aperture a stop larger or smaller; J from the smallest closes it to a pinhole. K on a
    /// pinhole first focuses on what the middle of the picture shows (<see cref="Autofocus"/>), where something is there.
    /// </summary>
    private void ChangeAperture(bool wider)
    {
        if (wider && camera.ApertureRadius == 0 && Autofocus.AtCentre(Scene, camera) is float centre) camera = camera.WithLens(0, centre);
        float smallest = SmallestAperture(camera), radius = camera.ApertureRadius;
        if (wider) radius = radius == 0 ? smallest : MathF.Min(radius * ApertureStep, 1000 * smallest);
        else radius = radius / ApertureStep < smallest * 0.99f ? 0 : radius / ApertureStep;
        camera = camera.WithLens(radius, camera.FocusDistance);
        Restart();
    }

    /// <summary>M (<paramref name="farther"/>) or N: the plane of focus a step farther or nearer.</summary>
    private void ChangeFocus(bool farther)
    {
        float scale = (camera.Target - camera.Position).Length();
        float focus = farther ? camera.FocusDistance * FocusStep : camera.FocusDistance / FocusStep;
        camera = camera.WithLens(camera.ApertureRadius, Math.Clamp(focus, 1e-3f * scale, 1e5f * scale));
        Restart();
    }

    /// <summary>
    /// A right click at image pixel (<paramref name="x"/>, <paramref name="y"/>): the plane of focus moves to what the
    /// pinhole's ray through that pixel's centre hits, at its distance along the view direction, so that it is sharp. Where
    /// the ray hits nothing the focus stays, and a note says so. Returns whether the focus moved.
    /// </summary>
    public bool FocusAt(int x, int y)
    {
        bool focused;
        string note;
        lock (gate)
        {
            if (x < 0 || y < 0 || x >= width || y >= height) return false;
            // the pixel's centre, at the instant the shutter opens, as the I probe sees the scene
            float? distance = Autofocus.At(Scene, camera, width, height, x + 0.5f, y + 0.5f, out Ray ray);
            focused = distance is not null;
            if (distance is float along)
            {
                camera = camera.WithLens(camera.ApertureRadius, along);
                note = string.Create(CultureInfo.InvariantCulture,
                    $"focus {along:0.###} on objIdx {ray.objIdx} {Scene.Objects[ray.objIdx].Name}{(camera.ApertureRadius == 0 ? " (a pinhole: K opens the lens)" : "")}");
                Restart();
            }
            else note = string.Create(CultureInfo.InvariantCulture, $"nothing under the pointer at ({x},{y}) to focus on: focus stays {camera.FocusDistance:0.###}");
            message = note;
            messageUntil = Stopwatch.GetTimestamp() + 4 * Stopwatch.Frequency;
            KeysHandled++;
            idle = false;
        }
        if (!focused) Console.Error.WriteLine(note);
        wake.Set();
        return focused;
    }

    /// <summary>A right click in window pixels: through the letterbox to image pixels (outside the picture does nothing).</summary>
    public bool FocusAtWindowPoint(int x, int y)
    {
        (int ix, int iy) = Letterbox.ToImage(x, y);
        return FocusAt(ix, iy);
    }

    /// <summary>The lens as the overlay shows it: "pinhole" or the aperture's radius, and the focus distance.</summary>
    internal string LensReadout()
    {
        Camera current = Camera;
        return current.ApertureRadius == 0
            ? string.Create(CultureInfo.InvariantCulture, $"pinhole (focus {current.FocusDistance:0.###})")
            : string.Create(CultureInfo.InvariantCulture, $"aperture {current.ApertureRadius:0.####} focus {current.FocusDistance:0.###}");
    }

}
