using System.Numerics;
using System.Runtime.CompilerServices;

namespace PathTracing.Acceleration;

/// <summary>The kinds of bounded primitive the BVH holds.</summary>
internal enum PrimitiveKind : byte
{
    Triangle,
    Quad,
    Sphere,
}

/// <summary>
/// The part of a primitive the intersection loop reads, kept small for the cache. Triangles and quads
/// (parallelograms) are a corner <see cref="A"/> and two edges; a triangle's points are A + u E1 + v E2
/// with u, v &gt;= 0 and u + v &lt;= 1, a quad's the same with u, v in [0, 1]. A sphere is its centre
/// <see cref="A"/> and the square of its radius.
/// </summary>
internal struct Primitive
{
    public Vector3 A;
    public Vector3 E1;
    public Vector3 E2;
    public float RadiusSquared;
    public PrimitiveKind Kind;

    public static Primitive Triangle(Vector3 v0, Vector3 v1, Vector3 v2) =>
        new() { A = v0, E1 = v1 - v0, E2 = v2 - v0, Kind = PrimitiveKind.Triangle };

    public static Primitive Quad(Vector3 corner, Vector3 u, Vector3 v) =>
        new() { A = corner, E1 = u, E2 = v, Kind = PrimitiveKind.Quad };

    public static Primitive Sphere(Vector3 center, float radius) =>
        new() { A = center, RadiusSquared = radius * radius, Kind = PrimitiveKind.Sphere };

    /// <summary>Distance along the ray to this primitive if it is nearer than <paramref name="tMax"/>, else +infinity.</summary>
    /// <remarks>
    /// Written out in scalar arithmetic: on the machines this was measured on, System.Numerics' Cross and
    /// Dot on Vector3 made this test four times slower (the BenchmarkDotNet project measures it).
    /// </remarks>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public readonly float Intersect(in Vector3 O, in Vector3 D, float tMax, out float u, out float v)
    {
        u = v = 0;
        if (Kind == PrimitiveKind.Sphere) return IntersectSphere(in O, in D, tMax);
        // Moeller-Trumbore, shared by triangles and parallelograms.
        float px = D.Y * E2.Z - D.Z * E2.Y, py = D.Z * E2.X - D.X * E2.Z, pz = D.X * E2.Y - D.Y * E2.X;
        float det = E1.X * px + E1.Y * py + E1.Z * pz;
        if (MathF.Abs(det) < 1e-12f) return float.PositiveInfinity;
        float inv = 1f / det;
        float tx = O.X - A.X, ty = O.Y - A.Y, tz = O.Z - A.Z;
        u = (tx * px + ty * py + tz * pz) * inv;
        if (u < 0f || u > 1f) return float.PositiveInfinity;
        float qx = ty * E1.Z - tz * E1.Y, qy = tz * E1.X - tx * E1.Z, qz = tx * E1.Y - ty * E1.X;
        v = (D.X * qx + D.Y * qy + D.Z * qz) * inv;
        if (v < 0f || (Kind == PrimitiveKind.Triangle ? u + v > 1f : v > 1f)) return float.PositiveInfinity;
        float t = (E2.X * qx + E2.Y * qy + E2.Z * qz) * inv;
        return t > 0f && t < tMax ? t : float.PositiveInfinity;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private readonly float IntersectSphere(in Vector3 O, in Vector3 D, float tMax)
    {
        float ox = A.X - O.X, oy = A.Y - O.Y, oz = A.Z - O.Z;
        float b = ox * D.X + oy * D.Y + oz * D.Z;
        // Distance from the centre to the ray's line, computed this way for precision far from the sphere.
        float qx = ox - b * D.X, qy = oy - b * D.Y, qz = oz - b * D.Z;
        float h = RadiusSquared - (qx * qx + qy * qy + qz * qz);
        if (h < 0f) return float.PositiveInfinity;
        h = MathF.Sqrt(h);
        float t = b - h;
        if (t > 0f && t < tMax) return t;
        t = b + h;
        return t > 0f && t < tMax ? t : float.PositiveInfinity;
    }

    public readonly void Bounds(out Vector3 min, out Vector3 max)
    {
        if (Kind == PrimitiveKind.Sphere)
        {
            Vector3 r = new(MathF.Sqrt(RadiusSquared));
            min = A - r;
            max = A + r;
            return;
        }
        Vector3 b = A + E1, c = A + E2;
        min = Vector3.Min(A, Vector3.Min(b, c));
        max = Vector3.Max(A, Vector3.Max(b, c));
        if (Kind == PrimitiveKind.Quad)
        {
            Vector3 d = A + E1 + E2;
            min = Vector3.Min(min, d);
            max = Vector3.Max(max, d);
        }
    }

    /// <summary>Surface area, for light sampling.</summary>
    public readonly float Area => Kind switch
    {
        PrimitiveKind.Sphere => 4f * MathF.PI * RadiusSquared,
        PrimitiveKind.Quad => Vector3.Cross(E1, E2).Length(),
        _ => 0.5f * Vector3.Cross(E1, E2).Length(),
    };
}

/// <summary>The part of a primitive read once per hit, not per candidate.</summary>
internal struct PrimitiveInfo
{
    public int ObjIdx;
    public int Material;
    /// <summary>Unit geometric normal of a flat primitive (the front side).</summary>
    public Vector3 Normal;
    /// <summary>Index of three per-corner shading normals in the scene's normal array, or -1.</summary>
    public int CornerNormals;
    /// <summary>The primitive's kind, here too, so that a hit on a flat primitive needs no second record.</summary>
    public PrimitiveKind Kind;
    /// <summary>A sphere whose front is its inside (Mitsuba's <c>flip_normals</c>): its normals point to the centre.</summary>
    public bool Inward;
}
