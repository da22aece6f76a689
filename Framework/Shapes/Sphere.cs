using System.Numerics;
using PathTracing.Acceleration;

namespace PathTracing;

/// <summary>
/// A sphere of centre <see cref="Center"/> and radius <see cref="Radius"/>; its front is outside, or with
/// <see cref="Inward"/> inside (Mitsuba's <c>flip_normals</c>: a light that shines inward, a dome to stand in).
/// </summary>
public sealed class Sphere(Vector3 center, float radius, bool inward = false) : Shape
{
    public Vector3 Center { get; } = center;
    public float Radius { get; } = radius;
    public bool Inward { get; } = inward;

    internal override void AppendTo(PrimitiveSink sink)
    {
        RequireFinite(Center, "centre", this);
        if (!(Radius > 0) || !float.IsFinite(Radius))
            throw new ArgumentException($"{this}: radius must be positive and finite");
        sink.Add(Primitive.Sphere(Center, Radius), Vector3.Zero, inward: Inward);
    }

    public override string ToString() => $"sphere(centre {Center}, radius {Radius}{(Inward ? ", facing in" : "")})";
}
