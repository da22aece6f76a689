// handout: framework (the student edition keeps Method 2 as the base of Exercise 3, its listing fenced by #if HANDOUT)
using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Kernels;

/// <summary>
/// Method 2 (slides 17-20, listing on slide 22): direct light by sampling the lights' area. A random
/// point on a random light; if it is visible, its radiance times the BRDF, the cosine at the surface
/// and the light's solid angle A cos(theta_o) / dist^2, times the number of lights (the pick's 1 / lightCount).
/// </summary>
/// <remarks>
/// A uniform environment has no area to sample; its light is gathered as Method 1 does, by one
/// hemisphere direction that escapes the scene.
/// </remarks>
#if HANDOUT
public abstract class Method2(Scene scene) : DirectLightKernel(scene)
#else
[Kernel("method2", "Method 2 (slide 22): direct light, light (area) sampling", Order = 2)]
public class Method2(Scene scene) : DirectLightKernel(scene)
#endif
{
    protected override Vector3 DirectLight(in Ray ray, Material material, ref Rng rng)
    {
        Vector3 direct = Scene.lightCount > 0 ? AreaLight(ray, material, ref rng) : BLACK;
        if (Scene.HasEnvironment) direct += EnvironmentLight(ray, material, ref rng);
        return direct;
    }

#if HANDOUT
    /// <summary>The listing of slide 22: Exercise 3.</summary>
    protected abstract Vector3 AreaLight(in Ray ray, Material material, ref Rng rng);
#else
    /// <summary>The listing of slide 22: its first lines, up to the shadow ray, are <see cref="VisibleLight(Scene, in Ray, ref Rng, out LightSample)"/>.</summary>
    protected virtual Vector3 AreaLight(in Ray ray, Material material, ref Rng rng)
    {
        // construct vector to random point on light; if it is in front, trace shadow ray
        if (!VisibleLight(Scene, ray, ref rng, out LightSample light)) return BLACK;
        // light is visible (V(p,p')=1); calculate transport
        Vector3 BRDF = material.BRDF(ray, light.L); // slide 22's material.diffuse * INVPI on a diffuse surface
        float solidAngle = (light.cos_o * light.LIGHTAREA) / (light.dist * light.dist);
        return BRDF * Scene.lightCount * light.lightColor * solidAngle * light.cos_i;
    }

    /// <summary>
    /// Slide 22's first lines: a random point on a random light, seen from the hit of <paramref name="ray"/>; false when the
    /// light is behind the surface point or faces away from it, or a shadow ray finds something in between. Next event
    /// estimation takes its light samples here too.
    /// </summary>
    public static bool VisibleLight(Scene scene, in Ray ray, ref Rng rng, out LightSample sample) =>
        VisibleLight(scene, ray, scene.RandomPointOnLight(ref rng), out sample);

    /// <summary>
    /// The same for a point <paramref name="light"/> picked another way: next event estimation's (<see cref="NextEventEstimation"/>),
    /// which picks a point on a sphere light by the cone the sphere subtends.
    /// </summary>
    public static bool VisibleLight(Scene scene, in Ray ray, in LightPoint light, out LightSample sample)
    {
        Vector3 I = ray.I;
        // construct vector to random point on light
        Vector3 L = light.P - I;
        float dist = L.Length();
        L /= dist;
        float cos_o = light.Cosine(-L); // the slide's Dot(-L, lightNormal), and right on a smooth mesh too (see LightPoint.Cosine)
        float cos_i = Vector3.Dot(L, ray.N);
        sample = new LightSample(light.lightColor, light.LIGHTAREA, dist, cos_o, cos_i, L);
        // the slide's (cos_o <= 0) || (cos_i <= 0), written so that a NaN (a light point at I) is refused too
        if (!(cos_o > 0) || !(cos_i > 0)) return false;
        // light is not behind surface point, trace shadow ray (IsOccluded: Intersect that stops at the first hit)
        // (EPSILON on the slide; the offset grows with the coordinates, see EpsilonAt: at either end of the shadow ray)
        float epsilon = MathF.Max(EpsilonAt(I), EpsilonAt(light.P));
        // at the same instant as the ray that found I (motion blur: what moves casts its shadow from where it is then)
        return !scene.IsOccluded(new Ray(I + epsilon * L, L, dist - 2 * epsilon) { Time = ray.Time });
    }
#endif

    private Vector3 EnvironmentLight(in Ray ray, Material material, ref Rng rng)
    {
        Vector3 R = DiffuseReflection(ray.N, ref rng);
        Vector3 I = ray.I;
        Ray toSky = new Ray(I + R * EpsilonAt(I), R) { Time = ray.Time }; // the same instant (motion blur)
        if (Scene.IsOccluded(toSky)) return BLACK;
        // Method 1's estimate, for the sky: 2 pi times the BRDF, the light and the cosine
        return 2.0f * PI * material.BRDF(ray, R) * Scene.Environment * Vector3.Dot(R, ray.N);
    }
}
