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
/// evaluated over binned centroids. The binary tree built here is then collapsed into a 4-wide tree
/// for traversal (BvhTraversal.cs).
/// </summary>
internal sealed partial class Bvh
{
    private const int Bins = 12;
    private const int MaxLeafSize = 4;
    private const float TraversalCost = 1f;
    private const float IntersectionCost = 2f;
    /// <summary>Deep enough for any tree this builder makes: a split always separates centroids.</summary>
    internal const int StackSize = 64;

    internal readonly BvhNode[] Nodes;
    internal int NodeCount;
    /// <summary>The primitives in leaf order.</summary>
    internal readonly Primitive[] Primitives;
    /// <summary>For each leaf-ordered primitive, its index in the input.</summary>
    internal readonly int[] Order;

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
        UpdateBounds(0);
        if (n > 0) Subdivide(0, 0);
        Primitives = new Primitive[n];
        for (int i = 0; i < n; i++) Primitives[i] = primitives[Order[i]];
        BuildWide();
    }

    public int Depth { get; private set; }

    private void UpdateBounds(int nodeIndex)
    {
        ref BvhNode node = ref Nodes[nodeIndex];
        Vector3 min = new(float.PositiveInfinity), max = new(float.NegativeInfinity);
        for (int i = node.LeftFirst; i < node.LeftFirst + node.Count; i++)
        {
            int p = Order[i];
            min = Vector3.Min(min, boxMin[p]);
            max = Vector3.Max(max, boxMax[p]);
        }
        node.Min = min;
        node.Max = max;
    }

    private void Subdivide(int nodeIndex, int depth)
    {
        Depth = Math.Max(Depth, depth);
        ref BvhNode node = ref Nodes[nodeIndex];
        if (node.Count <= 1 || depth >= StackSize - 2) return;
        float leafCost = IntersectionCost * node.Count;
        (int axis, float splitPos, float cost) = FindBestSplit(in node);
        if (axis < 0 || (cost >= leafCost && node.Count <= MaxLeafSize)) return;

        int first = node.LeftFirst, last = first + node.Count - 1, i = first;
        while (i <= last)
        {
            if (Component(centroids[Order[i]], axis) < splitPos) i++;
            else
            {
                (Order[i], Order[last]) = (Order[last], Order[i]);
                last--;
            }
        }
        int leftCount = i - first;
        if (leftCount == 0 || leftCount == node.Count)
        {
            if (node.Count <= MaxLeafSize) return;
            leftCount = node.Count / 2; // Centroids coincide along every axis; split the list in half.
        }
        int left = NodeCount;
        NodeCount += 2;
        Nodes[left] = new BvhNode { LeftFirst = first, Count = leftCount };
        Nodes[left + 1] = new BvhNode { LeftFirst = first + leftCount, Count = node.Count - leftCount };
        node.LeftFirst = left;
        node.Count = 0;
        UpdateBounds(left);
        UpdateBounds(left + 1);
        Subdivide(left, depth + 1);
        Subdivide(left + 1, depth + 1);
    }

    private (int Axis, float Split, float Cost) FindBestSplit(in BvhNode node)
    {
        int bestAxis = -1;
        float bestSplit = 0, bestCost = float.PositiveInfinity;
        Span<Vector3> binMin = stackalloc Vector3[Bins], binMax = stackalloc Vector3[Bins];
        Span<int> binCount = stackalloc int[Bins];
        Span<float> leftArea = stackalloc float[Bins - 1], rightArea = stackalloc float[Bins - 1];
        Span<int> leftCount = stackalloc int[Bins - 1], rightCount = stackalloc int[Bins - 1];
        for (int axis = 0; axis < 3; axis++)
        {
            float cMin = float.PositiveInfinity, cMax = float.NegativeInfinity;
            for (int i = node.LeftFirst; i < node.LeftFirst + node.Count; i++)
            {
                float c = Component(centroids[Order[i]], axis);
                cMin = MathF.Min(cMin, c);
                cMax = MathF.Max(cMax, c);
            }
            if (!(cMax > cMin)) continue;
            binMin.Fill(new Vector3(float.PositiveInfinity));
            binMax.Fill(new Vector3(float.NegativeInfinity));
            binCount.Clear();
            float scale = Bins / (cMax - cMin);
            for (int i = node.LeftFirst; i < node.LeftFirst + node.Count; i++)
            {
                int p = Order[i];
                int b = Math.Min(Bins - 1, (int)((Component(centroids[p], axis) - cMin) * scale));
                binCount[b]++;
                binMin[b] = Vector3.Min(binMin[b], boxMin[p]);
                binMax[b] = Vector3.Max(binMax[b], boxMax[p]);
            }
            Vector3 lMin = new(float.PositiveInfinity), lMax = new(float.NegativeInfinity);
            Vector3 rMin = lMin, rMax = lMax;
            int lSum = 0, rSum = 0;
            for (int b = 0; b < Bins - 1; b++)
            {
                lSum += binCount[b];
                leftCount[b] = lSum;
                lMin = Vector3.Min(lMin, binMin[b]);
                lMax = Vector3.Max(lMax, binMax[b]);
                leftArea[b] = HalfArea(lMin, lMax);
                int rb = Bins - 1 - b;
                rSum += binCount[rb];
                rightCount[rb - 1] = rSum;
                rMin = Vector3.Min(rMin, binMin[rb]);
                rMax = Vector3.Max(rMax, binMax[rb]);
                rightArea[rb - 1] = HalfArea(rMin, rMax);
            }
            float parentArea = HalfArea(node.Min, node.Max);
            for (int b = 0; b < Bins - 1; b++)
            {
                if (leftCount[b] == 0 || rightCount[b] == 0) continue;
                float cost = TraversalCost + IntersectionCost * (leftCount[b] * leftArea[b] + rightCount[b] * rightArea[b]) / parentArea;
                if (cost < bestCost)
                {
                    bestCost = cost;
                    bestAxis = axis;
                    bestSplit = cMin + (b + 1) / scale;
                }
            }
        }
        return (bestAxis, bestSplit, bestCost);
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static float Component(Vector3 v, int axis) => axis == 0 ? v.X : axis == 1 ? v.Y : v.Z;

    private static float HalfArea(Vector3 min, Vector3 max)
    {
        Vector3 e = max - min;
        return e.X * e.Y + e.Y * e.Z + e.Z * e.X;
    }
}
