using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Kernels;

/// <summary>
/// The path tracer of slides 31, 37 and 38, recursive as on the slides: a ray that leaves the scene brings back the
/// environment (black on the slides), a ray that hits a light its emittance; otherwise the path goes on, as a mirror,
/// through glass, or in a random diffuse direction.
/// </summary>
/// <remarks>
/// Unbiased at any depth: instead of a depth cap, Russian roulette ends paths (slide 36). A scene may set a shorter
/// <see cref="Scene.MaxDepth"/> (a Mitsuba file's <c>max_depth</c>); then the image leaves out the longer paths, as
/// Mitsuba's does. The rules shared with Mitsuba are in docs/KERNELS.md.
/// </remarks>
[Kernel("pathtracer", "Path tracer (slides 31, 37, 38): diffuse, mirrors, glass, rough metal; recursive", Order = 3)]
public class PathTracer(Scene scene) : Kernel(scene)
{
    /// <remarks>A scene's <see cref="Scene.MaxDepth"/> of 0 allows no path at all, and the image is black, as in Mitsuba.</remarks>
    public override Vector3 Sample(Ray ray, ref Rng rng) => Scene.MaxDepth == 0 ? BLACK : Sample(ref ray, ref rng, 0);

    /// <summary>The slides' <c>Sample(ray)</c>, for a path that has bounced <paramref name="depth"/> times.</summary>
    protected Vector3 Sample(ref Ray ray, ref Rng rng, int depth) // SPEEDTRIX: the ray by ref (docs/PERFORMANCE.md, "Passing the ray")
    {
        // trace ray
        Scene.Intersect(ref ray);
        // terminate if ray left the scene
        if (!ray.Hit) return Scene.Environment;
        Material material = Scene.GetMaterial(ray);
        // terminate if we hit a light source (a scene file's light may also reflect: it then adds what it emits)
        Vector3 emitted = material.isLight ? Scene.Emittance(ray) : BLACK;
        if (material.isLight && !material.Reflects) return emitted;
        // Russian roulette (slide 36): the particle is absorbed with probability 1 - albedo; a survivor carries 1 / survival more
        float survival = material.SurvivalProbability;
        if (!Scene.PathMayContinue(depth) || rng.RandomFloat() >= survival) return emitted;
        // surface interaction
        switch (material.ChooseLobe(rng.RandomFloat()))
        {
            case Lobe.Mirror: // slide 37
                if (!material.ReflectsFrom(ray)) return emitted;
                // continue in fixed direction
                Ray r = Scattering.Reflected(ray);
                return emitted + material.albedo / survival * Sample(ref r, ref rng, depth + 1);
            case Lobe.Dielectric: // slide 38: Fresnel picks reflection or refraction
                Ray through = Scattering.ThroughDielectric(ray, material, ref rng, out float radianceScale);
                return emitted + material.albedo * (radianceScale / survival) * Sample(ref through, ref rng, depth + 1);
            case Lobe.Glossy: // slide 11: a rough mirror reflects about a random microfacet normal
                if (!material.ReflectsFrom(ray)) return emitted;
                Ray glossy = Scattering.GlossyReflected(ray, material, ref rng, out float weight, out _);
                if (weight == 0) return emitted;
                return emitted + material.albedo * (weight / survival) * Sample(ref glossy, ref rng, depth + 1);
        }
        if (!material.ReflectsFrom(ray)) return emitted;
        // continue in random direction
        Vector3 I = ray.I;
        Vector3 R = DiffuseReflection(ray.N, ref rng);
        // the bounce happens at the same instant as the ray that arrived (motion blur)
        Ray newRay = new Ray(I + R * EpsilonAt(I), R) { Time = ray.Time };
        // update throughput
        Vector3 BRDF = material.albedo / PI;
        // PI * 2 * BRDF * Ei with Ei = Sample(newRay) * dot(N, R), the irradiance, the factors taken in another order (docs/PERFORMANCE.md)
        return emitted + PI * 2.0f * BRDF * Vector3.Dot(ray.N, R) / survival * Sample(ref newRay, ref rng, depth + 1);
    }
}
