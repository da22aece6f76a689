using System.Numerics;

namespace PathTracing;

/// <summary>
/// Where a lens focuses when it is opened on a pinhole camera and told no distance: on what the middle of the picture shows,
/// as a camera's autofocus does (a scene file's <c>perspective</c> sensor keeps no distance to a target to focus at).
/// </summary>
public static class Autofocus
{
    /// <summary>
    /// The distance, along the view direction, to what the pinhole ray through the middle of the image meets at the instant the
    /// shutter opens; null where it meets nothing. <paramref name="scene"/> must be prepared.
    /// </summary>
    public static float? AtCentre(Scene scene, Camera camera)
    {
        int width = Math.Max(1, scene.DefaultWidth), height = Math.Max(1, scene.DefaultHeight);
        return At(scene, camera, width, height, width / 2f, height / 2f, out _);
    }

    /// <summary>
    /// The distance, along the view direction, to what the pinhole ray through image point (<paramref name="x"/>, <paramref name="y"/>)
    /// of a <paramref name="width"/> by <paramref name="height"/> image meets as the shutter opens (<paramref name="hit"/>); null where
    /// it meets nothing (the window's right click focuses there).
    /// </summary>
    public static float? At(Scene scene, Camera camera, int width, int height, float x, float y, out Ray hit)
    {
        hit = camera.ForImage(width, height).Generate(x, y);
        hit.Time = camera.Shutter.Open;
        scene.Intersect(ref hit);
        if (!hit.Hit) return null;
        float along = Vector3.Dot(hit.I - camera.Position, camera.Forward);
        return along > 0 && float.IsFinite(along) ? along : null;
    }
}
