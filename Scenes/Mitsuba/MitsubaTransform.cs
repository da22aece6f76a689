using System.Numerics;
using System.Xml.Linq;

namespace PathTracing.Scenes.Mitsuba;

/// <summary>
/// Mitsuba's <c>&lt;transform&gt;</c>: <c>translate</c>, <c>scale</c>, <c>rotate</c>, <c>lookat</c> and
/// <c>matrix</c>, each applied after the ones before it. System.Numerics multiplies row vectors, so the
/// matrices compose left to right in document order (see <see cref="Transforms"/>).
/// </summary>
internal static class MitsubaTransform
{
    public static Matrix4x4 Parse(MitsubaContext context, XElement transform)
    {
        Matrix4x4 result = Matrix4x4.Identity;
        foreach (XElement step in transform.Elements())
        {
            result *= step.Name.LocalName switch
            {
                "translate" => Translate(context, step),
                "scale" => Scale(context, step),
                "rotate" => Rotate(context, step),
                "lookat" => LookAt(context, step),
                "matrix" => Matrix(context, step),
                _ => throw context.Error(step, $"unknown transform element <{MitsubaContext.Shorten(step.Name.LocalName)}>; expected translate, scale, rotate, lookat or matrix"),
            };
        }
        MitsubaLimits.CheckTransform(context, transform, result);
        // Shapes move points with Vector3.Transform, which ignores the last column: it must be (0, 0, 0, 1).
        if (result.M14 != 0 || result.M24 != 0 || result.M34 != 0 || result.M44 != 1)
            throw context.Error(transform, "a projective transform (a <matrix> whose last row is not 0 0 0 1) is not supported");
        return result;
    }

    private static Matrix4x4 Translate(MitsubaContext context, XElement step)
    {
        context.CheckAttributes(step, "x", "y", "z", "value");
        Vector3 t = context.PointAttributes(step, 0, allowOneValue: true);
        return Transforms.Translate(t.X, t.Y, t.Z);
    }

    /// <summary><c>value</c> scales uniformly (one number) or per axis (three); <c>x</c>, <c>y</c>, <c>z</c> default to 1.</summary>
    private static Matrix4x4 Scale(MitsubaContext context, XElement step)
    {
        context.CheckAttributes(step, "x", "y", "z", "value");
        Vector3 s = context.PointAttributes(step, 1, allowOneValue: true);
        return Transforms.Scale(s.X, s.Y, s.Z);
    }

    /// <summary>
    /// True when the linear part of <paramref name="m"/> is a rotation (or a mirror) times <paramref name="scale"/>: Mitsuba's
    /// A A^T is scale^2 times the identity, each entry to within <paramref name="tolerance"/> scale^2 (transform.h's has_scale is
    /// this test for scale 1 and tolerance 1e-3). A's rows are the columns of System.Numerics's row-vector matrix.
    /// </summary>
    public static bool IsRotationTimes(Matrix4x4 m, float scale, float tolerance)
    {
        static Vector3 Column(Matrix4x4 m, int k) => new(m[0, k], m[1, k], m[2, k]);
        float squared = scale * scale;
        for (int i = 0; i < 3; i++)
            for (int j = i; j < 3; j++)
                if (!(MathF.Abs(Vector3.Dot(Column(m, i), Column(m, j)) - (i == j ? squared : 0)) <= tolerance * squared)) return false;
        return true;
    }

    /// <summary>
    /// A right-handed rotation by <c>angle</c> degrees about the axis (<c>x</c>, <c>y</c>, <c>z</c>, or <c>value</c>),
    /// by Rodrigues' formula on the axis as given, as Mitsuba builds it: Mitsuba does not normalise the axis, so
    /// one that is not of unit length also scales and shears, and so it does here.
    /// </summary>
    private static Matrix4x4 Rotate(MitsubaContext context, XElement step)
    {
        context.CheckAttributes(step, "x", "y", "z", "value", "angle");
        string angleText = context.Attribute(step, "angle") ?? throw context.Error(step, "<rotate> needs an 'angle' in degrees");
        float angle = context.Float(step, "angle", angleText);
        Vector3 axis = context.PointAttributes(step, 0, allowOneValue: true);
        if (!(axis.Length() > 0) || !float.IsFinite(axis.Length())) throw context.Error(step, "<rotate> needs a non-zero axis (x, y, z)");
        // A unit axis: the same matrix, to the bit, as the C# scenes' Transforms.Rotate (the built-in cornell matches its file).
        if (MathF.Abs(axis.LengthSquared() - 1) <= 1e-6f) return Transforms.Rotate(axis, angle);
        // Mitsuba also turns normals by this matrix (transform.h's rotate passes it as its own inverse transpose), which is
        // right only for a rotation: here they are turned by the inverse transpose, perpendicular to the surface, and so
        // a smooth mesh's or a shape's shading can differ from Mitsuba's.
        if (MathF.Abs(axis.LengthSquared() - 1) > 1e-3f)
            context.Warn(step, $"<rotate> about an axis of length {axis.Length():G4}, not 1, also scales and shears (Mitsuba does not normalise the axis, nor does this loader); Mitsuba then turns normals by that matrix, which is not perpendicular to the surface, and this loader does not copy that");
        double radians = angle * Math.PI / 180, s = Math.Sin(radians), c = Math.Cos(radians), k = 1 - c;
        double x = axis.X, y = axis.Y, z = axis.Z;
        // Rows of the matrix acting on column vectors, transposed for System.Numerics's row vectors.
        return Matrix4x4.Transpose(new Matrix4x4(
            (float)(c + x * x * k), (float)(x * y * k - z * s), (float)(x * z * k + y * s), 0,
            (float)(y * x * k + z * s), (float)(c + y * y * k), (float)(y * z * k - x * s), 0,
            (float)(z * x * k - y * s), (float)(z * y * k + x * s), (float)(c + z * z * k), 0,
            0, 0, 0, 1));
    }

    /// <summary>
    /// Mitsuba's <c>lookat</c>: the local +z axis points from <c>origin</c> to <c>target</c>, +y is <c>up</c>
    /// made perpendicular, and +x is Cross(up, forward), the camera's left. Without <c>up</c> (or with a zero
    /// one) Mitsuba takes the first axis of its own basis around the viewing direction: its coordinate_system, the
    /// same construction (Duff et al. 2017, -0 counted as negative) as <see cref="RTTools.Basis"/>.
    /// </summary>
    private static Matrix4x4 LookAt(MitsubaContext context, XElement step)
    {
        context.CheckAttributes(step, "origin", "target", "up");
        Vector3 origin = context.Triple(step, "origin", context.RequireAttribute(step, "origin"));
        Vector3 target = context.Triple(step, "target", context.RequireAttribute(step, "target"));
        Vector3 forward = target - origin;
        if (!(forward.Length() > 0) || !float.IsFinite(forward.Length())) throw context.Error(step, "<lookat> origin and target must be distinct");
        forward = Vector3.Normalize(forward);
        // No up, or an empty one, is Mitsuba's own choice of up (its parser reads up only when the text is not empty).
        string? upText = context.Attribute(step, "up");
        Vector3 up = string.IsNullOrWhiteSpace(upText) ? Vector3.Zero : context.Triple(step, "up", upText);
        if (up == Vector3.Zero) RTTools.Basis(forward, out up, out _);
        Vector3 left = Vector3.Cross(up, forward);
        if (!(left.Length() > 1e-6f * up.Length()) || !float.IsFinite(left.Length()))
            throw context.Error(step, "<lookat> up must not be zero or parallel to the viewing direction");
        left = Vector3.Normalize(left);
        Vector3 trueUp = Vector3.Cross(forward, left);
        return new Matrix4x4(
            left.X, left.Y, left.Z, 0,
            trueUp.X, trueUp.Y, trueUp.Z, 0,
            forward.X, forward.Y, forward.Z, 0,
            origin.X, origin.Y, origin.Z, 1);
    }

    /// <summary>
    /// Sixteen numbers, row by row, of a matrix acting on column vectors (Mitsuba's convention): the transpose of
    /// System.Numerics's. Nine numbers are the 3 x 3 linear part, with no translation.
    /// </summary>
    private static Matrix4x4 Matrix(MitsubaContext context, XElement step)
    {
        context.CheckAttributes(step, "value");
        float[] m = context.Numbers(step, "value", context.RequireAttribute(step, "value"));
        if (m.Length == 9) m = [m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1];
        if (m.Length != 16) throw context.Error(step, $"<matrix> needs 16 numbers (or 9), found {m.Length}");
        return Matrix4x4.Transpose(new Matrix4x4(
            m[0], m[1], m[2], m[3],
            m[4], m[5], m[6], m[7],
            m[8], m[9], m[10], m[11],
            m[12], m[13], m[14], m[15]));
    }
}
