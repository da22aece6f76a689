using System.Numerics;

namespace PathTracing;

/// <summary>An infinite plane of points P with Dot(N, P) + d = 0; its front faces <see cref="N"/>.</summary>
public sealed class Plane(Vector3 N, float d) : Shape
{
    public Vector3 N { get; } = Vector3.Normalize(N);
    public float d { get; } = d / N.Length();

    internal override void AppendTo(PrimitiveSink sink)
    {
        RequireFinite(N, "normal", this);
        if (!float.IsFinite(d)) throw new ArgumentException($"{this}: distance must be finite");
        sink.Planes.Add((N, d, sink.ObjIdx, sink.Material));
    }

    public override string ToString() => $"plane(normal {N}, d {d})";
}
