using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics;

namespace PathTracing.Acceleration;

/// <summary>A BVH node: a box, and either two children (at <see cref="LeftFirst"/> and the next index) or <see cref="Count"/> primitives from <see cref="LeftFirst"/>.</summary>
internal struct BvhNode
{
    public Vector3 Min;
    public int LeftFirst;
    public Vector3 Max;
    public int Count;

    public readonly bool IsLeaf => Count > 0;
}

/// <summary>
/// A bounding volume hierarchy over primitives, built top-down with the surface area heuristic
/// evaluated over binned centroids, pricing a leaf by the SIMD tests it takes (<see cref="LeafTests"/>). The binary tree
/// built here is then collapsed into a tree of 8 or 16 children per node (BvhCollapse.cs, WideNode.cs) for traversal
/// (BvhTraversal.cs, BvhOcclusion.cs).
/// </summary>
internal sealed unsafe partial class Bvh
{
    private const int Bins = 12;
    private const int MaxLeafSize = PrimitivePacket.Width;
    private const float TraversalCost = 1f;
    private const float IntersectionCost = 4f;
    /// <summary>Deep enough for any tree this builder makes: a split always separates centroids.</summary>
    internal const int StackSize = 64;

    internal BvhNode[] Nodes;
    internal int NodeCount;
    /// <summary>Per binary node, while the tree is built: true for a leaf stored as an <see cref="IndexedLeaf"/> (see <see cref="IsIndexable"/>).</summary>
    private bool[] indexedLeaf = [];
    /// <summary>The primitives in leaf order.</summary>
    internal readonly Primitive[] Primitives;
    /// <summary>For each leaf-ordered primitive, its index in the input.</summary>
    internal readonly int[] Order;

    // Per-primitive build data, indexed by position in Order and permuted with it, so every pass of the
    // build reads memory in order rather than through the index. Boxes are Vector128 (the fourth lane
    // unused): one instruction per min, max or centroid, where System.Numerics' Vector3 takes several.
    // A centroid is (min + max) / 2, computed where it is needed, the same way everywhere.
    private Vector128<float>[] boxMin, boxMax;

    /// <param name="primitives">What the tree holds.</param>
    /// <param name="nodeWidth">Children per wide node, 8 or 16; 0 for the width that traverses these fastest here (<see cref="DefaultNodeWidth"/>).</param>
    /// <param name="indexedLeaves">
    /// Whether leaves of a mesh's triangles may be stored as <see cref="IndexedLeaf"/>s (16 triangles on their
    /// shared corners); null for wherever their test can run (<see cref="IndexedLeaf.IsSupported"/>).
    /// </param>
    public Bvh(ReadOnlySpan<Primitive> primitives, int nodeWidth = 0, bool? indexedLeaves = null)
    {
        if (nodeWidth == 0) nodeWidth = DefaultNodeWidth(primitives.Length);
        if (nodeWidth != WideNode8.Width && nodeWidth != WideNode16.Width) throw new ArgumentOutOfRangeException(nameof(nodeWidth), nodeWidth, "a wide node has 8 or 16 children");
        NodeWidth = nodeWidth;
        useIndexed = indexedLeaves ?? IndexedLeaf.IsSupported;
        if (useIndexed && !IndexedLeaf.IsSupported) throw new PlatformNotSupportedException("indexed leaves need AVX-512F with .NET's 512-bit vectors enabled");
        int n = primitives.Length;
        Order = new int[n];
        boxMin = GC.AllocateUninitializedArray<Vector128<float>>(n);
        boxMax = GC.AllocateUninitializedArray<Vector128<float>>(n);
        for (int i = 0; i < n; i++)
        {
            Order[i] = i;
            primitives[i].Bounds(out Vector3 min, out Vector3 max);
            boxMin[i] = min.AsVector128();
            boxMax[i] = max.AsVector128();
        }
        // Nodes past NodeCount are never read.
        Nodes = GC.AllocateUninitializedArray<BvhNode>(Math.Max(1, 2 * n - 1));
        NodeCount = 1;
        indexedLeaf = useIndexed ? new bool[Nodes.Length] : [];
        Nodes[0] = new BvhNode { LeftFirst = 0, Count = n };
        UpdateBounds(0, out Vector128<float> centroidMin, out Vector128<float> centroidMax);
        if (n > 0) Subdivide(primitives, 0, 0, centroidMin, centroidMax, indexable: false);
        Primitives = GC.AllocateUninitializedArray<Primitive>(n);
        for (int i = 0; i < n; i++) Primitives[i] = primitives[Order[i]];
        BuildWide();
        // Build data only: let it go with the build. The binary nodes are kept for the structural tests, trimmed
        // from the 2n - 1 reserved to those made.
        boxMin = boxMax = [];
        indexedLeaf = [];
        Array.Resize(ref Nodes, Math.Max(1, NodeCount));
    }

    public int Depth { get; private set; }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private Vector128<float> Centroid(int i) => (boxMin[i] + boxMax[i]) * 0.5f;

    /// <summary>Sets a node's box from its primitives, and returns the box of their centroids (what the bins divide).</summary>
    private void UpdateBounds(int nodeIndex, out Vector128<float> centroidMin, out Vector128<float> centroidMax)
    {
        ref BvhNode node = ref Nodes[nodeIndex];
        Vector128<float> min = Vector128.Create(float.PositiveInfinity), max = Vector128.Create(float.NegativeInfinity);
        centroidMin = min;
        centroidMax = max;
        for (int i = node.LeftFirst; i < node.LeftFirst + node.Count; i++)
        {
            min = Vector128.Min(min, boxMin[i]);
            max = Vector128.Max(max, boxMax[i]);
            Vector128<float> c = Centroid(i);
            centroidMin = Vector128.Min(centroidMin, c);
            centroidMax = Vector128.Max(centroidMax, c);
        }
        node.Min = min.AsVector3();
        node.Max = max.AsVector3();
    }

    /// <param name="primitives">The input, in input order (<see cref="Order"/> maps build order to it).</param>
    /// <param name="indexable">Known to fit an <see cref="IndexedLeaf"/> (a part of a node that does), so not checked again.</param>
    private void Subdivide(ReadOnlySpan<Primitive> primitives, int nodeIndex, int depth, Vector128<float> centroidMin, Vector128<float> centroidMax, bool indexable)
    {
        Depth = Math.Max(Depth, depth);
        ref BvhNode node = ref Nodes[nodeIndex];
        indexable = useIndexed && node.Count <= IndexedLeaf.Width && (indexable || IsIndexable(primitives, node.LeftFirst, node.Count));
        if (useIndexed) indexedLeaf[nodeIndex] = indexable;
        if (node.Count <= 1 || depth >= StackSize - 2) return;
        float leafCost = IntersectionCost * LeafTests(node.Count, indexable);
        Split split = FindBestSplit(in node, centroidMin, centroidMax, indexable);
        if (split.Axis < 0 || (split.Cost >= leafCost && (indexable || node.Count <= MaxLeafSize))) return;

        // Partition by bin, with the same arithmetic as the binning, so the sides hold exactly the counted primitives.
        int axis = split.Axis;
        Vector128<float> leftCMin = Vector128.Create(float.PositiveInfinity), leftCMax = Vector128.Create(float.NegativeInfinity);
        Vector128<float> rightCMin = leftCMin, rightCMax = leftCMax;
        int first = node.LeftFirst, last = first + node.Count - 1, i = first;
        while (i <= last)
        {
            Vector128<float> c = Centroid(i);
            if (BinsOf(c, centroidMin, split.Scale).GetElement(axis) <= split.Bin)
            {
                leftCMin = Vector128.Min(leftCMin, c);
                leftCMax = Vector128.Max(leftCMax, c);
                i++;
            }
            else
            {
                rightCMin = Vector128.Min(rightCMin, c);
                rightCMax = Vector128.Max(rightCMax, c);
                Swap(i, last);
                last--;
            }
        }
        int leftCount = i - first;
        int left = NodeCount;
        if (leftCount == 0 || leftCount == node.Count)
        {
            if (node.Count <= MaxLeafSize || indexable) return;
            leftCount = node.Count / 2; // Cannot happen with consistent bins; split the list in half rather than loop.
            NodeCount += 2;
            Nodes[left] = new BvhNode { LeftFirst = first, Count = leftCount };
            Nodes[left + 1] = new BvhNode { LeftFirst = first + leftCount, Count = node.Count - leftCount };
            UpdateBounds(left, out leftCMin, out leftCMax);
            UpdateBounds(left + 1, out rightCMin, out rightCMax);
        }
        else
        {
            NodeCount += 2;
            Nodes[left] = new BvhNode { LeftFirst = first, Count = leftCount, Min = split.LeftMin.AsVector3(), Max = split.LeftMax.AsVector3() };
            Nodes[left + 1] = new BvhNode { LeftFirst = first + leftCount, Count = node.Count - leftCount, Min = split.RightMin.AsVector3(), Max = split.RightMax.AsVector3() };
        }
        node.LeftFirst = left;
        node.Count = 0;
        if (useIndexed) indexedLeaf[nodeIndex] = false;
        Subdivide(primitives, left, depth + 1, leftCMin, leftCMax, indexable);
        Subdivide(primitives, left + 1, depth + 1, rightCMin, rightCMax, indexable);
    }

    private readonly bool useIndexed;

    /// <summary>
    /// What an indexed leaf's test costs in packet tests: twice the lanes and the corners' permutes, in about the
    /// time of one 8-lane test. (Priced from 0.75 to 2.5, the 128k-triangle benchmark ran the same within its
    /// noise; 1 makes the fewest leaves.)
    /// </summary>
    private const float IndexedLeafTests = 1f;

    /// <summary>
    /// Whether primitives <paramref name="first"/> .. + <paramref name="count"/> (in build order) fit one
    /// <see cref="IndexedLeaf"/>: all triangles, at most <see cref="IndexedLeaf.Width"/> distinct corners among
    /// them, and each triangle's edges recovered exactly from its corners (<c>(A + E1) - A == E1</c>, as values), so that
    /// the indexed test computes exactly what <see cref="Primitive.Intersect"/> does.
    /// </summary>
    private bool IsIndexable(ReadOnlySpan<Primitive> primitives, int first, int count)
    {
        Span<Vector3> corners = stackalloc Vector3[IndexedLeaf.Width];
        int used = 0;
        for (int i = first; i < first + count; i++)
        {
            ref readonly Primitive p = ref primitives[Order[i]];
            if (p.Kind != PrimitiveKind.Triangle || !IndexedLeaf.Corners(in p, out Vector3 b, out Vector3 c)) return false;
            if (!IndexedLeaf.AddCorner(corners, ref used, p.A) || !IndexedLeaf.AddCorner(corners, ref used, b) || !IndexedLeaf.AddCorner(corners, ref used, c)) return false;
        }
        return true;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void Swap(int a, int b)
    {
        (Order[a], Order[b]) = (Order[b], Order[a]);
        (boxMin[a], boxMin[b]) = (boxMin[b], boxMin[a]);
        (boxMax[a], boxMax[b]) = (boxMax[b], boxMax[a]);
    }

    /// <summary>
    /// The bins of a centroid along the three axes: centroids from <paramref name="cMin"/> over the node's
    /// extent fall in 0 .. Bins - 1. A degenerate axis (infinite scale, 0 * infinity = NaN) gives bin 0.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector128<int> BinsOf(Vector128<float> c, Vector128<float> cMin, Vector128<float> scale) =>
        Vector128.Min(Vector128.Max(Vector128.ConvertToInt32((c - cMin) * scale), Vector128<int>.Zero), Vector128.Create(Bins - 1));

    /// <summary>The best plane found: split after bin <see cref="Bin"/> of <see cref="Axis"/> (-1: none), its SAH cost, and the two sides' boxes.</summary>
    private struct Split
    {
        public int Axis, Bin;
        public float Cost;
        public Vector128<float> Scale, LeftMin, LeftMax, RightMin, RightMax;
    }

    /// <summary>
    /// Bins the node's centroids along all three axes in one pass, then sweeps each axis's bins from both ends to
    /// price every split plane by the surface area heuristic: traversal cost plus each side's leaf tests
    /// (<see cref="LeafTests"/>) times its area relative to the parent's.
    /// </summary>
    private Split FindBestSplit(in BvhNode node, Vector128<float> centroidMin, Vector128<float> centroidMax, bool indexable)
    {
        var best = new Split { Axis = -1, Cost = float.PositiveInfinity };
        Span<Vector128<float>> binMin = stackalloc Vector128<float>[3 * Bins], binMax = stackalloc Vector128<float>[3 * Bins];
        Span<int> binCount = stackalloc int[3 * Bins];
        Span<float> rightArea = stackalloc float[Bins - 1];
        Span<int> rightCount = stackalloc int[Bins - 1];
        binMin.Fill(Vector128.Create(float.PositiveInfinity));
        binMax.Fill(Vector128.Create(float.NegativeInfinity));
        binCount.Clear();
        Vector128<float> extent = centroidMax - centroidMin;
        Vector128<float> scale = Vector128.Create((float)Bins) / extent;
        Vector128<int> axisOffset = Vector128.Create(0, Bins, 2 * Bins, 0);
        for (int i = node.LeftFirst, end = node.LeftFirst + node.Count; i < end; i++)
        {
            Vector128<float> lo = boxMin[i], hi = boxMax[i];
            Vector128<int> b = BinsOf(Centroid(i), centroidMin, scale) + axisOffset;
            for (int axis = 0; axis < 3; axis++)
            {
                int k = b.GetElement(axis);
                binCount[k]++;
                binMin[k] = Vector128.Min(binMin[k], lo);
                binMax[k] = Vector128.Max(binMax[k], hi);
            }
        }
        float parentArea = HalfArea(node.Min.AsVector128(), node.Max.AsVector128());
        for (int axis = 0; axis < 3; axis++)
        {
            if (!(extent.GetElement(axis) > 0) || !float.IsFinite(scale.GetElement(axis))) continue;
            int o = axis * Bins;
            Vector128<float> rMin = Vector128.Create(float.PositiveInfinity), rMax = Vector128.Create(float.NegativeInfinity);
            int rSum = 0;
            for (int b = Bins - 1; b > 0; b--)
            {
                rSum += binCount[o + b];
                rMin = Vector128.Min(rMin, binMin[o + b]);
                rMax = Vector128.Max(rMax, binMax[o + b]);
                rightCount[b - 1] = rSum;
                rightArea[b - 1] = HalfArea(rMin, rMax);
            }
            Vector128<float> lMin = Vector128.Create(float.PositiveInfinity), lMax = Vector128.Create(float.NegativeInfinity);
            int lSum = 0;
            for (int b = 0; b < Bins - 1; b++)
            {
                lSum += binCount[o + b];
                lMin = Vector128.Min(lMin, binMin[o + b]);
                lMax = Vector128.Max(lMax, binMax[o + b]);
                if (lSum == 0 || rightCount[b] == 0) continue;
                float cost = TraversalCost + IntersectionCost * (LeafTests(lSum, indexable) * HalfArea(lMin, lMax) + LeafTests(rightCount[b], indexable) * rightArea[b]) / parentArea;
                if (cost < best.Cost)
                {
                    best.Cost = cost;
                    best.Axis = axis;
                    best.Bin = b;
                    best.LeftMin = lMin;
                    best.LeftMax = lMax;
                }
            }
        }
        if (best.Axis >= 0)
        {
            best.Scale = scale;
            int o = best.Axis * Bins;
            Vector128<float> rMin = Vector128.Create(float.PositiveInfinity), rMax = Vector128.Create(float.NegativeInfinity);
            for (int b = best.Bin + 1; b < Bins; b++)
            {
                rMin = Vector128.Min(rMin, binMin[o + b]);
                rMax = Vector128.Max(rMax, binMax[o + b]);
            }
            best.RightMin = rMin;
            best.RightMax = rMax;
        }
        return best;
    }

    /// <summary>How many packets (<see cref="PrimitivePacket.Width"/> lanes) <paramref name="count"/> primitives fill: a leaf costs one SIMD test per packet, not one per primitive.</summary>
    private static int Packets(int count) => (count + PrimitivePacket.Width - 1) / PrimitivePacket.Width;

    /// <summary>What testing <paramref name="count"/> primitives as a leaf costs, in packet tests: packets, or indexed leaves for a part of a node that fits one (<see cref="IsIndexable"/>).</summary>
    private static float LeafTests(int count, bool indexable) => indexable ? IndexedLeafTests : Packets(count);

    private static float HalfArea(Vector128<float> min, Vector128<float> max)
    {
        Vector128<float> e = max - min;
        float x = e.GetElement(0), y = e.GetElement(1), z = e.GetElement(2);
        return x * y + y * z + z * x;
    }
}
