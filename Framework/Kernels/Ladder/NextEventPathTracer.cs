using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Kernels;

/// <summary>
/// The path tracer of the course's variance-reduction lecture, which follows this one, and the ladder's last step:
/// <see cref="NextEventNoMisPathTracer"/> with one change: multiple importance sampling weighs the two ways a path can find a
/// light, the light sample and the bounce, so that each counts where it is good and nothing is counted twice. With
/// cosine-weighted bounces, Russian roulette by throughput and next event estimation, as Mitsuba's <c>path</c> integrator
/// does. The same image as the other path tracers, with far less noise where lights are small.
/// </summary>
/// <remarks>
/// A light is found two ways. Light sampling picks a point with density p_light (<see cref="Scene.LightPdf(in Ray)"/>, per unit
/// solid angle); the bounce reaches a light with density p_bsdf = cos_i / pi (on a rough metal, its lobe's: <see cref="GlossyReflection.Pdf"/>). Each estimate is weighed by the power
/// heuristic, w = p^2 / (p_light^2 + p_bsdf^2), so the two weights of any one path add up to one and the sum is unbiased:
/// light sampling wins for small, distant lights, the bounce for large, close ones. A light seen by the camera or after a
/// mirror or glass, which light sampling cannot find, counts in full; so does the environment, which it does not sample.
/// </remarks>
[Kernel("pathtracer.nee", "Ladder 4: + MIS, next event estimation weighed against the bounce (the variance-reduction lecture)", Order = 7)]
public class NextEventPathTracer(Scene scene) : Kernel(scene)
{
    public override Vector3 Sample(Ray ray, ref Rng rng)
    {
        Vector3 throughput = Vector3.One, radiance = BLACK;
        if (Scene.MaxDepth == 0) return radiance;
        // The density with which the last bounce chose the ray's direction; 0 after the camera, a mirror or glass,
        // whose directions light sampling cannot pick: what the ray then finds counts in full.
        float bouncePdf = 0;
        for (int depth = 0; depth < Scene.BounceLimit; depth++)
        {
            Scene.Intersect(ref ray);
            if (!ray.Hit) return radiance + throughput * Scene.Environment;
            Material material = Scene.GetMaterial(ray);
            if (material.isLight)
            {
                // this step: a light found by a bounce counts too, weighed against light sampling (as the light sample is, LightSampled)
                radiance += throughput * Scene.Emittance(ray) * BounceWeight(bouncePdf, Scene.LightPdf(ray));
                if (!material.Reflects) return radiance;
            }
            if (!Scene.PathMayContinue(depth)) return radiance;
            Lobe lobe = material.ChooseLobe(rng.RandomFloat());
            if (lobe is Lobe.Diffuse or Lobe.Glossy)
            {
                if (!material.ReflectsFrom(ray)) return radiance;
                // next event estimation: the light this vertex gets straight from a light, before the path goes on
                if (Scene.lightCount > 0) radiance += throughput * LightSampled(ray, material, ref rng);
            }
            // Russian roulette by throughput (RoulettePathTracer)
            throughput *= material.albedo;
            float survival = RussianRoulette.Survival(throughput, depth + 1);
            if (rng.RandomFloat() >= survival) return radiance;
            throughput /= survival;
            switch (lobe)
            {
                case Lobe.Mirror:
                    if (!material.ReflectsFrom(ray)) return radiance;
                    ray = Scattering.Reflected(ray);
                    bouncePdf = 0;
                    continue;
                case Lobe.Dielectric:
                    ray = Scattering.ThroughDielectric(ray, material, ref rng, out float radianceScale);
                    throughput *= radianceScale;
                    bouncePdf = 0;
                    continue;
                case Lobe.Glossy: // slide 11's rough metal: its bounce is weighed against light sampling as a diffuse one is
                    ray = Scattering.GlossyReflected(ray, material, ref rng, out float weight, out bouncePdf);
                    if (weight == 0) return radiance;
                    throughput *= weight;
                    continue;
            }
            // BRDF (albedo / pi) times cos_i over the density cos_i / pi is the albedo, already in the throughput
            Vector3 R = CosineWeightedDiffuseReflection(ray.N, ref rng);
            bouncePdf = CosineWeightedPdf(Vector3.Dot(ray.N, R));
            Vector3 I = ray.I;
            // the bounce happens at the same instant as the ray that arrived (motion blur)
            ray = new Ray(I + R * EpsilonAt(I), R) { Time = ray.Time };
        }
        return radiance;
    }

    /// <summary>
    /// Method 2's estimate at the diffuse or glossy hit of <paramref name="ray"/> (see <see cref="NextEventNoMisPathTracer"/>), weighed
    /// against the bounce that could have found the same point: BRDF * Le * cos_i / p_light * w_light.
    /// </summary>
    private Vector3 LightSampled(in Ray ray, Material material, ref Rng rng)
    {
        if (!NextEventEstimation.VisibleLight(Scene, ray, ref rng, out LightSample light, out float lightPdf)) return BLACK;
        // the density with which the bounce would have found the same direction: the cosine's, or a rough metal's lobe
        float bsdfPdf = material.IsGlossy ? GlossyReflection.Pdf(ray.N, -ray.D, light.L, material.Roughness, material.Distribution) : CosineWeightedPdf(light.cos_i);
        return material.BRDF(ray, light.L) * light.lightColor * (light.cos_i / lightPdf * Weight(lightPdf, bsdfPdf));
    }

    /// <summary>The weight of a light found by a bounce of density <paramref name="bouncePdf"/> (0: not by a diffuse or glossy bounce, weight 1).</summary>
    private float BounceWeight(float bouncePdf, float lightPdf) => bouncePdf == 0 ? 1 : Weight(bouncePdf, lightPdf);

    /// <summary>
    /// The weight of a sample drawn with density <paramref name="pdf"/> where the other strategy has <paramref name="otherPdf"/>:
    /// the power heuristic. The two weights of one path must add up to one, or its light is counted twice or not at all.
    /// </summary>
    protected virtual float Weight(float pdf, float otherPdf) => PowerHeuristic(pdf, otherPdf);

    /// <summary>
    /// Veach's power heuristic (exponent 2) for a sample of density <paramref name="a"/> against the other strategy's
    /// <paramref name="b"/>: a^2 / (a^2 + b^2), written as 1 / (1 + (b / a)^2), which gives 1 for an infinite a and 0 for an
    /// infinite b where a^2 overflows to NaN (a light of nearly no area, such as a sliver triangle of its own, has a density near 1e20 per steradian).
    /// </summary>
    public static float PowerHeuristic(float a, float b)
    {
        float r = b / a;
        return 1 / (1 + r * r);
    }
}
