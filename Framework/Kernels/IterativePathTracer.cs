using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Kernels;

/// <summary>
/// The same path tracer as <see cref="PathTracer"/> written as a loop (slide 36's particle view): a
/// throughput starts at one and is multiplied by what each surface lets through, until the particle
/// reaches a light, leaves the scene or is absorbed. The same estimator, without recursion.
/// </summary>
[Kernel("pathtracer.iterative", "Path tracer as a loop with a throughput (slide 36)", Order = 8)]
public class IterativePathTracer(Scene scene) : Kernel(scene)
{
    public override Vector3 Sample(Ray ray, ref Rng rng)
    {
        Vector3 throughput = Vector3.One;
        // What the path has brought back so far: only a light that also reflects (a scene file's light with a
        // bsdf) adds to it before the path ends.
        Vector3 radiance = BLACK;
        // A depth limit of 0 allows no path at all, and the image is black, as in Mitsuba.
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
            Vector3 R = DiffuseReflection(ray.N, ref rng);
            // BRDF (albedo / pi) times cos_i over the density 1 / (2 pi); the albedo is already in the throughput.
            throughput *= 2.0f * Vector3.Dot(ray.N, R);
            Vector3 I = ray.I;
            // the bounce happens at the same instant as the ray that arrived (motion blur)
            ray = new Ray(I + R * EpsilonAt(I), R) { Time = ray.Time };
        }
        return radiance;
    }
}
