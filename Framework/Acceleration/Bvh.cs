using System.Numerics;
using System.Runtime.CompilerServices;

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
/// evaluated over binned centroids, pricing a leaf by the four-lane packets it fills. The binary tree built here is then collapsed into an 8-wide tree
/// for traversal (BvhTraversal.cs).
/// </summary>
internal sealed unsafe partial class Bvh
{
    private const int Bins = 12;
    private const int MaxLeafSize = 4;
    private const float TraversalCost = 1f;
    private const float IntersectionCost = 4f;
    /// <summary>Deep enough for any tree this builder makes: a split always separates centroids.</summary>
    internal const int StackSize = 64;

    internal readonly BvhNode[] Nodes;
    internal int NodeCount;
    /// <summary>The primitives in leaf order.</summary>
    internal readonly Primitive[] Primitives;
    /// <summary>For each leaf-ordered primitive, its index in the input.</summary>
    internal readonly int[] Order;

    // Per-primitive build data, indexed by position in Order and permuted with it, so every pass of the
    // build reads memory in order rather than through the index.
    private readonly Vector3[] centroids;
    private readonly Vector3[] boxMin, boxMax;

    public Bvh(ReadOnlySpan<Primitive> primitives)
    {
        int n = primitives.Length;
        Order = new int[n];
        centroids = new Vector3[n];
        boxMin = new Vector3[n];
        boxMax = new Vector3[n];
        for (int i = 0; i < n; i++)
        {
            Order[i] = i;
            primitives[i].Bounds(out boxMin[i], out boxMax[i]);
            centroids[i] = 0.5f * (boxMin[i] + boxMax[i]);
        }
        Nodes = new BvhNode[Math.Max(1, 2 * n - 1)];
        NodeCount = 1;
        Nodes[0] = new BvhNode { LeftFirst = 0, Count = n };
        UpdateBounds(0, out Vector3 centroidMin, out Vector3 centroidMax);
        if (n > 0) Subdivide(0, 0, centroidMin, centroidMax);
        Primitives = new Primitive[n];
        for (int i = 0; i < n; i++) Primitives[i] = primitives[Order[i]];
        BuildWide();
    }

    public int Depth { get; private set; }

    /// <summary>Sets a node's box from its primitives, and returns the box of their centroids (what the bins divide).</summary>
    private void UpdateBounds(int nodeIndex, out Vector3 centroidMin, out Vector3 centroidMax)
    {
        ref BvhNode node = ref Nodes[nodeIndex];
        Vector3 min = new(float.PositiveInfinity), max = new(float.NegativeInfinity);
        centroidMin = min;
        centroidMax = max;
        for (int i = node.LeftFirst; i < node.LeftFirst + node.Count; i++)
        {
            min = Vector3.Min(min, boxMin[i]);
            max = Vector3.Max(max, boxMax[i]);
            centroidMin = Vector3.Min(centroidMin, centroids[i]);
            centroidMax = Vector3.Max(centroidMax, centroids[i]);
        }
        node.Min = min;
        node.Max = max;
    }

    private void Subdivide(int nodeIndex, int depth, Vector3 centroidMin, Vector3 centroidMax)
    {
        Depth = Math.Max(Depth, depth);
        ref BvhNode node = ref Nodes[nodeIndex];
        if (node.Count <= 1 || depth >= StackSize - 2) return;
        float leafCost = IntersectionCost * Packets(node.Count);
        Split split = FindBestSplit(in node, centroidMin, centroidMax);
        if (split.Axis < 0 || (split.Cost >= leafCost && node.Count <= MaxLeafSize)) return;

        // Partition by bin, with the same arithmetic as the binning, so the sides hold exactly the counted primitives.
        int axis = split.Axis;
        float cMin = Component(centroidMin, axis), scale = split.Scale;
        Vector3 leftCMin = new(float.PositiveInfinity), leftCMax = new(float.NegativeInfinity);
        Vector3 rightCMin = leftCMin, rightCMax = leftCMax;
        int first = node.LeftFirst, last = first + node.Count - 1, i = first;
        while (i <= last)
        {
            Vector3 c = centroids[i];
            if (Bin(Component(c, axis), cMin, scale) <= split.Bin)
            {
                leftCMin = Vector3.Min(leftCMin, c);
                leftCMax = Vector3.Max(leftCMax, c);
                i++;
            }
            else
            {
                rightCMin = Vector3.Min(rightCMin, c);
                rightCMax = Vector3.Max(rightCMax, c);
                Swap(i, last);
                last--;
            }
        }
        int leftCount = i - first;
        int left = NodeCount;
        if (leftCount == 0 || leftCount == node.Count)
        {
            if (node.Count <= MaxLeafSize) return;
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
            Nodes[left] = new BvhNode { LeftFirst = first, Count = leftCount, Min = split.LeftMin, Max = split.LeftMax };
            Nodes[left + 1] = new BvhNode { LeftFirst = first + leftCount, Count = node.Count - leftCount, Min = split.RightMin, Max = split.RightMax };
        }
        node.LeftFirst = left;
        node.Count = 0;
        Subdivide(left, depth + 1, leftCMin, leftCMax);
        Subdivide(left + 1, depth + 1, rightCMin, rightCMax);
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void Swap(int a, int b)
    {
        (Order[a], Order[b]) = (Order[b], Order[a]);
        (centroids[a], centroids[b]) = (centroids[b], centroids[a]);
        (boxMin[a], boxMin[b]) = (boxMin[b], boxMin[a]);
        (boxMax[a], boxMax[b]) = (boxMax[b], boxMax[a]);
    }

    /// <summary>The bin of a centroid coordinate: centroids from <paramref name="cMin"/> over the node's extent fall in 0 .. Bins - 1.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static int Bin(float c, float cMin, float scale) => Math.Clamp((int)((c - cMin) * scale), 0, Bins - 1);

    /// <summary>The best plane found: split after bin <see cref="Bin"/> of <see cref="Axis"/> (-1: none), its SAH cost, and the two sides' boxes.</summary>
    private struct Split
    {
        public int Axis, Bin;
        public float Cost, Scale;
        public Vector3 LeftMin, LeftMax, RightMin, RightMax;
    }

    /// <summary>
    /// Bins the node's centroids along all three axes in one pass, then sweeps each axis's bins from both ends to
    /// price every split plane by the surface area heuristic: traversal cost plus each side's primitive count
    /// times its area relative to the parent's.
    /// </summary>
    private Split FindBestSplit(in BvhNode node, Vector3 centroidMin, Vector3 centroidMax)
    {
        var best = new Split { Axis = -1, Cost = float.PositiveInfinity };
        Span<Vector3> binMin = stackalloc Vector3[3 * Bins], binMax = stackalloc Vector3[3 * Bins];
        Span<int> binCount = stackalloc int[3 * Bins];
        Span<float> rightArea = stackalloc float[Bins - 1];
        Span<int> rightCount = stackalloc int[Bins - 1];
        binMin.Fill(new Vector3(float.PositiveInfinity));
        binMax.Fill(new Vector3(float.NegativeInfinity));
        binCount.Clear();
        Vector3 extent = centroidMax - centroidMin;
        Vector3 scale = new(Bins / extent.X, Bins / extent.Y, Bins / extent.Z);
        for (int i = node.LeftFirst, end = node.LeftFirst + node.Count; i < end; i++)
        {
            Vector3 c = centroids[i], lo = boxMin[i], hi = boxMax[i];
            for (int axis = 0; axis < 3; axis++)
            {
                int b = axis * Bins + Bin(Component(c, axis), Component(centroidMin, axis), Component(scale, axis));
                binCount[b]++;
                binMin[b] = Vector3.Min(binMin[b], lo);
                binMax[b] = Vector3.Max(binMax[b], hi);
            }
        }
        float parentArea = HalfArea(node.Min, node.Max);
        for (int axis = 0; axis < 3; axis++)
        {
            float axisScale = Component(scale, axis);
            if (!(Component(extent, axis) > 0) || !float.IsFinite(axisScale)) continue;
            int o = axis * Bins;
            Vector3 rMin = new(float.PositiveInfinity), rMax = new(float.NegativeInfinity);
            int rSum = 0;
            for (int b = Bins - 1; b > 0; b--)
            {
                rSum += binCount[o + b];
                rMin = Vector3.Min(rMin, binMin[o + b]);
                rMax = Vector3.Max(rMax, binMax[o + b]);
                rightCount[b - 1] = rSum;
                rightArea[b - 1] = HalfArea(rMin, rMax);
            }
            Vector3 lMin = new(float.PositiveInfinity), lMax = new(float.NegativeInfinity);
            int lSum = 0;
            for (int b = 0; b < Bins - 1; b++)
            {
                lSum += binCount[o + b];
                lMin = Vector3.Min(lMin, binMin[o + b]);
                lMax = Vector3.Max(lMax, binMax[o + b]);
                if (lSum == 0 || rightCount[b] == 0) continue;
                float cost = TraversalCost + IntersectionCost * (Packets(lSum) * HalfArea(lMin, lMax) + Packets(rightCount[b]) * rightArea[b]) / parentArea;
                if (cost < best.Cost)
                {
                    best.Cost = cost;
                    best.Axis = axis;
                    best.Bin = b;
                    best.Scale = axisScale;
                    best.LeftMin = lMin;
                    best.LeftMax = lMax;
                }
            }
        }
        if (best.Axis >= 0)
        {
            int o = best.Axis * Bins;
            Vector3 rMin = new(float.PositiveInfinity), rMax = new(float.NegativeInfinity);
            for (int b = best.Bin + 1; b < Bins; b++)
            {
                rMin = Vector3.Min(rMin, binMin[o + b]);
                rMax = Vector3.Max(rMax, binMax[o + b]);
            }
            best.RightMin = rMin;
            best.RightMax = rMax;
        }
        return best;
    }

    /// <summary>How many four-lane packets <paramref name="count"/> primitives fill: a leaf costs one SIMD test per packet, not one per primitive.</summary>
    private static int Packets(int count) => (count + 3) >> 2;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static float Component(Vector3 v, int axis) => axis == 0 ? v.X : axis == 1 ? v.Y : v.Z;

    private static float HalfArea(Vector3 min, Vector3 max)
    {
        Vector3 e = max - min;
        return e.X * e.Y + e.Y * e.Z + e.Z * e.X;
    }
}
