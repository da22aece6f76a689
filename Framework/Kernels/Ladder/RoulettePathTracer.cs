using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Kernels;

/// <summary>
/// The ladder's second step: <see cref="CosinePathTracer"/> with one change: Russian roulette by the path's throughput
/// after a few bounces (<see cref="RussianRoulette"/>, Mitsuba's rule) instead of by the albedo at every hit
/// (slide 36). Slide 36's roulette ends half the paths at a surface of albedo 0.5, on their first bounce, where they
/// carry the most light; this one lets every path make four bounces and then ends it by what it still carries.
/// Each sample costs more rays and has less noise.
/// </summary>
[Kernel("pathtracer.roulette", "Ladder 2: + Russian roulette by throughput from the fifth bounce", Order = 5)]
public class RoulettePathTracer(Scene scene) : Kernel(scene)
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
            if (!Scene.PathMayContinue(depth)) return radiance;
            Lobe lobe = material.ChooseLobe(rng.RandomFloat());
            // this step: Russian roulette by what the path carries after this bounce, from the fifth bounce on
            throughput *= material.albedo;
            float survival = RussianRoulette.Survival(throughput, depth + 1);
            if (rng.RandomFloat() >= survival) return radiance;
            throughput /= survival;
            switch (lobe)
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
            // BRDF (albedo / pi) times cos_i over the density cos_i / pi is the albedo, already in the throughput
            Vector3 R = CosineWeightedDiffuseReflection(ray.N, ref rng);
            Vector3 I = ray.I;
            // the bounce happens at the same instant as the ray that arrived (motion blur)
            ray = new Ray(I + R * EpsilonAt(I), R) { Time = ray.Time };
        }
        return radiance;
    }
}
