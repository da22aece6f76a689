using System.Numerics;
using PathTracing.Acceleration;

namespace PathTracing;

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
