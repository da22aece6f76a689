using System.Numerics;
using PathTracing.Kernels;
using static PathTracing.RTTools;

namespace PathTracing.Tests.Grading.Solutions;

/// <summary>What a Method 2 submission gets wrong, or how a correct one differs from the slide.</summary>
public enum Method2Variant
{
    Slide,
    NoCosO,
    NoCosI,
    NoDistanceSquared,
    NoLightCount,
    NoLightArea,
    NoInvPi,
    /// <summary>The shadow ray runs the whole distance to the light (not dist - 2 EPSILON), so it hits the light itself.</summary>
    ShadowRayNotShortened,
    /// <summary>The shadow ray starts exactly at I: it may hit the surface it leaves (self-shadowing).</summary>
    NoEpsilon,
    NoShadowRay,
    /// <summary>Correct: the same estimator written as f * L * cos_i / pdf, with the pdf converted from area to solid angle.</summary>
    PdfForm,
    /// <summary>The solid angle divided by the distance, not by its square: cos_o * LIGHTAREA / dist.</summary>
    DistanceNotSquared,
    /// <summary>cos_o = Dot(L, lightNormal), the sign flipped: negative for every light that faces the point, so no sample gets past the cosine test.</summary>
    CosONegative,
}

/// <summary>Slide 22's Method 2 as a student writes it, with one of the usual mistakes (or a correct variation).</summary>
public sealed class StudentLikeMethod2(Scene scene, Method2Variant variant) : Method2(scene)
{
    protected override Vector3 AreaLight(in Ray ray, Material material, ref Rng rng)
    {
        Vector3 I = ray.I;
        LightPoint light = Scene.RandomPointOnLight(ref rng);
        Vector3 L = light.P - I;
        float dist = L.Length();
        L /= dist;
        float cos_o = Vector3.Dot(variant == Method2Variant.CosONegative ? L : -L, light.lightNormal);
        float cos_i = Vector3.Dot(L, ray.N);
        if ((cos_o <= 0) || (cos_i <= 0)) return BLACK;
        var r = variant switch
        {
            Method2Variant.ShadowRayNotShortened => new Ray(I + EPSILON * L, L, dist),
            Method2Variant.NoEpsilon => new Ray(I, L, dist - 2 * EPSILON),
            _ => new Ray(I + EPSILON * L, L, dist - 2 * EPSILON),
        };
        if (variant != Method2Variant.NoShadowRay && Scene.IsOccluded(r)) return Vector3.Zero;
        Vector3 BRDF = variant == Method2Variant.NoInvPi ? material.diffuse : material.diffuse * INVPI;
        if (variant == Method2Variant.PdfForm)
        {
            float pdfSolidAngle = dist * dist / (cos_o * light.LIGHTAREA * Scene.lightCount);
            return BRDF * light.lightColor * cos_i / pdfSolidAngle;
        }
        float area = variant == Method2Variant.NoLightArea ? 1 : light.LIGHTAREA;
        float distances = variant switch
        {
            Method2Variant.NoDistanceSquared => 1,
            Method2Variant.DistanceNotSquared => dist,
            _ => dist * dist,
        };
        float solidAngle = (variant == Method2Variant.NoCosO ? 1 : cos_o) * area / distances;
        int lights = variant == Method2Variant.NoLightCount ? 1 : Scene.lightCount;
        return BRDF * lights * light.lightColor * solidAngle * (variant == Method2Variant.NoCosI ? 1 : cos_i);
    }
}
