using System.Numerics;

namespace PathTracing;

/// <summary>
/// A shape a scene is made of. Each shape turns into one or more primitives (spheres, triangles,
/// parallelograms) that the BVH holds; all primitives of one shape share its <c>objIdx</c>.
/// </summary>
public abstract class Shape
{
    /// <summary>Adds this shape's primitives, checking that they are well formed.</summary>
    internal abstract void AppendTo(PrimitiveSink sink);

    /// <summary>
    /// Checks the shape's geometry as <see cref="Scene.Prepare"/> will, throwing <see cref="ArgumentException"/>
    /// for a degenerate or non-finite shape, so a scene loader can name the line that made it.
    /// </summary>
    public void Validate() => AppendTo(new PrimitiveSink());

    /// <summary>A short description for error messages and the window's readout.</summary>
    public abstract override string ToString();

    protected static void RequireFinite(Vector3 v, string what, Shape shape)
    {
        if (!float.IsFinite(v.X) || !float.IsFinite(v.Y) || !float.IsFinite(v.Z))
            throw new ArgumentException($"{shape}: {what} {v} is not a finite point");
    }
}
