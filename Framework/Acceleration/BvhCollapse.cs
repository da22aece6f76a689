using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Runtime.Intrinsics;

namespace PathTracing.Acceleration;

internal sealed unsafe partial class Bvh
{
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
}
