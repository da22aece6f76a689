using System.Numerics;
using PathTracing.Acceleration;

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

/// <summary>Collects the primitives of one shape.</summary>
internal sealed class PrimitiveSink
{
    internal readonly List<Primitive> Primitives = new();
    internal readonly List<PrimitiveInfo> Infos = new();
    internal readonly List<Vector3> CornerNormals = new();
    internal readonly List<(Vector3 N, float d, int objIdx, int material)> Planes = new();
    internal int ObjIdx;
    internal int Material;

    internal void Add(Primitive p, Vector3 normal, ReadOnlySpan<Vector3> cornerNormals = default, bool inward = false)
    {
        int corner = -1;
        if (cornerNormals.Length == 3)
        {
            corner = CornerNormals.Count;
            foreach (Vector3 n in cornerNormals) CornerNormals.Add(n);
        }
        Primitives.Add(p);
        Infos.Add(new PrimitiveInfo { ObjIdx = ObjIdx, Material = Material, Normal = normal, CornerNormals = corner, Inward = inward });
    }
}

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

/// <summary>
/// A triangle mesh: positions, three indices per triangle, and optionally one normal per vertex
/// (interpolated across each triangle). Without normals, or with <see cref="FaceNormals"/>, each
/// triangle is flat.
/// </summary>
public sealed class Mesh : Shape
{
    public IReadOnlyList<Vector3> Positions { get; }
    public IReadOnlyList<int> Indices { get; }
    public IReadOnlyList<Vector3>? Normals { get; }
    public bool FaceNormals { get; }
    public string Name { get; }

    public Mesh(IReadOnlyList<Vector3> positions, IReadOnlyList<int> indices, IReadOnlyList<Vector3>? normals = null,
        bool faceNormals = false, string name = "mesh")
    {
        if (indices.Count % 3 != 0) throw new ArgumentException($"{name}: index count {indices.Count} is not a multiple of 3");
        if (normals is not null && normals.Count != positions.Count)
            throw new ArgumentException($"{name}: {normals.Count} normals for {positions.Count} vertices");
        Positions = positions;
        Indices = indices;
        Normals = normals;
        FaceNormals = faceNormals;
        Name = name;
    }

    public int TriangleCount => Indices.Count / 3;

    /// <summary>The same mesh with positions moved by <paramref name="toWorld"/> and normals by its inverse transpose.</summary>
    public Mesh Transformed(Matrix4x4 toWorld)
    {
        var p = new Vector3[Positions.Count];
        for (int i = 0; i < p.Length; i++) p[i] = Vector3.Transform(Positions[i], toWorld);
        Vector3[]? n = null;
        if (Normals is not null)
        {
            Matrix4x4.Invert(toWorld, out Matrix4x4 inverse);
            Matrix4x4 normalMatrix = Matrix4x4.Transpose(inverse);
            n = new Vector3[Normals.Count];
            for (int i = 0; i < n.Length; i++) n[i] = Vector3.Normalize(Vector3.TransformNormal(Normals[i], normalMatrix));
        }
        // A mirroring transform turns the winding around; swap two corners so fronts stay fronts.
        IReadOnlyList<int> indices = toWorld.GetDeterminant() < 0 ? ReversedWinding() : Indices;
        return new Mesh(p, indices, n, FaceNormals, Name);
    }

    /// <summary>The same mesh facing the other way (Mitsuba's <c>flip_normals</c>): every triangle's winding and every vertex normal turned around.</summary>
    public Mesh Flipped() => new(Positions, ReversedWinding(), Normals?.Select(v => -v).ToArray(), FaceNormals, Name);

    /// <summary>The indices with two corners of every triangle swapped: each triangle wound, and so facing, the other way.</summary>
    private int[] ReversedWinding()
    {
        var indices = new int[Indices.Count];
        for (int i = 0; i < indices.Length; i += 3) (indices[i], indices[i + 1], indices[i + 2]) = (Indices[i], Indices[i + 2], Indices[i + 1]);
        return indices;
    }

    internal override void AppendTo(PrimitiveSink sink)
    {
        bool smooth = Normals is not null && !FaceNormals;
        Span<Vector3> corners = stackalloc Vector3[3];
        for (int i = 0; i < Positions.Count; i++) RequireFinite(Positions[i], $"vertex {i}", this);
        for (int tri = 0; tri < TriangleCount; tri++)
        {
            int i0 = Indices[3 * tri], i1 = Indices[3 * tri + 1], i2 = Indices[3 * tri + 2];
            if ((uint)i0 >= Positions.Count || (uint)i1 >= Positions.Count || (uint)i2 >= Positions.Count)
                throw new ArgumentException($"{this}: triangle {tri} refers to a vertex outside 0..{Positions.Count - 1}");
            Vector3 v0 = Positions[i0], v1 = Positions[i1], v2 = Positions[i2];
            Vector3 n = Vector3.Cross(v1 - v0, v2 - v0);
            float length = n.Length();
            if (!(length > 1e-20f)) continue; // Degenerate triangles cover no area: nothing to hit or sample.
            n /= length;
            if (smooth)
            {
                corners[0] = Normals![i0];
                corners[1] = Normals[i1];
                corners[2] = Normals[i2];
                sink.Add(Primitive.Triangle(v0, v1, v2), n, corners);
            }
            else
            {
                sink.Add(Primitive.Triangle(v0, v1, v2), n);
            }
        }
    }

    public override string ToString() => $"mesh '{Name}' ({TriangleCount} triangles)";
}
