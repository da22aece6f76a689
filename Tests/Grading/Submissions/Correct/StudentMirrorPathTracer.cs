using System.Numerics;
using PathTracing.Kernels;
using static PathTracing.RTTools;

namespace PathTracing.Assignments;

/// <summary>Exercise 5 as a student solves it: slide 37, a mirror with probability reflectivity.</summary>
[Kernel("student.mirrors", "Exercise 5: your path tracer with mirrors (slide 37)", Order = 14)]
public class StudentMirrorPathTracer(Scene scene) : Kernel(scene)
{
    public override Vector3 Sample(Ray ray, ref Rng rng) => Sample(ray, ref rng, 0);

    private Vector3 Sample(Ray ray, ref Rng rng, int depth)
    {
        Scene.Intersect(ref ray);
        if (!ray.Hit) return Scene.Environment;
        Material material = Scene.GetMaterial(ray);
        if (material.isLight) return Scene.Emittance(ray);
        if (depth >= 64 || (ray.BackFacing && !material.TwoSided)) return BLACK;
        Vector3 I = ray.I;
        if (rng.RandomFloat() < material.Reflectivity)
        {
            Vector3 M = Reflect(ray.D, ray.N);
            return material.albedo * Sample(new Ray(I + M * EPSILON, M), ref rng, depth + 1);
        }
        Vector3 R = DiffuseReflection(ray.N, ref rng);
        Vector3 BRDF = material.albedo / PI;
        Vector3 Ei = Sample(new Ray(I + R * EPSILON, R), ref rng, depth + 1) * Vector3.Dot(ray.N, R);
        return PI * 2.0f * BRDF * Ei;
    }
}
