using System.Diagnostics;
using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics;

namespace PathTracing.Acceleration;

internal sealed unsafe partial class Bvh
{
    /// <summary>
    /// Deep enough for any wide tree collapsed from a binary tree of depth at most <see cref="StackSize"/>:
    /// each level leaves at most W - 1 siblings on the stack.
    /// </summary>
    private static int WideStackSize<TNode>() where TNode : IWideNode => (TNode.Width - 1) * StackSize + TNode.Width;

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
}
