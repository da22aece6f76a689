using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Kernels;

/// <summary>
/// The ladder's first step (docs/KERNELS.md, "The ladder"): the slides' path tracer as a loop (<see cref="IterativePathTracer"/>,
/// the same estimator as <see cref="PathTracer"/>) with one change: bounces are drawn by the cosine (importance sampling).
/// A direction at angle theta from the normal is chosen with density cos(theta) / pi, so the BRDF (albedo / pi) times the
/// cosine over that density is the albedo alone: every bounce carries the same weight, and no bounce is wasted on grazing
/// directions that bring back little.
/// </summary>
[Kernel("pathtracer.cosine", "Ladder 1: the path tracer with cosine-weighted bounces", Order = 4)]
public class CosinePathTracer(Scene scene) : Kernel(scene)
{
    public override Vector3 Sample(Ray ray, ref Rng rng)
    {
        Vector3 throughput = Vector3.One, radiance = BLACK;
        if (Scene.MaxDepth == 0) return radiance;
        for (int depth = 0; depth < Scene.BounceLimit; depth++)
        {
            Scene.Intersect(ref ray);
            if (!ray.Hit) return radiance + throughput * Scene.Environment;
            Material material = Scene.GetMaterial(ray);
            if (material.isLight)
            {
                radiance += throughput * Scene.Emittance(ray);
                if (!material.Reflects) return radiance;
            }
            // Russian roulette (slide 36), as in PathTracer
            float survival = material.SurvivalProbability;
            if (!Scene.PathMayContinue(depth) || rng.RandomFloat() >= survival) return radiance;
            throughput *= material.albedo / survival;
            switch (material.ChooseLobe(rng.RandomFloat()))
            {
                case Lobe.Mirror:
                    if (!material.ReflectsFrom(ray)) return radiance;
                    ray = Scattering.Reflected(ray);
                    continue;
                case Lobe.Dielectric:
                    ray = Scattering.ThroughDielectric(ray, material, ref rng, out float radianceScale);
                    throughput *= radianceScale;
                    continue;
                case Lobe.Glossy: // slide 11: a rough mirror reflects about a random microfacet normal
                    if (!material.ReflectsFrom(ray)) return radiance;
                    ray = Scattering.GlossyReflected(ray, material, ref rng, out float weight, out _);
                    if (weight == 0) return radiance;
                    throughput *= weight;
                    continue;
            }
            if (!material.ReflectsFrom(ray)) return radiance;
            // this step: BRDF (albedo / pi) times cos_i over the density cos_i / pi is the albedo, already in the throughput
            Vector3 R = CosineWeightedDiffuseReflection(ray.N, ref rng);
            Vector3 I = ray.I;
            // the bounce happens at the same instant as the ray that arrived (motion blur)
            ray = new Ray(I + R * EpsilonAt(I), R) { Time = ray.Time };
        }
        return radiance;
    }
}
