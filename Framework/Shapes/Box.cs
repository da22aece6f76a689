using System.Numerics;

namespace PathTracing;

/// <summary>
/// The cube [-1, 1]^3 moved by <see cref="ToWorld"/> (Mitsuba's <c>cube</c>): six parallelograms facing out,
/// or with <see cref="Inward"/> facing in (<c>flip_normals</c>: a room seen from inside).
/// </summary>
public sealed class Box(Matrix4x4 toWorld, bool inward = false) : Shape
{
    public Matrix4x4 ToWorld { get; } = toWorld;
    public bool Inward { get; } = inward;

    /// <summary>An axis-aligned box between two corners.</summary>
    public static Box FromCorners(Vector3 min, Vector3 max) =>
        new(Matrix4x4.CreateScale((max - min) / 2) * Matrix4x4.CreateTranslation((min + max) / 2));

    internal override void AppendTo(PrimitiveSink sink)
    {
        bool mirrored = ToWorld.GetDeterminant() < 0;
        for (int axis = 0; axis < 3; axis++)
        {
            for (int sign = -1; sign <= 1; sign += 2)
            {
                Vector3 ea = Axis(axis), eb = Axis((axis + 1) % 3), ec = Axis((axis + 2) % 3);
                // Cross(eb, ec) = ea, so these edges face +ea; swapping them faces -ea (and each of a mirroring
                // transform and an inward box swaps them once more).
                Vector3 corner = sign * ea - eb - ec;
                Vector3 u = 2 * eb, v = 2 * ec;
                if ((sign < 0) ^ mirrored ^ Inward) (u, v) = (v, u);
                Vector3 c = Vector3.Transform(corner, ToWorld);
                Vector3 wu = Vector3.TransformNormal(u, ToWorld), wv = Vector3.TransformNormal(v, ToWorld);
                new Rectangle(c, wu, wv).AppendTo(sink);
            }
        }
    }

    private static Vector3 Axis(int i) => i == 0 ? Vector3.UnitX : i == 1 ? Vector3.UnitY : Vector3.UnitZ;

    public override string ToString() => $"box({ToWorld}{(Inward ? ", facing in" : "")})";
}
