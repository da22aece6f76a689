using System.Numerics;

namespace PathTracing;

/// <summary>
/// A shape that moves while the shutter is open (slide 11's motion blur): <see cref="Shape"/> as given is where it is at
/// time 0, and at time t it has moved in a straight line by t * <see cref="Velocity"/>. A ray meets it where it is at the
/// ray's own <see cref="Ray.Time"/>.
/// </summary>
/// <remarks>
/// A translation, the simplest motion: the scene tests the shape at rest against the ray moved back by t * Velocity,
/// which keeps every primitive's intersection code, and a moving shape's primitives in a BVH of their own, so that a
/// scene with nothing moving traces as fast as before. A light may not move (its light sampling picks points on the
/// light at rest).
/// </remarks>
public sealed class Moving(Shape shape, Vector3 velocity) : Shape
{
    /// <summary>The shape at time 0.</summary>
    public Shape Shape { get; } = shape;
    /// <summary>How far the shape moves per unit of time (the unit of the camera's <see cref="Camera.Shutter"/>).</summary>
    public Vector3 Velocity { get; } = velocity;

    /// <summary>How far the shape has moved at <paramref name="time"/>.</summary>
    public Vector3 Offset(float time) => time * Velocity;

    internal override void AppendTo(PrimitiveSink sink)
    {
        RequireFinite(Velocity, "velocity", this);
        if (Shape is Moving) throw new ArgumentException($"{this}: a moving shape inside another; give it one velocity, their sum");
        if (Shape is Plane) throw new ArgumentException($"{this}: an infinite plane cannot move (use a rectangle)");
        Shape.AppendTo(sink);
    }

    public override string ToString() => $"{Shape} moving by {Velocity} per unit of time";
}
