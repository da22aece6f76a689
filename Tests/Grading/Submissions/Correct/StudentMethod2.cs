using System.Numerics;
using PathTracing.Kernels;
using static PathTracing.RTTools;

namespace PathTracing.Assignments;

/// <summary>Exercise 3 as a student solves it: slide 22.</summary>
[Kernel("student.method2", "Exercise 3: your Method 2 (slide 22)", Order = 12)]
public class StudentMethod2(Scene scene) : Method2(scene)
{
    protected override Vector3 AreaLight(in Ray ray, Material material, ref Rng rng)
    {
        Vector3 I = ray.I;
        LightPoint light = Scene.RandomPointOnLight(ref rng);
        Vector3 L = light.P - I;
        float dist = L.Length();
        L /= dist;
        float cos_o = Vector3.Dot(-L, light.lightNormal);
        float cos_i = Vector3.Dot(L, ray.N);
        if ((cos_o <= 0) || (cos_i <= 0)) return BLACK;
        Ray r = new Ray(I + EPSILON * L, L, dist - 2 * EPSILON);
        if (Scene.IsOccluded(r)) return BLACK;
        Vector3 BRDF = material.diffuse * INVPI;
        float solidAngle = (cos_o * light.LIGHTAREA) / (dist * dist);
        return BRDF * Scene.lightCount * light.lightColor * solidAngle * cos_i;
    }
}
