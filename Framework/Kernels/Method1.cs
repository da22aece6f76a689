using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Kernels;

/// <summary>
/// Method 1 (slides 15-16, listing on slide 21): direct light by sampling the hemisphere uniformly.
/// One random direction; if it finds a light, the light's radiance times the BRDF and the cosine,
/// times 2 pi because the hemisphere has an area of 2 pi steradians (the density is 1 / (2 pi)).
/// </summary>
[Kernel("method1", "Method 1 (slide 21): direct light, uniform hemisphere sampling", Order = 1)]
public class Method1(Scene scene) : DirectLightKernel(scene)
{
    protected override Vector3 DirectLight(in Ray ray, Material material, ref Rng rng)
    {
        Vector3 I = ray.I;
        Vector3 R = DiffuseReflection(ray.N, ref rng);
        // the same instant as the camera ray (motion blur)
        Ray rayToHemisphere = new Ray(I + R * EpsilonAt(I), R, 1e34f) { Time = ray.Time };
        Scene.Intersect(ref rayToHemisphere);
        // The slide's "objIdx == LIGHT" test: the light's colour if a light's front (or the sky) was found, else black.
        Vector3 lightColor = Scene.Emittance(rayToHemisphere);
        Vector3 BRDF = material.BRDF(ray, R); // slide 21's material.diffuse * INVPI on a diffuse surface
        float cos_i = Vector3.Dot(R, ray.N);
        return 2.0f * PI * BRDF * lightColor * cos_i;
    }
}
