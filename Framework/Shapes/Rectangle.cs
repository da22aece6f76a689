using System.Numerics;
using PathTracing.Acceleration;

namespace PathTracing;

/// <summary>
/// A parallelogram with corner <see cref="Corner"/> and edges <see cref="U"/> and <see cref="V"/>;
/// its front faces Cross(U, V). Mitsuba's <c>rectangle</c> is <see cref="FromTransform"/>.
/// </summary>
public sealed class Rectangle(Vector3 corner, Vector3 u, Vector3 v) : Shape
{
    public Vector3 Corner { get; } = corner;
    public Vector3 U { get; } = u;
    public Vector3 V { get; } = v;
    public Vector3 Normal => Vector3.Normalize(Vector3.Cross(U, V));

    /// <summary>The square [-1, 1]^2 of the xy-plane facing +z, moved by <paramref name="toWorld"/> (Mitsuba's rectangle).</summary>
    public static Rectangle FromTransform(Matrix4x4 toWorld)
    {
        Vector3 c = Vector3.Transform(new Vector3(-1, -1, 0), toWorld);
        Vector3 u = Vector3.Transform(new Vector3(1, -1, 0), toWorld) - c;
        Vector3 v = Vector3.Transform(new Vector3(-1, 1, 0), toWorld) - c;
        // A mirroring transform flips Cross(u, v); the true normal is the transformed +z normal.
        return toWorld.GetDeterminant() < 0 ? new Rectangle(c + v, u, -v) : new Rectangle(c, u, v);
    }

    internal override void AppendTo(PrimitiveSink sink)
    {
        RequireFinite(Corner, "corner", this);
        RequireFinite(U, "edge", this);
        RequireFinite(V, "edge", this);
        Vector3 n = Vector3.Cross(U, V);
        if (!(n.Length() > 1e-12f)) throw new ArgumentException($"{this}: the edges are parallel or zero (degenerate rectangle)");
        sink.Add(Primitive.Quad(Corner, U, V), Vector3.Normalize(n));
    }

    public override string ToString() => $"rectangle(corner {Corner}, edges {U}, {V})";
}
