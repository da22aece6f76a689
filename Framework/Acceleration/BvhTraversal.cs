using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics;

namespace PathTracing.Acceleration;

/// <summary>
/// A node of the 4-wide BVH the binary one is collapsed into: the boxes of up to four children side by
/// side, one Vector128 lane per child, so one slab test covers all four. An unused lane's box is
/// +infinity on every side, which no ray enters.
/// </summary>
internal struct WideNode
{
    public Vector128<float> MinX, MinY, MinZ, MaxX, MaxY, MaxZ;
}

internal sealed partial class Bvh
{
    /// <summary>
    /// Deep enough for any wide tree collapsed from a binary tree of depth at most <see cref="StackSize"/>:
    /// each level leaves at most three siblings on the stack.
    /// </summary>
    private const int WideStackSize = 3 * StackSize + 4;

    /// <summary>The 4-wide tree, root first.</summary>
    private WideNode[] wideNodes = [];
    /// <summary>
    /// Four per wide node, lane by lane: a wide node's index (&gt;= 0), or the bitwise complement of the
    /// binary leaf node whose primitives the lane holds (&lt; 0); unused lanes point at nothing and are never read.
    /// </summary>
    private int[] wideChildren = [];

    /// <summary>
    /// Collapses the binary tree: a wide node takes a binary node's two children and keeps opening the
    /// child with the largest surface (the one a ray is likeliest to enter) until it has four. A ray
    /// then tests four boxes with one slab test instead of two with two (the cost of the binary tree was
    /// 8.5 box tests per ray on cornell, most of them one at a time).
    /// </summary>
    private void BuildWide()
    {
        var nodes = new List<WideNode>();
        var children = new List<int>();
        if (Primitives.Length > 0) AddWide(0, nodes, children);
        wideNodes = nodes.ToArray();
        wideChildren = children.ToArray();
    }

    private int AddWide(int binaryIndex, List<WideNode> nodes, List<int> children)
    {
        Span<int> open = stackalloc int[4];
        int count = 0;
        if (Nodes[binaryIndex].IsLeaf) open[count++] = binaryIndex;
        else
        {
            open[count++] = Nodes[binaryIndex].LeftFirst;
            open[count++] = Nodes[binaryIndex].LeftFirst + 1;
        }
        while (count < 4)
        {
            int best = -1;
            float bestArea = float.NegativeInfinity;
            for (int i = 0; i < count; i++)
            {
                ref BvhNode c = ref Nodes[open[i]];
                if (c.IsLeaf) continue;
                float area = HalfArea(c.Min, c.Max);
                if (area > bestArea)
                {
                    bestArea = area;
                    best = i;
                }
            }
            if (best < 0) break;
            int opened = open[best];
            open[best] = Nodes[opened].LeftFirst;
            open[count++] = Nodes[opened].LeftFirst + 1;
        }
        int index = nodes.Count;
        nodes.Add(default);
        children.AddRange([0, 0, 0, 0]);
        Span<float> minX = stackalloc float[4], minY = stackalloc float[4], minZ = stackalloc float[4];
        Span<float> maxX = stackalloc float[4], maxY = stackalloc float[4], maxZ = stackalloc float[4];
        minX.Fill(float.PositiveInfinity);
        minY.Fill(float.PositiveInfinity);
        minZ.Fill(float.PositiveInfinity);
        maxX.Fill(float.PositiveInfinity);
        maxY.Fill(float.PositiveInfinity);
        maxZ.Fill(float.PositiveInfinity);
        for (int i = 0; i < count; i++)
        {
            ref BvhNode c = ref Nodes[open[i]];
            (minX[i], minY[i], minZ[i]) = (c.Min.X, c.Min.Y, c.Min.Z);
            (maxX[i], maxY[i], maxZ[i]) = (c.Max.X, c.Max.Y, c.Max.Z);
        }
        nodes[index] = new WideNode
        {
            MinX = Vector128.Create((ReadOnlySpan<float>)minX),
            MinY = Vector128.Create((ReadOnlySpan<float>)minY),
            MinZ = Vector128.Create((ReadOnlySpan<float>)minZ),
            MaxX = Vector128.Create((ReadOnlySpan<float>)maxX),
            MaxY = Vector128.Create((ReadOnlySpan<float>)maxY),
            MaxZ = Vector128.Create((ReadOnlySpan<float>)maxZ),
        };
        for (int i = 0; i < count; i++)
            children[4 * index + i] = Nodes[open[i]].IsLeaf ? ~open[i] : AddWide(open[i], nodes, children);
        return index;
    }

    /// <summary>
    /// The slab test of a ray against a wide node's four boxes: a bit per lane whose box the ray enters
    /// before <paramref name="tMax"/>, and the entry distances.
    /// </summary>
    /// <remarks>
    /// Vector128 arithmetic, which is fast here (unlike System.Numerics' 12-byte Vector3, see
    /// <see cref="Primitive.Intersect"/>). MinNative/MaxNative are the processor's min and max; IEEE
    /// min and max add NaN and signed-zero handling. A NaN (a zero direction component on a box face)
    /// drops out of the comparisons either way.
    /// </remarks>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static uint IntersectBoxes(in WideNode node, Vector128<float> ox, Vector128<float> oy, Vector128<float> oz,
        Vector128<float> idx, Vector128<float> idy, Vector128<float> idz, float tMax, out Vector128<float> near)
    {
        Vector128<float> tx1 = (node.MinX - ox) * idx, tx2 = (node.MaxX - ox) * idx;
        Vector128<float> n = Vector128.MinNative(tx1, tx2), f = Vector128.MaxNative(tx1, tx2);
        Vector128<float> ty1 = (node.MinY - oy) * idy, ty2 = (node.MaxY - oy) * idy;
        n = Vector128.MaxNative(n, Vector128.MinNative(ty1, ty2));
        f = Vector128.MinNative(f, Vector128.MaxNative(ty1, ty2));
        Vector128<float> tz1 = (node.MinZ - oz) * idz, tz2 = (node.MaxZ - oz) * idz;
        n = Vector128.MaxNative(n, Vector128.MinNative(tz1, tz2));
        f = Vector128.MinNative(f, Vector128.MaxNative(tz1, tz2));
        n = Vector128.MaxNative(n, Vector128<float>.Zero);
        f = Vector128.MinNative(f, Vector128.Create(tMax));
        near = n;
        return Vector128.LessThanOrEqual(n, f).ExtractMostSignificantBits();
    }

    /// <summary>Finds the nearest primitive hit nearer than <c>ray.t</c>; sets <c>t</c>, <c>primIdx</c> (leaf order), <c>u</c>, <c>v</c>.</summary>
    /// <remarks>
    /// Front to back: of the children a ray enters, the nearest is visited next and the others wait on
    /// the stack with their entry distance, to be skipped if a hit nearer than that has been found by then.
    /// </remarks>
    internal bool Intersect(ref Ray ray)
    {
        if (Primitives.Length == 0) return false;
        Vector3 O = ray.O, D = ray.D;
        Vector128<float> ox = Vector128.Create(O.X), oy = Vector128.Create(O.Y), oz = Vector128.Create(O.Z);
        Vector128<float> idx = Vector128.Create(1f / D.X), idy = Vector128.Create(1f / D.Y), idz = Vector128.Create(1f / D.Z);
        Span<int> stack = stackalloc int[WideStackSize];
        Span<float> stackNear = stackalloc float[WideStackSize];
        Span<float> laneNear = stackalloc float[4];
        WideNode[] nodes = wideNodes;
        int[] children = wideChildren;
        BvhNode[] leaves = Nodes;
        Primitive[] prims = Primitives;
        float tBest = ray.t, uBest = 0, vBest = 0;
        int primBest = -1;
        int sp = 0, code = 0;
        while (true)
        {
            if (code >= 0)
            {
                uint mask = IntersectBoxes(in nodes[code], ox, oy, oz, idx, idy, idz, tBest, out Vector128<float> near);
                if (mask != 0)
                {
                    int first = 4 * code;
                    if ((mask & (mask - 1)) == 0)
                    {
                        code = children[first + BitOperations.TrailingZeroCount(mask)];
                        continue;
                    }
                    int a = BitOperations.TrailingZeroCount(mask);
                    uint rest = mask & (mask - 1);
                    if ((rest & (rest - 1)) == 0)
                    {
                        // Two children entered, the common case: the nearer next, the other waits.
                        int b = BitOperations.TrailingZeroCount(rest);
                        float da = near.GetElement(a), db = near.GetElement(b);
                        if (db < da)
                        {
                            (a, b) = (b, a);
                            (da, db) = (db, da);
                        }
                        stack[sp] = children[first + b];
                        stackNear[sp++] = db;
                        code = children[first + a];
                        continue;
                    }
                    near.CopyTo(laneNear);
                    // Push the entered children sorted so that the nearest is on top, then take it.
                    int bottom = sp;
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
                        stack[j] = children[first + lane];
                        stackNear[j] = d;
                    } while (mask != 0);
                    code = stack[--sp];
                    continue;
                }
            }
            else
            {
                ref BvhNode leaf = ref leaves[~code];
                for (int i = leaf.LeftFirst, end = leaf.LeftFirst + leaf.Count; i < end; i++)
                {
                    float t = prims[i].Intersect(in O, in D, tBest, out float u, out float v);
                    if (t < tBest)
                    {
                        tBest = t;
                        primBest = i;
                        uBest = u;
                        vBest = v;
                    }
                }
            }
            // Next: the nearest waiting child that a hit found since has not put out of reach.
            do
            {
                if (sp == 0)
                {
                    if (primBest < 0) return false;
                    ray.t = tBest;
                    ray.primIdx = primBest;
                    ray.u = uBest;
                    ray.v = vBest;
                    return true;
                }
                sp--;
            } while (stackNear[sp] > tBest);
            code = stack[sp];
        }
    }

    /// <summary>True when any primitive lies on the ray closer than <paramref name="tMax"/> (early exit: shadow rays).</summary>
    internal bool IsOccluded(Vector3 O, Vector3 D, float tMax)
    {
        if (Primitives.Length == 0) return false;
        Vector128<float> ox = Vector128.Create(O.X), oy = Vector128.Create(O.Y), oz = Vector128.Create(O.Z);
        Vector128<float> idx = Vector128.Create(1f / D.X), idy = Vector128.Create(1f / D.Y), idz = Vector128.Create(1f / D.Z);
        Span<int> stack = stackalloc int[WideStackSize];
        WideNode[] nodes = wideNodes;
        int[] children = wideChildren;
        BvhNode[] leaves = Nodes;
        Primitive[] prims = Primitives;
        int sp = 0, code = 0;
        while (true)
        {
            if (code >= 0)
            {
                uint mask = IntersectBoxes(in nodes[code], ox, oy, oz, idx, idy, idz, tMax, out _);
                if (mask != 0)
                {
                    int first = 4 * code;
                    code = children[first + BitOperations.TrailingZeroCount(mask)];
                    mask &= mask - 1;
                    while (mask != 0)
                    {
                        stack[sp++] = children[first + BitOperations.TrailingZeroCount(mask)];
                        mask &= mask - 1;
                    }
                    continue;
                }
            }
            else
            {
                ref BvhNode leaf = ref leaves[~code];
                for (int i = leaf.LeftFirst, end = leaf.LeftFirst + leaf.Count; i < end; i++)
                    if (prims[i].Intersect(in O, in D, tMax, out _, out _) < tMax) return true;
            }
            if (sp == 0) return false;
            code = stack[--sp];
        }
    }
}
