using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics;

namespace PathTracing.Acceleration;

/// <summary>
/// A node of the wide BVH the binary one is collapsed into, <c>W</c> children wide (<see cref="WideNode8"/>,
/// <see cref="WideNode16"/>), as raw memory of 32 W bytes: six planes of W floats (the children's MinX, MinY,
/// MinZ, MaxX, MaxY, MaxZ, one lane per child, so one slab test covers all W boxes), W children, then two
/// masks. A child is a wide node's index (&gt;= 0), or for a leaf (&lt; 0) the bitwise complement of its code:
/// its first 64-byte line among the leaves, times 2, plus 1 for an <see cref="IndexedLeaf"/> (0 for a run of
/// <see cref="PrimitivePacket"/>s). An unused lane's box is +infinity on every side, which a ray of finite length
/// never enters. The leaf mask has a bit per lane whose child is a leaf, so a ray tests the leaves it enters at
/// once and stacks only inner nodes; the child mask a bit per lane that holds a child, so that a ray of infinite
/// length (which meets the +infinity planes at infinity, inside its reach) or with a NaN in it enters no unused lane.
/// </summary>
internal unsafe interface IWideNode
{
    /// <summary>Children per node: 8 (one Vector256 slab test) or 16 (one Vector512 test).</summary>
    static abstract int Width { get; }

    /// <summary>
    /// The slab test of a ray against a node's boxes: a bit per lane whose box the ray enters before
    /// <paramref name="tMax"/>, with the entry distances stored at <paramref name="near"/>.
    /// </summary>
    /// <remarks>
    /// MinNative/MaxNative are the processor's min and max; IEEE min and max add NaN and signed-zero
    /// handling. A NaN (0 * infinity) arises only for a ray that does not move along an axis and lies
    /// exactly on a face of a node's widened box (see <see cref="Bvh.AddWide"/>): such a ray is outside the
    /// true box and cannot hit what is in it, so whether it enters does not matter. (p - O) / D is a
    /// subtraction and then a product: a ray that lies in a box's face gets exactly 0 there, and enters the
    /// box. (A fused p * (1 / D) - O / D rounds O / D first and can miss it.) The exit distance is made
    /// larger by 1 + 2 gamma(3) (Ize, "Robust BVH ray traversal", 2013): (p - O) / D is rounded, and a box of
    /// no thickness (a wall, a floor mesh) otherwise lets rays aimed at its edges slip between the rounded
    /// entry and exit of one slab and miss hits a loop over its triangles finds.
    /// </remarks>
    static abstract uint IntersectBoxes(byte* node, in Bvh.RayLanes r, in Bvh.WideRayLanes w, float tMax, float* near);

    /// <summary>The exit distance's widening, 1 + 2 gamma(3) rounded up.</summary>
    const float Widening = 1.00000036f;

    /// <summary>Bytes of a node <paramref name="width"/> children wide: six planes of floats, the children, two masks, padded to 32 bytes a child.</summary>
    static int Bytes(int width) => 32 * width;

    /// <summary>A node's children, after its six planes.</summary>
    static int* Children(byte* node, int width) => (int*)(node + 24 * width);

    /// <summary>A node's leaf mask, after its children; its child mask follows it.</summary>
    static uint* LeafMask(byte* node, int width) => (uint*)(Children(node, width) + width);

    /// <summary>A node's child mask, after its leaf mask.</summary>
    static uint* ChildMask(byte* node, int width) => LeafMask(node, width) + 1;
}

/// <summary>Eight children per node, 256 bytes (four cache lines): the node for processors without 512-bit vectors.</summary>
internal unsafe struct WideNode8 : IWideNode
{
    public static int Width => 8;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static uint IntersectBoxes(byte* node, in Bvh.RayLanes r, in Bvh.WideRayLanes w, float tMax, float* near)
    {
        var planes = (Vector256<float>*)node;
        Vector256<float> tx1 = (planes[0] - r.OX) * r.IDX, tx2 = (planes[3] - r.OX) * r.IDX;
        Vector256<float> n = Vector256.MinNative(tx1, tx2), f = Vector256.MaxNative(tx1, tx2);
        Vector256<float> ty1 = (planes[1] - r.OY) * r.IDY, ty2 = (planes[4] - r.OY) * r.IDY;
        n = Vector256.MaxNative(n, Vector256.MinNative(ty1, ty2));
        f = Vector256.MinNative(f, Vector256.MaxNative(ty1, ty2));
        Vector256<float> tz1 = (planes[2] - r.OZ) * r.IDZ, tz2 = (planes[5] - r.OZ) * r.IDZ;
        n = Vector256.MaxNative(n, Vector256.MinNative(tz1, tz2));
        f = Vector256.MinNative(f, Vector256.MaxNative(tz1, tz2));
        n = Vector256.MaxNative(n, Vector256<float>.Zero);
        f = Vector256.MinNative(f * Vector256.Create(IWideNode.Widening), Vector256.Create(tMax));
        n.Store(near);
        return Vector256.LessThanOrEqual(n, f).ExtractMostSignificantBits() & *IWideNode.ChildMask(node, Width);
    }
}

/// <summary>
/// Sixteen children per node, 512 bytes, where 512-bit vectors are fast: one slab test covers twice the boxes
/// in about the same time, and a ray crosses fewer levels (on the 128,000-triangle mesh of the benchmarks, 7% to 22%
/// more incoherent rays per second in alternating runs).
/// </summary>
internal unsafe struct WideNode16 : IWideNode
{
    public static int Width => 16;

    /// <summary>
    /// Below about a thousand primitives the 8-wide tree was as fast or faster (6% on the Cornell box's few
    /// dozen, which fit in one 16-wide node whose leaves a ray then all tests): the wide node pays in deep trees.
    /// </summary>
    public const int MinimumPrimitives = 1024;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static uint IntersectBoxes(byte* node, in Bvh.RayLanes r, in Bvh.WideRayLanes w, float tMax, float* near)
    {
        var planes = (Vector512<float>*)node;
        Vector512<float> ox = w.OX, oy = w.OY, oz = w.OZ, idx = w.IDX, idy = w.IDY, idz = w.IDZ;
        Vector512<float> tx1 = (planes[0] - ox) * idx, tx2 = (planes[3] - ox) * idx;
        Vector512<float> n = Vector512.MinNative(tx1, tx2), f = Vector512.MaxNative(tx1, tx2);
        Vector512<float> ty1 = (planes[1] - oy) * idy, ty2 = (planes[4] - oy) * idy;
        n = Vector512.MaxNative(n, Vector512.MinNative(ty1, ty2));
        f = Vector512.MinNative(f, Vector512.MaxNative(ty1, ty2));
        Vector512<float> tz1 = (planes[2] - oz) * idz, tz2 = (planes[5] - oz) * idz;
        n = Vector512.MaxNative(n, Vector512.MinNative(tz1, tz2));
        f = Vector512.MinNative(f, Vector512.MaxNative(tz1, tz2));
        n = Vector512.MaxNative(n, Vector512<float>.Zero);
        f = Vector512.MinNative(f * Vector512.Create(IWideNode.Widening), Vector512.Create(tMax));
        n.Store(near);
        return (uint)Vector512.LessThanOrEqual(n, f).ExtractMostSignificantBits() & *IWideNode.ChildMask(node, Width);
    }
}
