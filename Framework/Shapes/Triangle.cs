using System.Numerics;
using PathTracing.Acceleration;

namespace PathTracing;

/// <summary>A triangle; its front faces Cross(V1 - V0, V2 - V0) (counter-clockwise seen from the front).</summary>
public sealed class Triangle(Vector3 v0, Vector3 v1, Vector3 v2) : Shape
{
    public Vector3 V0 { get; } = v0;
    public Vector3 V1 { get; } = v1;
    public Vector3 V2 { get; } = v2;

    internal override void AppendTo(PrimitiveSink sink)
    {
        RequireFinite(V0, "vertex", this);
        RequireFinite(V1, "vertex", this);
        RequireFinite(V2, "vertex", this);
        Vector3 n = Vector3.Cross(V1 - V0, V2 - V0);
        if (!(n.Length() > 1e-20f)) throw new ArgumentException($"{this}: degenerate triangle (zero area)");
        sink.Add(Primitive.Triangle(V0, V1, V2), Vector3.Normalize(n));
    }

    public override string ToString() => $"triangle({V0}, {V1}, {V2})";
}
