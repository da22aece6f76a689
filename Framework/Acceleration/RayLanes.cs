using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics;

namespace PathTracing.Acceleration;

internal sealed unsafe partial class Bvh
{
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
}
