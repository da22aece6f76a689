using System.Numerics;
using PathTracing.Kernels;
using static PathTracing.RTTools;

namespace PathTracing.Assignments;

/// <summary>Exercise 4 as a student solves it: slide 31, recursive, with a depth limit.</summary>
[Kernel("student.pathtracer", "Exercise 4: your path tracer (slide 31)", Order = 13)]
public class StudentPathTracer(Scene scene) : Kernel(scene)
{
    public override Vector3 Sample(Ray ray, ref Rng rng) => Sample(ray, ref rng, 0);

    private Vector3 Sample(Ray ray, ref Rng rng, int depth)
    {
        Scene.Intersect(ref ray);
        if (!ray.Hit) return Scene.Environment;
        Material material = Scene.GetMaterial(ray);
        if (material.isLight) return Scene.Emittance(ray);
        if (depth >= 64 || (ray.BackFacing && !material.TwoSided)) return BLACK;
        Vector3 R = DiffuseReflection(ray.N, ref rng);
        Ray newRay = new Ray(ray.I + R * EPSILON, R);
        Vector3 BRDF = material.albedo / PI;
        Vector3 Ei = Sample(newRay, ref rng, depth + 1) * Vector3.Dot(ray.N, R);
        return PI * 2.0f * BRDF * Ei;
    }
}
