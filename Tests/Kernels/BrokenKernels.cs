using System.Numerics;
using PathTracing.Kernels;
using static PathTracing.RTTools;

namespace PathTracing.Tests.Kernels;

/// <summary>Method 1 with cos(theta_i) dropped: a deliberate mistake the reference comparisons must catch.</summary>
internal sealed class Method1WithoutCosine(Scene scene) : Method1(scene)
{
    protected override Vector3 DirectLight(in Ray ray, Material material, ref Rng rng)
    {
        Vector3 R = DiffuseReflection(ray.N, ref rng);
        Ray rayToHemisphere = new Ray(ray.I + R * EPSILON, R, 1e34f);
        Scene.Intersect(ref rayToHemisphere);
        return 2.0f * PI * material.diffuse * INVPI * Scene.Emittance(rayToHemisphere);
    }
}

/// <summary>Method 1 with the 2 pi dropped: the estimate is 1 / (2 pi) of the truth.</summary>
internal sealed class Method1Without2Pi(Scene scene) : Method1(scene)
{
    protected override Vector3 DirectLight(in Ray ray, Material material, ref Rng rng) =>
        base.DirectLight(in ray, material, ref rng) / (2 * PI);
}

/// <summary>Method 2 with cos(theta_o) at the light dropped.</summary>
internal sealed class Method2WithoutLightCosine(Scene scene) : Method2(scene)
{
    protected override Vector3 AreaLight(in Ray ray, Material material, ref Rng rng)
    {
        Vector3 I = ray.I;
        LightPoint light = Scene.RandomPointOnLight(ref rng);
        Vector3 L = light.P - I;
        float dist = L.Length();
        L /= dist;
        float cos_i = Vector3.Dot(L, ray.N);
        if (cos_i <= 0 || Vector3.Dot(-L, light.lightNormal) <= 0) return BLACK;
        if (Scene.IsOccluded(new Ray(I + EPSILON * L, L, dist - 2 * EPSILON))) return BLACK;
        return material.diffuse * INVPI * Scene.lightCount * light.lightColor * (light.LIGHTAREA / (dist * dist)) * cos_i;
    }
}

/// <summary>A path tracer that forgets cos(theta_i) on every diffuse bounce.</summary>
internal sealed class PathTracerWithoutCosine(Scene scene) : Kernel(scene)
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
            float survival = MathF.Min(1f, MaxComponent(material.albedo));
            if (rng.RandomFloat() >= survival) return BLACK;
            Vector3 R = DiffuseReflection(ray.N, ref rng);
            throughput *= material.albedo / survival * 2.0f;
            ray = new Ray(ray.I + R * EPSILON, R);
        }
        return BLACK;
    }
}

/// <summary>Method 2 that forgets to multiply by the number of lights it picks from.</summary>
internal sealed class Method2WithoutLightCount(Scene scene) : Method2(scene)
{
    protected override Vector3 AreaLight(in Ray ray, Material material, ref Rng rng) =>
        base.AreaLight(in ray, material, ref rng) / Scene.lightCount;
}

/// <summary>Next event estimation without multiple importance sampling: a light found both ways counts twice.</summary>
internal sealed class NextEventWithoutMis(Scene scene) : NextEventPathTracer(scene)
{
    protected override float Weight(float pdf, float otherPdf) => 1;
}
