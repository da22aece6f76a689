using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Runtime.Intrinsics;
using System.Runtime.Intrinsics.X86;

namespace PathTracing.Acceleration;

/// <summary>
/// Up to sixteen triangles of a mesh stored on their shared corners: the leaf's distinct corners (at most
/// sixteen, one per lane of <see cref="X"/>, <see cref="Y"/>, <see cref="Z"/>) and, per triangle, which three
/// of them it joins. A mesh's neighbouring triangles share most corners, so this holds up to twice a
/// <see cref="PrimitivePacket"/>'s triangles in four cache lines instead of five: the benchmarks' 128k-triangle
/// mesh's tree takes 3.4 MB instead of 6.2, and more of it stays in the cache. The test (Vector512) gathers each lane's
/// corners with one permute per coordinate, forms the edges, and then runs <see cref="Primitive.Intersect"/>'s
/// arithmetic lane by lane. An unused lane joins corner 0 three times: zero edges, which the test rejects.
/// </summary>
[StructLayout(LayoutKind.Sequential, Size = 256)]
internal struct IndexedLeaf
{
    public const int Width = 16;

    public Vector512<float> X, Y, Z;
    /// <summary>Per lane, the corner slots of the triangle's A, A + E1 and A + E2.</summary>
    public Vector128<byte> CornerA, CornerB, CornerC;
    /// <summary>The leaf-order index of lane 0's primitive (lane i holds <c>First + i</c>).</summary>
    public int First;

    /// <summary>Whether this processor has the 512-bit permutes the test needs.</summary>
    public static bool IsSupported => Avx512F.IsSupported && Vector512.IsHardwareAccelerated;

    /// <summary>
    /// A triangle's other two corners, A + E1 and A + E2, and whether they give its edges back exactly, so that a
    /// test that forms the edges from the corners computes what one reading the edges does.
    /// </summary>
    /// <remarks>
    /// "Exactly" as values, not bits: +0 and -0 are the same corner and the same edge component (OBJ exporters
    /// write -0.000000). A zero's sign changes only results that are themselves zero, which both tests treat alike:
    /// u or v of ±0 pass the same comparisons, and a distance of ±0 is a miss. A NaN equals nothing, so a
    /// triangle with one stays in a packet.
    /// </remarks>
    public static bool Corners(in Primitive p, out Vector3 b, out Vector3 c)
    {
        b = p.A + p.E1;
        c = p.A + p.E2;
        return b - p.A == p.E1 && c - p.A == p.E2;
    }

    /// <summary>The slot of <paramref name="corner"/> among the first <paramref name="used"/>, added if new; -1 when all sixteen are taken by others.</summary>
    public static int Slot(Span<Vector3> corners, ref int used, Vector3 corner)
    {
        for (int i = 0; i < used; i++)
            if (corners[i] == corner) return i;
        if (used == Width) return -1;
        corners[used] = corner;
        return used++;
    }

    /// <summary>Adds <paramref name="corner"/> to the distinct corners if it is new; false when there would be more than sixteen.</summary>
    public static bool AddCorner(Span<Vector3> corners, ref int used, Vector3 corner) => Slot(corners, ref used, corner) >= 0;
}

internal sealed unsafe partial class Bvh
{
    /// <summary>Whether binary node <paramref name="n"/> is a leaf stored as an <see cref="IndexedLeaf"/>.</summary>
    private bool IsIndexed(int n) => useIndexed && indexedLeaf[n];

    /// <summary>Writes a leaf that <see cref="IsIndexable"/> accepted as one <see cref="IndexedLeaf"/>; returns its code (<see cref="LeafCode"/>).</summary>
    private int AddIndexedLeaf(in BvhNode node)
    {
        IndexedLeaf leaf = default;
        leaf.First = node.LeftFirst;
        Span<Vector3> corners = stackalloc Vector3[IndexedLeaf.Width];
        byte* slots = stackalloc byte[3 * IndexedLeaf.Width];
        new Span<byte>(slots, 3 * IndexedLeaf.Width).Clear();
        int used = 0;
        for (int lane = 0; lane < node.Count; lane++)
        {
            ref Primitive p = ref Primitives[node.LeftFirst + lane];
            IndexedLeaf.Corners(in p, out Vector3 b, out Vector3 c);
            // IsIndexable has counted these corners: each finds a slot.
            slots[lane] = checked((byte)IndexedLeaf.Slot(corners, ref used, p.A));
            slots[IndexedLeaf.Width + lane] = checked((byte)IndexedLeaf.Slot(corners, ref used, b));
            slots[2 * IndexedLeaf.Width + lane] = checked((byte)IndexedLeaf.Slot(corners, ref used, c));
        }
        float* xyz = (float*)&leaf;
        for (int i = 0; i < used; i++)
            (xyz[i], xyz[IndexedLeaf.Width + i], xyz[2 * IndexedLeaf.Width + i]) = (corners[i].X, corners[i].Y, corners[i].Z);
        leaf.CornerA = Vector128.Load(slots);
        leaf.CornerB = Vector128.Load(slots + IndexedLeaf.Width);
        leaf.CornerC = Vector128.Load(slots + 2 * IndexedLeaf.Width);
        int line = leafLines;
        *(IndexedLeaf*)(leaves + (long)line * 64) = leaf;
        leafLines += sizeof(IndexedLeaf) / 64;
        indexedCount++;
        return LeafCode(line, indexed: true);
    }

    /// <summary>
    /// Each of the sixteen lanes' distance (+infinity where missed), with <see cref="IntersectPacket"/>'s
    /// arithmetic on the edges formed from the corners (the same values as the stored edges, see
    /// <see cref="IndexedLeaf.Corners"/>).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector512<float> IntersectIndexed(IndexedLeaf* leaf, in WideRayLanes r, out Vector512<float> u, out Vector512<float> v)
    {
        Vector512<int> ia = Avx512F.ConvertToVector512Int32(leaf->CornerA), ib = Avx512F.ConvertToVector512Int32(leaf->CornerB), ic = Avx512F.ConvertToVector512Int32(leaf->CornerC);
        Vector512<float> x = leaf->X, y = leaf->Y, z = leaf->Z;
        Vector512<float> ax = Avx512F.PermuteVar16x32(x, ia), ay = Avx512F.PermuteVar16x32(y, ia), az = Avx512F.PermuteVar16x32(z, ia);
        Vector512<float> e1x = Avx512F.PermuteVar16x32(x, ib) - ax, e1y = Avx512F.PermuteVar16x32(y, ib) - ay, e1z = Avx512F.PermuteVar16x32(z, ib) - az;
        Vector512<float> e2x = Avx512F.PermuteVar16x32(x, ic) - ax, e2y = Avx512F.PermuteVar16x32(y, ic) - ay, e2z = Avx512F.PermuteVar16x32(z, ic) - az;
        Vector512<float> dx = r.DX, dy = r.DY, dz = r.DZ;
        Vector512<float> px = dy * e2z - dz * e2y, py = dz * e2x - dx * e2z, pz = dx * e2y - dy * e2x;
        Vector512<float> det = e1x * px + e1y * py + e1z * pz;
        Vector512<float> inv = Vector512<float>.One / det;
        Vector512<float> tx = r.OX - ax, ty = r.OY - ay, tz = r.OZ - az;
        u = (tx * px + ty * py + tz * pz) * inv;
        Vector512<float> qx = ty * e1z - tz * e1y, qy = tz * e1x - tx * e1z, qz = tx * e1y - ty * e1x;
        v = (dx * qx + dy * qy + dz * qz) * inv;
        Vector512<float> t = (e2x * qx + e2y * qy + e2z * qz) * inv;
        Vector512<float> one = Vector512<float>.One, zero = Vector512<float>.Zero;
        Vector512<float> hit = Vector512.GreaterThanOrEqual(Vector512.Abs(det), Vector512.Create(1e-12f))
            & Vector512.GreaterThanOrEqual(u, zero) & Vector512.LessThanOrEqual(u, one)
            & Vector512.GreaterThanOrEqual(v, zero) & Vector512.LessThanOrEqual(u + v, one)
            & Vector512.GreaterThan(t, zero);
        return Vector512.ConditionalSelect(hit, t, Vector512.Create(float.PositiveInfinity));
    }

    /// <summary>
    /// Tests an indexed leaf, keeping each lane's nearest hit in <paramref name="best"/>: the sixteen lanes fold to
    /// eight, lane i against lane i + 8 (the lower on a tie). Which of two hits at exactly the same distance is
    /// reported is left open, here as between packets: either is a right answer.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void IntersectIndexedLeaf(IndexedLeaf* leaf, in WideRayLanes lanes, ref Hit best)
    {
        Vector512<float> t = IntersectIndexed(leaf, in lanes, out Vector512<float> u, out Vector512<float> v);
        Vector256<float> tLow = t.GetLower(), tHigh = t.GetUpper();
        Vector256<float> upper = Vector256.LessThan(tHigh, tLow);
        Vector256<float> t8 = Vector256.ConditionalSelect(upper, tHigh, tLow);
        Vector256<float> nearer = Vector256.LessThan(t8, best.T);
        Vector256<int> prim = Vector256.Create(leaf->First) + Vector256.Create(0, 1, 2, 3, 4, 5, 6, 7) + (upper.AsInt32() & Vector256.Create(IndexedLeaf.Width / 2));
        best.T = Vector256.ConditionalSelect(nearer, t8, best.T);
        best.U = Vector256.ConditionalSelect(nearer, Vector256.ConditionalSelect(upper, u.GetUpper(), u.GetLower()), best.U);
        best.V = Vector256.ConditionalSelect(nearer, Vector256.ConditionalSelect(upper, v.GetUpper(), v.GetLower()), best.V);
        best.Prim = Vector256.ConditionalSelect(nearer.AsInt32(), prim, best.Prim);
    }

    /// <summary>True when some triangle of the indexed leaf lies on the ray nearer than <paramref name="tMax"/>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static bool OccludesIndexedLeaf(IndexedLeaf* leaf, in WideRayLanes lanes, float tMax) =>
        Vector512.LessThan(IntersectIndexed(leaf, in lanes, out _, out _), Vector512.Create(tMax)).ExtractMostSignificantBits() != 0;
}
