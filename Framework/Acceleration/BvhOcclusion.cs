using System.Numerics;
using System.Runtime.CompilerServices;

namespace PathTracing.Acceleration;

internal sealed unsafe partial class Bvh
{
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
