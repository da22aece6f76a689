using System.Numerics;
using PathTracing.Acceleration;

namespace PathTracing;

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
