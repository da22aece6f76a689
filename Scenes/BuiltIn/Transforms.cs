using System.Numerics;

namespace PathTracing.Scenes;

/// <summary>
/// Mitsuba's transform elements as System.Numerics matrices. System.Numerics multiplies row vectors
/// (<c>v * M</c>), so transforms compose left to right in the order they apply: <c>Scale(...) * RotateY(...) * Translate(...)</c>
/// scales first, as a Mitsuba <c>transform</c> lists them.
/// </summary>
public static class Transforms
{
    public static Matrix4x4 Scale(float s) => Matrix4x4.CreateScale(s);
    public static Matrix4x4 Scale(float x, float y, float z) => Matrix4x4.CreateScale(x, y, z);
    public static Matrix4x4 Translate(float x, float y, float z) => Matrix4x4.CreateTranslation(x, y, z);

    /// <summary>A right-handed rotation of <paramref name="degrees"/> about <paramref name="axis"/> (Mitsuba's <c>rotate</c>).</summary>
    public static Matrix4x4 Rotate(Vector3 axis, float degrees) =>
        Matrix4x4.CreateFromAxisAngle(Vector3.Normalize(axis), degrees * MathF.PI / 180f);

    public static Matrix4x4 RotateX(float degrees) => Rotate(Vector3.UnitX, degrees);
    public static Matrix4x4 RotateY(float degrees) => Rotate(Vector3.UnitY, degrees);
    public static Matrix4x4 RotateZ(float degrees) => Rotate(Vector3.UnitZ, degrees);
}
