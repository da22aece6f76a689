using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Kernels;

/// <summary>
/// The ladder's third step: <see cref="RoulettePathTracer"/> with one change: next event estimation. At each diffuse vertex
/// a shadow ray to a random point on a light (Method 2, slide 22) adds the light that comes straight from it, before the
/// path bounces on; the bounce then no longer counts a light it happens to find, or that light would be counted twice.
/// Only after the camera, a mirror, glass or a rough metal does a light found by the path count, since light sampling cannot
/// pick the first three's directions; the environment, which it does not sample, always counts. Without MIS one strategy must
/// own each vertex's light, and on a rough metal, whose lobe can be as sharp as a mirror's, the bounce is the safe one; the
/// next step (MIS) weighs the two there too.
/// </summary>
/// <remarks>
/// Light sampling is best for small lights and poor for large, close ones, whose direct light it gets by points at
/// grazing angles or close by (cos_o / dist^2 varies widely); <see cref="NextEventPathTracer"/> weighs the two ways.
/// </remarks>
[Kernel("pathtracer.nee-nomis", "Ladder 3: + next event estimation (a shadow ray at each diffuse vertex), no MIS", Order = 6)]
public class NextEventNoMisPathTracer(Scene scene) : Kernel(scene)
{
    public override Vector3 Sample(Ray ray, ref Rng rng)
    {
        Vector3 throughput = Vector3.One, radiance = BLACK;
        if (Scene.MaxDepth == 0) return radiance;
        // True after the camera, a mirror, glass or a rough metal: a light found there counts. After a diffuse bounce it does not, since
        // next event estimation at that vertex has counted it already.
        bool countEmission = true;
        for (int depth = 0; depth < Scene.BounceLimit; depth++)
        {
            Scene.Intersect(ref ray);
            if (!ray.Hit) return radiance + throughput * Scene.Environment;
            Material material = Scene.GetMaterial(ray);
            if (material.isLight)
            {
                if (countEmission) radiance += throughput * Scene.Emittance(ray);
                if (!material.Reflects) return radiance;
            }
            if (!Scene.PathMayContinue(depth)) return radiance;
            Lobe lobe = material.ChooseLobe(rng.RandomFloat());
            if (lobe == Lobe.Diffuse)
            {
                if (!material.ReflectsFrom(ray)) return radiance;
                // this step: next event estimation, the light this vertex gets straight from a light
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
                    countEmission = true;
                    continue;
                case Lobe.Dielectric:
                    ray = Scattering.ThroughDielectric(ray, material, ref rng, out float radianceScale);
                    throughput *= radianceScale;
                    countEmission = true;
                    continue;
                case Lobe.Glossy: // a rough metal is left to its bounce, as a mirror is: weighing the two ways is the next step's
                    if (!material.ReflectsFrom(ray)) return radiance;
                    ray = Scattering.GlossyReflected(ray, material, ref rng, out float weight, out _);
                    if (weight == 0) return radiance;
                    throughput *= weight;
                    countEmission = true;
                    continue;
            }
            // BRDF (albedo / pi) times cos_i over the density cos_i / pi is the albedo, already in the throughput
            Vector3 R = CosineWeightedDiffuseReflection(ray.N, ref rng);
            countEmission = false;
            Vector3 I = ray.I;
            // the bounce happens at the same instant as the ray that arrived (motion blur)
            ray = new Ray(I + R * EpsilonAt(I), R) { Time = ray.Time };
        }
        return radiance;
    }

    /// <summary>
    /// Method 2's estimate at the diffuse hit of <paramref name="ray"/>, for a light point picked with density p_light per unit
    /// solid angle: BRDF * Le * cos_i / p_light (slide 22's solid angle A cos_o / dist^2 over lightCount is 1 / p_light).
    /// </summary>
    private Vector3 LightSampled(in Ray ray, Material material, ref Rng rng)
    {
        if (!NextEventEstimation.VisibleLight(Scene, ray, ref rng, out LightSample light, out float lightPdf)) return BLACK;
        return material.diffuse * INVPI * light.lightColor * (light.cos_i / lightPdf);
    }
}
