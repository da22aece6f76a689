using System.Numerics;
using PathTracing.Kernels;
using static PathTracing.RTTools;

namespace PathTracing.Assignments;

/// <summary>Exercise 6 as a student solves it: slide 38, reflect with the Fresnel probability, refract otherwise.</summary>
[Kernel("student.glass", "Exercise 6: your path tracer with glass (slide 38)", Order = 15)]
public class StudentGlassPathTracer(Scene scene) : Kernel(scene)
{
    public override Vector3 Sample(Ray ray, ref Rng rng) => Sample(ray, ref rng, 0);

    private Vector3 Sample(Ray ray, ref Rng rng, int depth)
    {
        Scene.Intersect(ref ray);
        if (!ray.Hit) return Scene.Environment;
        Material material = Scene.GetMaterial(ray);
        if (material.isLight) return Scene.Emittance(ray);
        if (depth >= 64) return BLACK;
        Vector3 I = ray.I;
        float r = rng.RandomFloat();
        if (r < material.Reflectivity + material.Refractivity && r >= material.Reflectivity)
        {
            float n1 = ray.BackFacing ? material.Ior : 1, n2 = ray.BackFacing ? 1 : material.Ior;
            float R = Fresnel(-Vector3.Dot(ray.D, ray.N), n1, n2);
            if (rng.RandomFloat() >= R && Refract(ray.D, ray.N, n1, n2, out Vector3 T))
                return material.albedo * Sample(new Ray(I + T * EPSILON, T), ref rng, depth + 1);
            Vector3 M = Reflect(ray.D, ray.N);
            return material.albedo * Sample(new Ray(I + M * EPSILON, M), ref rng, depth + 1);
        }
        if (ray.BackFacing && !material.TwoSided) return BLACK;
        if (r < material.Reflectivity)
        {
            Vector3 M = Reflect(ray.D, ray.N);
            return material.albedo * Sample(new Ray(I + M * EPSILON, M), ref rng, depth + 1);
        }
        Vector3 D = DiffuseReflection(ray.N, ref rng);
        Vector3 BRDF = material.albedo / PI;
        Vector3 Ei = Sample(new Ray(I + D * EPSILON, D), ref rng, depth + 1) * Vector3.Dot(ray.N, D);
        return PI * 2.0f * BRDF * Ei;
    }
}
