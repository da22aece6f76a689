using System.Numerics;
using PathTracing.Kernels;
using static PathTracing.RTTools;

namespace PathTracing.Tests.Grading.Solutions;

/// <summary>
/// Correct: slide 31's path tracer written as a loop with a throughput (slide 36's particle view), no
/// Russian roulette, a depth limit of 64: what a student who dislikes recursion hands in for Exercise 4.
/// </summary>
public sealed class StudentLikeIterativePathTracer(Scene scene) : Kernel(scene)
{
    public override Vector3 Sample(Ray ray, ref Rng rng)
    {
        Vector3 throughput = Vector3.One;
        for (int depth = 0; depth < 64; depth++)
        {
            Scene.Intersect(ref ray);
            if (!ray.Hit) return throughput * Scene.Environment;
            Material material = Scene.GetMaterial(ray);
            if (material.isLight) return throughput * Scene.Emittance(ray);
            if (ray.BackFacing && !material.TwoSided) return BLACK;
            Vector3 R = DiffuseReflection(ray.N, ref rng);
            throughput *= 2 * PI * (material.albedo / PI) * Vector3.Dot(ray.N, R);
            ray = new Ray(ray.I + R * EPSILON, R);
        }
        return BLACK;
    }
}
