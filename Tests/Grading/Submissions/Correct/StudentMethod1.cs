using System.Numerics;
using PathTracing.Kernels;
using static PathTracing.RTTools;

namespace PathTracing.Assignments;

/// <summary>Exercise 2 as a student solves it: slide 21.</summary>
[Kernel("student.method1", "Exercise 2: your Method 1 (slide 21)", Order = 11)]
public class StudentMethod1(Scene scene) : DirectLightKernel(scene)
{
    protected override Vector3 DirectLight(in Ray ray, Material material, ref Rng rng)
    {
        Vector3 R = DiffuseReflection(ray.N, ref rng);
        var rayToHemisphere = new Ray(ray.I + R * EPSILON, R, 1e34f);
        Scene.Intersect(ref rayToHemisphere);
        Vector3 lightColor = Scene.Emittance(rayToHemisphere);
        Vector3 BRDF = material.diffuse * INVPI;
        float cos_i = Vector3.Dot(R, ray.N);
        return 2.0f * PI * BRDF * lightColor * cos_i;
    }
}
