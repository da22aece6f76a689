using System.Numerics;
using PathTracing.Acceleration;

namespace PathTracing.Acceleration;

/// <summary>
/// The engine behind <see cref="Scene.RandomPointOnLight(ref Rng)"/> and <see cref="Scene.LightPdf(in Ray)"/>: each object whose
/// material emits is one light, however many primitives it has (a mesh, a box, a disk), as in Mitsuba, and a point is
/// picked on it by area; for next event estimation a light that is one sphere is picked by the cone it subtends
/// (<see cref="SphereCone"/>) from a point outside it.
/// </summary>
/// <remarks>
/// Light i's primitives are <c>primitives[start[i] .. start[i + 1])</c>, their areas added up along the way in
/// <c>runningArea</c> in double precision (a light of a million triangles loses nothing to rounding, nor does picking
/// among them, see <see cref="UniformDouble"/>); a light of one primitive never reads it.
/// </remarks>
internal sealed class LightTable
{
    private readonly SceneGeometry geometry;
    private readonly Material[] materials;
    private readonly int[] start;
    private readonly int[] primitives;
    private readonly double[] runningArea;
    private readonly float[] areas;
    /// <summary>Per object, the whole area of the light it is (0 for an object that does not emit).</summary>
    private readonly float[] objectLightArea;
    /// <summary>Per object, the primitive of a light that is one sphere (sampled by its cone where it can be), else -1.</summary>
    private readonly int[] objectSphere;

    /// <summary>
    /// The lights in the order of their first primitives in BVH order (so that a scene whose lights are one primitive each
    /// numbers them as when each primitive was a light, and renders the same bytes), each light's primitives in that order.
    /// </summary>
    public LightTable(SceneGeometry geometry, Material[] materials)
    {
        this.geometry = geometry;
        this.materials = materials;
        ReadOnlySpan<PrimitiveInfo> infos = geometry.Infos;
        var byObject = new List<int>?[materials.Length];
        for (int i = 0; i < infos.Length; i++)
            if (materials[infos[i].Material].isLight) (byObject[infos[i].ObjIdx] ??= []).Add(i);
        var starts = new List<int> { 0 };
        var prims = new List<int>();
        var running = new List<double>();
        var lightAreas = new List<float>();
        objectLightArea = new float[materials.Length];
        objectSphere = new int[materials.Length];
        Array.Fill(objectSphere, -1);
        // (an object's primitives are its own material's: SceneGeometry gives each object the material of its own index)
        var order = Enumerable.Range(0, materials.Length).Where(o => byObject[o] != null).OrderBy(o => byObject[o]![0]);
        foreach (int o in order)
        {
            double area = 0;
            foreach (int prim in byObject[o]!)
            {
                area += geometry.Primitives[prim].Area;
                prims.Add(prim);
                running.Add(area);
            }
            starts.Add(prims.Count);
            lightAreas.Add((float)area);
            objectLightArea[o] = (float)area;
            if (byObject[o]!.Count == 1 && geometry.Primitives[byObject[o]![0]].Kind == PrimitiveKind.Sphere) objectSphere[o] = byObject[o]![0];
        }
        start = starts.ToArray();
        primitives = prims.ToArray();
        runningArea = running.ToArray();
        areas = lightAreas.ToArray();
    }

    /// <summary>How many lights there are (<see cref="Scene.lightCount"/>).</summary>
    public int Count => areas.Length;

    /// <summary>See <see cref="Scene.RandomPointOnLight(ref Rng)"/>.</summary>
    public LightPoint RandomPointOnLight(ref Rng rng) => PointByArea(rng.NextInt(areas.Length), ref rng);

    /// <summary>See <see cref="Scene.RandomPointOnLight(Vector3, ref Rng)"/>.</summary>
    public LightPoint RandomPointOnLight(Vector3 seenFrom, ref Rng rng)
    {
        int pick = rng.NextInt(areas.Length);
        int prim = primitives[start[pick]];
        ref readonly PrimitiveInfo info = ref geometry.Infos[prim];
        if (!ConeOf(info.ObjIdx, seenFrom, out SphereCone cone)) return PointByArea(pick, ref rng);
        float r1 = rng.RandomFloat(), r2 = rng.RandomFloat();
        Vector3 point = cone.Sample(r1, r2, out Vector3 normal);
        if (info.Inward) normal = -normal;
        return new LightPoint(point, normal, areas[pick], materials[info.Material].emittance, info.ObjIdx);
    }

    /// <summary>The cone in which object <paramref name="objIdx"/>, a light that is one sphere, is seen from <paramref name="from"/>; false for any other light, or from inside the sphere.</summary>
    private bool ConeOf(int objIdx, Vector3 from, out SphereCone cone)
    {
        int sphere = objectSphere[objIdx];
        if (sphere < 0)
        {
            cone = default;
            return false;
        }
        ref readonly Primitive p = ref geometry.Primitives[sphere];
        return SphereCone.From(from, p.A, p.RadiusSquared, out cone);
    }

    /// <summary>A point uniformly on the area of light <paramref name="pick"/>.</summary>
    private LightPoint PointByArea(int pick, ref Rng rng)
    {
        int first = start[pick], count = start[pick + 1] - first;
        int prim = primitives[count == 1 ? first : first + ByArea(first, count, UniformDouble(ref rng))];
        ref readonly Primitive p = ref geometry.Primitives[prim];
        ref readonly PrimitiveInfo info = ref geometry.Infos[prim];
        float r1 = rng.RandomFloat(), r2 = rng.RandomFloat();
        Vector3 point, normal, shading;
        switch (p.Kind)
        {
            case PrimitiveKind.Sphere:
                float z = 1 - 2 * r1, s = MathF.Sqrt(MathF.Max(0, 1 - z * z));
                (float sinPhi, float cosPhi) = FastMath.SinCosOfTurns(r2);
                normal = new Vector3(s * cosPhi, s * sinPhi, z);
                point = p.A + MathF.Sqrt(p.RadiusSquared) * normal;
                if (info.Inward) normal = -normal;
                shading = normal;
                break;
            case PrimitiveKind.Quad:
                point = p.A + r1 * p.E1 + r2 * p.E2;
                shading = normal = info.Normal;
                break;
            default:
                float su = MathF.Sqrt(r1), u = su * (1 - r2), v = su * r2;
                point = p.A + u * p.E1 + v * p.E2;
                normal = info.Normal;
                shading = info.CornerNormals >= 0 ? geometry.InterpolatedNormal(info.CornerNormals, u, v) : normal;
                break;
        }
        return new LightPoint(point, normal, areas[pick], materials[info.Material].emittance, info.ObjIdx, shading);
    }

    /// <summary>
    /// Of the <paramref name="count"/> primitives of a light from <paramref name="first"/> on, the one where
    /// <paramref name="u"/> (in [0, 1)) of the light's area falls: the first whose running area exceeds it, so that
    /// a primitive of no area is never picked.
    /// </summary>
    private int ByArea(int first, int count, double u)
    {
        double target = u * runningArea[first + count - 1];
        int lo = 0, hi = count - 1;
        while (lo < hi)
        {
            int mid = (lo + hi) >>> 1;
            if (runningArea[first + mid] > target) hi = mid;
            else lo = mid + 1;
        }
        return lo;
    }

    /// <summary>
    /// A uniform number in [0, 1) of 53 bits, from two draws: with the 24 of <see cref="Rng.RandomFloat"/> a light of ten
    /// million triangles would pick each of them in steps of 2^-24, up to 40% away from its share of the area.
    /// </summary>
    private static double UniformDouble(ref Rng rng) => (((ulong)rng.NextUInt() << 21) | (rng.NextUInt() >> 11)) * Math.ScaleB(1.0, -53);

    /// <summary>See <see cref="Scene.LightPdf(in Ray)"/>.</summary>
    public float LightPdf(in Ray ray)
    {
        if (!ray.Hit || ray.PrimIdx < 0) return 0;
        ref readonly PrimitiveInfo info = ref geometry.Infos[ray.PrimIdx];
        if (!materials[info.Material].isLight) return 0;
        if (ConeOf(info.ObjIdx, ray.O, out SphereCone cone)) return cone.Pdf / areas.Length;
        float cos_o = MathF.Abs(Vector3.Dot(geometry.GeometricNormal(ray.PrimIdx, ray.I), ray.D));
        return LightPdf(ray.t, objectLightArea[info.ObjIdx], cos_o);
    }

    /// <summary>See <see cref="Scene.LightPdf(Vector3, in LightPoint, float, float)"/>.</summary>
    public float LightPdf(Vector3 seenFrom, in LightPoint light, float distance, float cos_o) =>
        ConeOf(light.objIdx, seenFrom, out SphereCone cone) ? cone.Pdf / areas.Length : LightPdf(distance, light.LIGHTAREA, cos_o);

    /// <summary>See <see cref="Scene.LightPdf(float, float, float)"/>.</summary>
    public float LightPdf(float distance, float lightArea, float cos_o) => distance * distance / (areas.Length * lightArea * cos_o);
}
