using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Runtime.Intrinsics;

namespace PathTracing.Acceleration;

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
}
