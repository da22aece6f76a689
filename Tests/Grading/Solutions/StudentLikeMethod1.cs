using System.Numerics;
using PathTracing.Kernels;
using static PathTracing.RTTools;

namespace PathTracing.Tests.Grading.Solutions;

/// <summary>What a Method 1 submission gets wrong, or how a correct one differs from the slide.</summary>
public enum Method1Variant
{
    Slide,
    NoTwoPi,
    NoInvPi,
    NoCosI,
    NoEpsilon,
    CosineWeightedWithoutPdf,
    /// <summary>Correct: cosine-weighted directions, divided by their pdf cos(theta) / pi.</summary>
    CosineWeightedOverPdf,
}

/// <summary>Slide 21's Method 1 as a student writes it, with one of the usual mistakes (or a correct variation).</summary>
public sealed class StudentLikeMethod1(Scene scene, Method1Variant variant) : DirectLightKernel(scene)
{
    protected override Vector3 DirectLight(in Ray ray, Material material, ref Rng rng)
    {
        Vector3 I = ray.I;
        bool cosine = variant is Method1Variant.CosineWeightedWithoutPdf or Method1Variant.CosineWeightedOverPdf;
        Vector3 R = cosine ? CosineWeightedDiffuseReflection(ray.N, ref rng) : DiffuseReflection(ray.N, ref rng);
        var rayToHemisphere = new Ray(variant == Method1Variant.NoEpsilon ? I : I + R * EPSILON, R, 1e34f);
        Scene.Intersect(ref rayToHemisphere);
        Vector3 lightColor = Scene.Emittance(rayToHemisphere);
        Vector3 BRDF = variant == Method1Variant.NoInvPi ? material.diffuse : material.diffuse * INVPI;
        float cos_i = variant == Method1Variant.NoCosI ? 1 : Vector3.Dot(R, ray.N);
        if (variant == Method1Variant.CosineWeightedOverPdf)
            return BRDF * lightColor * cos_i / CosineWeightedPdf(Vector3.Dot(R, ray.N));
        float scale = variant == Method1Variant.NoTwoPi ? 1 : 2 * PI;
        return scale * BRDF * lightColor * cos_i;
    }
}
