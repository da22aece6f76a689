using System.Diagnostics;
using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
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

/// <summary>
/// Up to eight primitives of a leaf side by side, one per lane, so one SIMD test covers all eight:
/// <see cref="Primitive"/>'s layout turned on its side. A flat packet holds triangles and quads, corner A
/// and edges E1, E2, tested by Moeller-Trumbore; an unused lane has zero edges, which the test rejects
/// (zero determinant). A sphere packet (<see cref="Spheres"/>) holds centres in A and squared radii in
/// E1X; an unused lane has radius squared -1, which no ray meets. 320 bytes.
/// </summary>
[StructLayout(LayoutKind.Sequential, Size = 320)]
internal struct PrimitivePacket
{
    public const int Width = 8;

    public Vector256<float> AX, AY, AZ, E1X, E1Y, E1Z, E2X, E2Y, E2Z;
    /// <summary>The leaf-order index of lane 0's primitive (lane i holds <c>First + i</c>).</summary>
    public int First;
    /// <summary>Bits 0-7: lanes holding a quad (tested with v &lt;= 1, not u + v &lt;= 1); <see cref="Spheres"/>; <see cref="MoreFollows"/>.</summary>
    public int Flags;

    /// <summary>Set on a packet of spheres.</summary>
    public const int Spheres = 1 << 8;
    /// <summary>Set when the leaf goes on in the next packet (only leaves of more than eight primitives, which only degenerate input makes).</summary>
    public const int MoreFollows = 1 << 9;
}

internal sealed unsafe partial class Bvh
{
    /// <summary>
    /// Deep enough for any wide tree collapsed from a binary tree of depth at most <see cref="StackSize"/>:
    /// each level leaves at most W - 1 siblings on the stack.
    /// </summary>
    private static int WideStackSize<TNode>() where TNode : IWideNode => (TNode.Width - 1) * StackSize + TNode.Width;

    // The wide tree (root first) and the leaves' packets, in arrays the garbage collector never moves
    // (the pinned object heap), read through pointers aligned to the cache line. The arrays are kept
    // only so that the memory lives as long as this BVH.
    private byte[] wideMemory = [], leafMemory = [];
    private byte* wideNodes;
    /// <summary>The leaves, <see cref="PrimitivePacket"/>s and <see cref="IndexedLeaf"/>s, in 64-byte lines (see <see cref="LeafCode"/>).</summary>
    private byte* leaves;
    private int leafLines, packetCount, indexedCount;

    /// <summary>A leaf's code, whose complement its parent's child slot holds: its first line among the leaves, times 2, plus 1 for an indexed leaf.</summary>
    private static int LeafCode(int line, bool indexed) => 2 * line + (indexed ? 1 : 0);

    /// <summary>Where the leaf of <paramref name="code"/> (see <see cref="LeafCode"/>) starts, and whether it is an <see cref="IndexedLeaf"/>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static byte* LeafAt(byte* leaves, int code, out bool indexed)
    {
        indexed = (code & 1) != 0;
        return leaves + (nint)(code >> 1) * 64;
    }

    /// <summary>Children per wide node: <see cref="WideNode16"/>'s 16 where 512-bit vectors are fast, else <see cref="WideNode8"/>'s 8.</summary>
    internal int NodeWidth { get; }

    /// <summary>
    /// The node width that traverses fastest here: 16 for a tree of at least <see cref="WideNode16.MinimumPrimitives"/>
    /// primitives where 512-bit vectors are fast, else 8.
    /// </summary>
    internal static int DefaultNodeWidth(int primitiveCount) =>
        Vector512.IsHardwareAccelerated && primitiveCount >= WideNode16.MinimumPrimitives ? WideNode16.Width : WideNode8.Width;

    /// <summary>Bytes per wide node (see <see cref="IWideNode"/>).</summary>
    private int NodeBytes => IWideNode.Bytes(NodeWidth);

    /// <summary>Number of wide nodes.</summary>
    internal int WideNodeCount { get; private set; }

    /// <summary>Number of primitive packets in the leaves.</summary>
    internal int PacketCount => packetCount;

    /// <summary>Number of indexed leaves.</summary>
    internal int IndexedLeafCount => indexedCount;

    /// <summary>Bytes of the wide nodes and leaves, what a ray's traversal reads.</summary>
    internal long TraversalBytes => (long)WideNodeCount * NodeBytes + (long)leafLines * 64;

    /// <summary>
    /// Collapses the binary tree into wide nodes of up to <see cref="NodeWidth"/> children, choosing for each
    /// binary node which of its descendants become the wide node's children by the surface area heuristic (see
    /// <see cref="PlanCollapse"/>). A ray then tests 8 or 16 boxes with one slab test instead of two with two.
    /// Each binary leaf becomes an <see cref="IndexedLeaf"/> or one packet (or a run of them), laid out in the order
    /// the collapse meets them.
    /// </summary>
    private void BuildWide()
    {
        // Sized exactly before they are filled: the wide nodes by the collapse plan, and the leaves at four lines
        // per indexed leaf and five per packet, one packet per eight flat primitives and one per eight spheres.
        long linesNeeded = 0;
        for (int i = 0; i < NodeCount; i++)
        {
            ref BvhNode node = ref Nodes[i];
            if (!node.IsLeaf) continue;
            if (IsIndexed(i))
            {
                linesNeeded += sizeof(IndexedLeaf) / 64;
                continue;
            }
            int spheres = 0;
            for (int p = node.LeftFirst; p < node.LeftFirst + node.Count; p++)
                if (Primitives[p].Kind == PrimitiveKind.Sphere) spheres++;
            linesNeeded += (Packets(node.Count - spheres) + Packets(spheres)) * (sizeof(PrimitivePacket) / 64);
        }
        if (Primitives.Length > 0) PlanCollapse();
        wideNodes = Allocate((long)(Primitives.Length > 0 ? CountWide(0) : 1) * NodeBytes, "wide nodes", out wideMemory);
        leaves = Allocate(linesNeeded * 64, "leaves", out leafMemory);
        if (Primitives.Length > 0) AddWide(0);
        collapseCost = [];
        collapseSplit = collapseOwnSplit = [];
    }

    // The collapse plan, per binary node n and number of slots k = 1..W (index W n + k - 1, W the node width):
    // the least SAH cost of the subtree of n in at most k child slots of a wide node, and how: -1 as one slot (a
    // leaf, or a wide node of its own), j > 0 as j slots for the left child's subtree and k - j for the right's.
    // And per inner node, how the W slots of the wide node made for it are shared between its two children.
    private float[] collapseCost = [];
    private sbyte[] collapseSplit = [], collapseOwnSplit = [];

    /// <summary>
    /// The surface area heuristic's best collapse, by dynamic programming from the leaves up (after Ylitie,
    /// Karras and Laine, "Efficient incoherent ray traversal on GPUs through compressed wide BVHs", 2017,
    /// without their re-splitting of leaves). A child slot is a leaf, tested when the ray enters its box
    /// (cost: its tests, <see cref="LeafTests"/>, times <see cref="IntersectionCost"/>, times its box's area), or a wide node, whose own
    /// box test costs <see cref="TraversalCost"/> times its area plus the best use of its W slots. Opening
    /// the largest child first, as before, left half the slots empty near the leaves: twice the nodes.
    /// </summary>
    private void PlanCollapse()
    {
        int W = NodeWidth;
        long planSize = (long)W * NodeCount;
        if (planSize > Array.MaxLength)
            throw new InvalidOperationException($"the scene is too large for one BVH: collapsing its {NodeCount:N0} nodes would need {planSize:N0} entries, more than an array may hold");
        collapseCost = GC.AllocateUninitializedArray<float>((int)planSize);
        collapseSplit = GC.AllocateUninitializedArray<sbyte>((int)planSize);
        collapseOwnSplit = GC.AllocateUninitializedArray<sbyte>(NodeCount);
        // Children are made after their parents, so from the last node back every child is planned first.
        for (int n = NodeCount - 1; n >= 0; n--)
        {
            ref BvhNode node = ref Nodes[n];
            float area = HalfArea(node.Min.AsVector128(), node.Max.AsVector128());
            int o = W * n;
            if (node.IsLeaf)
            {
                float leafCost = IntersectionCost * LeafTests(node.Count, IsIndexed(n)) * area;
                for (int k = 0; k < W; k++)
                {
                    collapseCost[o + k] = leafCost;
                    collapseSplit[o + k] = -1;
                }
                continue;
            }
            int l = W * node.LeftFirst, r = W * (node.LeftFirst + 1);
            // As a wide node of its own: its box test, then its W slots shared between the two children.
            // (The first share stands when every cost is infinite: boxes whose area overflows a float.)
            float own = float.PositiveInfinity;
            collapseOwnSplit[n] = 1;
            for (int j = 1; j < W; j++)
            {
                float cost = collapseCost[l + j - 1] + collapseCost[r + W - j - 1];
                if (cost < own)
                {
                    own = cost;
                    collapseOwnSplit[n] = (sbyte)j;
                }
            }
            own += TraversalCost * area;
            collapseCost[o] = own;
            collapseSplit[o] = -1;
            for (int k = 2; k <= W; k++)
            {
                float best = own;
                sbyte how = -1;
                for (int j = 1; j < k; j++)
                {
                    float cost = collapseCost[l + j - 1] + collapseCost[r + k - j - 1];
                    if (cost < best)
                    {
                        best = cost;
                        how = (sbyte)j;
                    }
                }
                collapseCost[o + k - 1] = best;
                collapseSplit[o + k - 1] = how;
            }
        }
    }

    /// <summary>How many wide nodes the plan makes for the subtree of binary node <paramref name="binaryIndex"/>.</summary>
    private int CountWide(int binaryIndex)
    {
        Span<int> slots = stackalloc int[NodeWidth];
        int count = Slots(binaryIndex, slots), wide = 1;
        for (int i = 0; i < count; i++)
            if (!Nodes[slots[i]].IsLeaf) wide += CountWide(slots[i]);
        return wide;
    }

    /// <summary>The binary nodes that become the children of the wide node made for binary node <paramref name="binaryIndex"/>.</summary>
    private int Slots(int binaryIndex, Span<int> slots)
    {
        int count = 0;
        if (Nodes[binaryIndex].IsLeaf) slots[count++] = binaryIndex;
        else
        {
            int left = collapseOwnSplit[binaryIndex];
            CollectSlots(Nodes[binaryIndex].LeftFirst, left, slots, ref count);
            CollectSlots(Nodes[binaryIndex].LeftFirst + 1, NodeWidth - left, slots, ref count);
        }
        return count;
    }

    /// <summary>The children of a wide node for binary node <paramref name="n"/> given <paramref name="k"/> slots, by the plan.</summary>
    private void CollectSlots(int n, int k, Span<int> slots, ref int count)
    {
        sbyte how = collapseSplit[NodeWidth * n + k - 1];
        if (how < 0)
        {
            slots[count++] = n;
            return;
        }
        CollectSlots(Nodes[n].LeftFirst, how, slots, ref count);
        CollectSlots(Nodes[n].LeftFirst + 1, k - how, slots, ref count);
    }

    /// <summary>Pinned memory of <paramref name="size"/> bytes for the tree's <paramref name="what"/>, aligned to 128 bytes.</summary>
    private static byte* Allocate(long size, string what, out byte[] memory)
    {
        const int Alignment = 128;
        long bytes = size + Alignment;
        if (bytes > Array.MaxLength)
            throw new InvalidOperationException($"the scene is too large for one BVH: its {what} would take {bytes / (1L << 30)} GiB, more than an array may hold");
        memory = GC.AllocateUninitializedArray<byte>((int)bytes, pinned: true);
        nuint start = (nuint)Unsafe.AsPointer(ref MemoryMarshal.GetArrayDataReference(memory));
        return (byte*)((start + Alignment - 1) & ~(nuint)(Alignment - 1));
    }

    private int AddWide(int binaryIndex)
    {
        Span<int> open = stackalloc int[NodeWidth];
        int count = Slots(binaryIndex, open);
        int index = WideNodeCount++;
        int W = NodeWidth;
        byte* node = wideNodes + (long)index * NodeBytes;
        new Span<byte>(node, NodeBytes).Clear();
        float* box = (float*)node;
        for (int i = 0; i < 6 * W; i++) box[i] = float.PositiveInfinity;
        for (int i = 0; i < count; i++)
        {
            ref BvhNode c = ref Nodes[open[i]];
            // One float step outward on every side, so that a ray lying exactly in a face of the true box is
            // strictly inside this one. Along an axis the ray does not move (1 / D infinite) its slab is then
            // (-infinity, infinity), where the true face would give 0 * infinity = NaN and, on a min face, a miss.
            (box[i], box[W + i], box[2 * W + i]) = (MathF.BitDecrement(c.Min.X), MathF.BitDecrement(c.Min.Y), MathF.BitDecrement(c.Min.Z));
            (box[3 * W + i], box[4 * W + i], box[5 * W + i]) = (MathF.BitIncrement(c.Max.X), MathF.BitIncrement(c.Max.Y), MathF.BitIncrement(c.Max.Z));
        }
        int* children = IWideNode.Children(node, W);
        uint* leafMask = IWideNode.LeafMask(node, W), childMask = IWideNode.ChildMask(node, W);
        for (int i = 0; i < count; i++)
        {
            if (Nodes[open[i]].IsLeaf)
            {
                children[i] = ~(IsIndexed(open[i]) ? AddIndexedLeaf(in Nodes[open[i]]) : AddPackets(in Nodes[open[i]]));
                *leafMask |= 1u << i;
            }
            else children[i] = AddWide(open[i]);
            *childMask |= 1u << i;
        }
        return index;
    }

    /// <summary>
    /// Turns a binary leaf into packets of eight, flat primitives first and spheres after them (reordering
    /// the leaf's primitives so), and returns the code of the first packet (<see cref="LeafCode"/>).
    /// </summary>
    private int AddPackets(in BvhNode leaf)
    {
        int first = leafLines, end = leaf.LeftFirst + leaf.Count;
        // Spheres to the end of the leaf, keeping each kind's order.
        int flat = leaf.LeftFirst;
        for (int i = leaf.LeftFirst; i < end; i++)
        {
            if (Primitives[i].Kind == PrimitiveKind.Sphere) continue;
            Primitive p = Primitives[i];
            int o = Order[i];
            for (int j = i; j > flat; j--)
            {
                Primitives[j] = Primitives[j - 1];
                Order[j] = Order[j - 1];
            }
            Primitives[flat] = p;
            Order[flat++] = o;
        }
        for (int start = leaf.LeftFirst; start < end;)
        {
            bool spheres = start >= flat;
            const int W = PrimitivePacket.Width;
            int stop = Math.Min(start + W, spheres ? end : flat);
            PrimitivePacket packet = default;
            float* lanes = (float*)&packet;
            packet.First = start;
            if (spheres)
            {
                packet.Flags = PrimitivePacket.Spheres;
                for (int lane = 0; lane < W; lane++) lanes[3 * W + lane] = -1;
            }
            for (int lane = 0; lane < stop - start; lane++)
            {
                ref Primitive p = ref Primitives[start + lane];
                (lanes[lane], lanes[W + lane], lanes[2 * W + lane]) = (p.A.X, p.A.Y, p.A.Z);
                if (spheres)
                {
                    lanes[3 * W + lane] = p.RadiusSquared;
                    continue;
                }
                if (p.Kind == PrimitiveKind.Quad) packet.Flags |= 1 << lane;
                (lanes[3 * W + lane], lanes[4 * W + lane], lanes[5 * W + lane]) = (p.E1.X, p.E1.Y, p.E1.Z);
                (lanes[6 * W + lane], lanes[7 * W + lane], lanes[8 * W + lane]) = (p.E2.X, p.E2.Y, p.E2.Z);
            }
            if (stop < end) packet.Flags |= PrimitivePacket.MoreFollows;
            *(PrimitivePacket*)(leaves + (long)leafLines * 64) = packet;
            leafLines += sizeof(PrimitivePacket) / 64;
            packetCount++;
            start = stop;
        }
        return LeafCode(first, indexed: false);
    }

    /// <summary>
    /// A ray's origin, direction and inverse direction broadcast to eight lanes: a node's eight boxes, a packet's
    /// eight primitives (the 16-lane tests widen them where they use them).
    /// </summary>
    internal readonly struct RayLanes
    {
        public readonly Vector256<float> OX, OY, OZ, DX, DY, DZ, IDX, IDY, IDZ;

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public RayLanes(Vector3 O, Vector3 D)
        {
            (DX, DY, DZ) = (Vector256.Create(D.X), Vector256.Create(D.Y), Vector256.Create(D.Z));
            // One division for the three components (the fourth lane, 1 / 0, is not used).
            Vector128<float> inverse = Vector128<float>.One / D.AsVector128();
            (IDX, IDY, IDZ) = (Vector256.Create(inverse.GetElement(0)), Vector256.Create(inverse.GetElement(1)), Vector256.Create(inverse.GetElement(2)));
            (OX, OY, OZ) = (Vector256.Create(O.X), Vector256.Create(O.Y), Vector256.Create(O.Z));
        }
    }

    /// <summary>
    /// <see cref="RayLanes"/> in sixteen lanes, for <see cref="WideNode16"/> and <see cref="IndexedLeaf"/>: made once
    /// per ray, and only for a tree that has either (widened inside each test, the JIT reloaded, widened and
    /// stored all nine again at every node: 45 instructions a visit, though not on its critical path).
    /// </summary>
    internal readonly struct WideRayLanes
    {
        public readonly Vector512<float> OX, OY, OZ, DX, DY, DZ, IDX, IDY, IDZ;

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public WideRayLanes(in RayLanes r)
        {
            (OX, OY, OZ) = (Vector512.Create(r.OX.ToScalar()), Vector512.Create(r.OY.ToScalar()), Vector512.Create(r.OZ.ToScalar()));
            (DX, DY, DZ) = (Vector512.Create(r.DX.ToScalar()), Vector512.Create(r.DY.ToScalar()), Vector512.Create(r.DZ.ToScalar()));
            (IDX, IDY, IDZ) = (Vector512.Create(r.IDX.ToScalar()), Vector512.Create(r.IDY.ToScalar()), Vector512.Create(r.IDZ.ToScalar()));
        }

        /// <summary>The sixteen lanes where this tree needs them; left unset (never read) where it does not, which costs nothing.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static void For<TNode>(Bvh bvh, in RayLanes r, out WideRayLanes w) where TNode : IWideNode
        {
            if (TNode.Width == WideNode16.Width || bvh.indexedCount > 0) w = new WideRayLanes(in r);
            else Unsafe.SkipInit(out w);
        }
    }

    /// <summary>
    /// Moeller-Trumbore on a packet's eight lanes at once, with exactly <see cref="Primitive.Intersect"/>'s
    /// arithmetic and comparisons lane by lane (so both give the same bits): each lane's distance if it is hit
    /// in front of the origin, else +infinity. Unused lanes come out +infinity. The ray's length is not tested
    /// here: the callers compare every distance with it (or with a nearer hit) anyway.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector256<float> IntersectPacket(PrimitivePacket* p, in RayLanes r, out Vector256<float> u, out Vector256<float> v)
    {
        Vector256<float> e2x = p->E2X, e2y = p->E2Y, e2z = p->E2Z, e1x = p->E1X, e1y = p->E1Y, e1z = p->E1Z;
        Vector256<float> px = r.DY * e2z - r.DZ * e2y, py = r.DZ * e2x - r.DX * e2z, pz = r.DX * e2y - r.DY * e2x;
        Vector256<float> det = e1x * px + e1y * py + e1z * pz;
        Vector256<float> inv = Vector256<float>.One / det;
        Vector256<float> tx = r.OX - p->AX, ty = r.OY - p->AY, tz = r.OZ - p->AZ;
        u = (tx * px + ty * py + tz * pz) * inv;
        Vector256<float> qx = ty * e1z - tz * e1y, qy = tz * e1x - tx * e1z, qz = tx * e1y - ty * e1x;
        v = (r.DX * qx + r.DY * qy + r.DZ * qz) * inv;
        Vector256<float> t = (e2x * qx + e2y * qy + e2z * qz) * inv;
        // Quads bound v by 1, triangles u + v by 1.
        Vector256<int> lane = Vector256.Create(1, 2, 4, 8, 16, 32, 64, 128);
        Vector256<int> quad = Vector256.Equals(Vector256.Create(p->Flags) & lane, lane);
        Vector256<float> w = Vector256.ConditionalSelect(quad.AsSingle(), v, u + v);
        Vector256<float> one = Vector256<float>.One, zero = Vector256<float>.Zero;
        Vector256<float> hit = Vector256.GreaterThanOrEqual(Vector256.Abs(det), Vector256.Create(1e-12f))
            & Vector256.GreaterThanOrEqual(u, zero) & Vector256.LessThanOrEqual(u, one)
            & Vector256.GreaterThanOrEqual(v, zero) & Vector256.LessThanOrEqual(w, one)
            & Vector256.GreaterThan(t, zero);
        return Vector256.ConditionalSelect(hit, t, Vector256.Create(float.PositiveInfinity));
    }

    /// <summary>
    /// The sphere test on a sphere packet's eight lanes, with exactly <see cref="Primitive"/>'s sphere
    /// arithmetic lane by lane: each lane's nearest distance in front of the origin, else +infinity (the ray's
    /// length is left to the callers, as in <see cref="IntersectPacket"/>).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector256<float> IntersectSpherePacket(PrimitivePacket* p, in RayLanes r)
    {
        Vector256<float> ox = p->AX - r.OX, oy = p->AY - r.OY, oz = p->AZ - r.OZ;
        Vector256<float> b = ox * r.DX + oy * r.DY + oz * r.DZ;
        Vector256<float> qx = ox - b * r.DX, qy = oy - b * r.DY, qz = oz - b * r.DZ;
        Vector256<float> h = p->E1X - (qx * qx + qy * qy + qz * qz);
        Vector256<float> meets = Vector256.GreaterThanOrEqual(h, Vector256<float>.Zero);
        h = Vector256.Sqrt(h);
        Vector256<float> zero = Vector256<float>.Zero;
        Vector256<float> near = b - h, far = b + h;
        Vector256<float> t = Vector256.ConditionalSelect(Vector256.GreaterThan(near, zero), near,
            Vector256.ConditionalSelect(Vector256.GreaterThan(far, zero), far, Vector256.Create(float.PositiveInfinity)));
        return Vector256.ConditionalSelect(meets, t, Vector256.Create(float.PositiveInfinity));
    }

    /// <summary>Finds the nearest primitive hit nearer than <c>ray.t</c>; sets <c>t</c>, <c>primIdx</c> (leaf order), <c>u</c>, <c>v</c>.</summary>
    /// <remarks>
    /// At each node, the leaves the ray enters are tested at once. The nearest hit is kept lane by lane
    /// (<see cref="Hit"/>) and merged with blends, not branches, so no test waits on the outcome of the one
    /// before and the processor overlaps them. Of the inner nodes the ray enters, the nearest is visited next
    /// and the others wait on the stack with their entry distance, to be skipped if a hit nearer than that
    /// has been found by then.
    /// </remarks>
    internal bool Intersect(ref Ray ray)
    {
        bool hit = NodeWidth == WideNode16.Width ? IntersectTree<WideNode16>(ref ray) : IntersectTree<WideNode8>(ref ray);
        // The nodes and packets are read through pointers into arrays only this object holds.
        GC.KeepAlive(this);
        return hit;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private bool IntersectTree<TNode>(ref Ray ray) where TNode : IWideNode
    {
        if (leafLines == 0) return false;
        var lanes = new RayLanes(ray.O, ray.D);
        WideRayLanes.For<TNode>(this, in lanes, out WideRayLanes wide);
        // Raw stacks: their depth is bounded by WideStackSize (see there), and the loop indexes them often.
        int* stack = stackalloc int[WideStackSize<TNode>()];
        float* stackNear = stackalloc float[WideStackSize<TNode>()];
        float* laneNear = stackalloc float[TNode.Width];
        byte* nodes = wideNodes, leafBase = leaves;
        // The boxes and packets are tested against the ray's own length, not against the nearest hit so far:
        // then a node's tests need not wait for the tests of the leaves before it, and the processor overlaps
        // them. The nearest hit still prunes, through the stack (and best keeps only nearer hits). Two hits at
        // exactly the same distance (a shared edge, coincident faces) both stay, and the lowest lane wins.
        float tMax = ray.t;
        var best = new Hit(tMax);
        // The nearest hit so far, made larger by the rounding a node's entry distance and a hit's distance may
        // differ by (see PruneMargin): a node is skipped only when it is entered beyond that.
        float tBest = tMax * PruneMargin;
        int sp = 0, code = 0, visits = 0;
        while (true)
        {
            CheckWellFormed<TNode>(ref visits, sp, code);
            byte* node = nodes + (nint)code * IWideNode.Bytes(TNode.Width);
            uint mask = TNode.IntersectBoxes(node, in lanes, in wide, tMax, laneNear);
            int* children = IWideNode.Children(node, TNode.Width);
            uint leafMask = *IWideNode.LeafMask(node, TNode.Width);
            uint entered = mask & leafMask;
            if (entered != 0)
            {
                do
                {
                    byte* at = LeafAt(leafBase, ~children[BitOperations.TrailingZeroCount(entered)], out bool indexed);
                    if (indexed) IntersectIndexedLeaf((IndexedLeaf*)at, in wide, ref best);
                    else IntersectLeaf((PrimitivePacket*)at, in lanes, ref best);
                    entered &= entered - 1;
                } while (entered != 0);
                tBest = best.Nearest().ToScalar() * PruneMargin;
            }
            mask &= ~leafMask;
            if (mask != 0)
            {
                int a = BitOperations.TrailingZeroCount(mask);
                mask &= mask - 1;
                if (mask == 0)
                {
                    // One inner node entered, the commonest case: straight there, unless a leaf here hit nearer.
                    if (laneNear[a] <= tBest)
                    {
                        code = children[a];
                        continue;
                    }
                }
                else
                {
                    // Several: all on the stack, sorted so that the nearest is on top.
                    int bottom = sp;
                    stack[sp] = children[a];
                    stackNear[sp++] = laneNear[a];
                    do
                    {
                        int lane = BitOperations.TrailingZeroCount(mask);
                        mask &= mask - 1;
                        float d = laneNear[lane];
                        int j = sp++;
                        while (j > bottom && stackNear[j - 1] < d)
                        {
                            stack[j] = stack[j - 1];
                            stackNear[j] = stackNear[j - 1];
                            j--;
                        }
                        stack[j] = children[lane];
                        stackNear[j] = d;
                    } while (mask != 0);
                }
            }
            // Next: the nearest waiting node that a hit found since has not put out of reach.
            do
            {
                if (sp == 0) return best.Report(ref ray);
                sp--;
            } while (stackNear[sp] > tBest);
            code = stack[sp];
        }
    }

    /// <summary>
    /// In Debug builds (the tests'), before each node a traversal visits: an error where the tree cannot be well formed,
    /// because the node is not one of the tree's, the ray has visited more nodes than there are (a child leads back up
    /// the tree), or the stack has no room left for the node's children. A broken traversal then fails its test instead
    /// of hanging it or reading and writing past its memory. Release builds leave the call out (the visits are not even counted).
    /// </summary>
    [Conditional("DEBUG")]
    private void CheckWellFormed<TNode>(ref int visits, int sp, int code) where TNode : IWideNode
    {
        if (++visits > WideNodeCount || (uint)code >= (uint)WideNodeCount || sp > WideStackSize<TNode>() - TNode.Width)
            throw new InvalidOperationException($"BVH traversal: node {code}, visit {visits} of a tree of {WideNodeCount} wide nodes, {sp} nodes stacked: the tree is malformed");
    }

    /// <summary>
    /// How much later than the nearest hit so far a node's entry must be for the node to be skipped, as a factor:
    /// 1 + 8 float steps. The entry is (p - O) / D rounded, the hit's distance Moeller-Trumbore's rounded t, and a
    /// triangle on a box's face (at a shared corner, on an edge) can come out a step or two before its box's
    /// computed entry. Skipping such a box on the unwidened distance lost hits nearer by a step or two than the one
    /// reported (TraversalTests' grid with signed zeros shows it). Not a proven bound: a sliver's t can be off by
    /// more steps, about its aspect ratio, and then a surface truly nearer than the sliver's computed distance may
    /// be reported where the loop over all primitives reports the sliver.
    /// </summary>
    private const float PruneMargin = 1.000001f;

    /// <summary>
    /// The nearest hit found so far, lane by lane: lane i holds the nearest of the primitives tested in lane
    /// i of a packet, or in lanes i and i + 8 of an indexed leaf (distance, u, v, leaf-order index; -1 while none).
    /// </summary>
    private struct Hit(float tMax)
    {
        public Vector256<float> T = Vector256.Create(tMax), U, V;
        public Vector256<int> Prim = Vector256.Create(-1);

        /// <summary>The least distance over the lanes, in every lane.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public readonly Vector256<float> Nearest()
        {
            Vector256<float> m = Vector256.MinNative(T, Vector256.Shuffle(T, Vector256.Create(1, 0, 3, 2, 5, 4, 7, 6)));
            m = Vector256.MinNative(m, Vector256.Shuffle(m, Vector256.Create(2, 3, 0, 1, 6, 7, 4, 5)));
            return Vector256.MinNative(m, Vector256.Shuffle(m, Vector256.Create(4, 5, 6, 7, 0, 1, 2, 3)));
        }

        /// <summary>Writes the nearest hit into the ray; false when there is none.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public readonly bool Report(ref Ray ray)
        {
            // On a tie the lowest lane. None when the ray came with a NaN for its length.
            uint nearest = Vector256.Equals(T, Nearest()).ExtractMostSignificantBits();
            if (nearest == 0) return false;
            int lane = BitOperations.TrailingZeroCount(nearest);
            int prim = Prim.GetElement(lane);
            if (prim < 0) return false;
            ray.t = T.GetElement(lane);
            ray.PrimIdx = prim;
            ray.u = U.GetElement(lane);
            ray.v = V.GetElement(lane);
            return true;
        }
    }

    /// <summary>Each lane's distance to a packet of either kind (see <see cref="IntersectPacket"/>); a sphere's u and v are 0.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector256<float> IntersectAnyPacket(PrimitivePacket* packet, in RayLanes lanes, out Vector256<float> u, out Vector256<float> v)
    {
        if ((packet->Flags & PrimitivePacket.Spheres) == 0) return IntersectPacket(packet, in lanes, out u, out v);
        u = v = Vector256<float>.Zero;
        return IntersectSpherePacket(packet, in lanes);
    }

    /// <summary>Tests a leaf's packets, keeping each lane's nearest hit in <paramref name="best"/> (which starts at the ray's length).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void IntersectLeaf(PrimitivePacket* packet, in RayLanes lanes, ref Hit best)
    {
        while (true)
        {
            Vector256<float> t = IntersectAnyPacket(packet, in lanes, out Vector256<float> u, out Vector256<float> v);
            Vector256<float> nearer = Vector256.LessThan(t, best.T);
            best.T = Vector256.ConditionalSelect(nearer, t, best.T);
            best.U = Vector256.ConditionalSelect(nearer, u, best.U);
            best.V = Vector256.ConditionalSelect(nearer, v, best.V);
            best.Prim = Vector256.ConditionalSelect(nearer.AsInt32(), Vector256.Create(packet->First) + Vector256.Create(0, 1, 2, 3, 4, 5, 6, 7), best.Prim);
            if ((packet->Flags & PrimitivePacket.MoreFollows) == 0) return;
            packet++;
        }
    }

    /// <summary>True when some primitive of the leaf lies on the ray nearer than <paramref name="tMax"/>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static bool OccludesLeaf(PrimitivePacket* packet, in RayLanes lanes, float tMax)
    {
        while (true)
        {
            Vector256<float> t = IntersectAnyPacket(packet, in lanes, out _, out _);
            if (Vector256.LessThan(t, Vector256.Create(tMax)).ExtractMostSignificantBits() != 0) return true;
            if ((packet->Flags & PrimitivePacket.MoreFollows) == 0) return false;
            packet++;
        }
    }

    /// <summary>True when any primitive lies on the ray closer than <paramref name="tMax"/> (early exit: shadow rays).</summary>
    internal bool IsOccluded(Vector3 O, Vector3 D, float tMax)
    {
        bool occluded = NodeWidth == WideNode16.Width ? IsOccludedInTree<WideNode16>(O, D, tMax) : IsOccludedInTree<WideNode8>(O, D, tMax);
        // The nodes and packets are read through pointers into arrays only this object holds.
        GC.KeepAlive(this);
        return occluded;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private bool IsOccludedInTree<TNode>(Vector3 O, Vector3 D, float tMax) where TNode : IWideNode
    {
        if (leafLines == 0) return false;
        var lanes = new RayLanes(O, D);
        WideRayLanes.For<TNode>(this, in lanes, out WideRayLanes wide);
        int* stack = stackalloc int[WideStackSize<TNode>()];
        float* laneNear = stackalloc float[TNode.Width];
        byte* nodes = wideNodes;
        int sp = 0, code = 0, visits = 0;
        while (true)
        {
            CheckWellFormed<TNode>(ref visits, sp, code);
            byte* node = nodes + (nint)code * IWideNode.Bytes(TNode.Width);
            uint mask = TNode.IntersectBoxes(node, in lanes, in wide, tMax, laneNear);
            int* children = IWideNode.Children(node, TNode.Width);
            uint leafMask = *IWideNode.LeafMask(node, TNode.Width);
            for (uint entered = mask & leafMask; entered != 0; entered &= entered - 1)
            {
                byte* at = LeafAt(leaves, ~children[BitOperations.TrailingZeroCount(entered)], out bool indexed);
                if (indexed ? OccludesIndexedLeaf((IndexedLeaf*)at, in wide, tMax) : OccludesLeaf((PrimitivePacket*)at, in lanes, tMax)) return true;
            }
            for (mask &= ~leafMask; mask != 0; mask &= mask - 1)
                stack[sp++] = children[BitOperations.TrailingZeroCount(mask)];
            if (sp == 0) return false;
            code = stack[--sp];
        }
    }
}
