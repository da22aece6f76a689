using System.Numerics;
using PathTracing.Kernels;
using static PathTracing.RTTools;

namespace PathTracing.Tests.Grading.Solutions;

/// <summary>What a path tracer submission (Exercises 4-6) gets wrong, or how a correct one differs from the slides.</summary>
public enum PathVariant
{
    /// <summary>Correct: slides 31, 37 and 38 as written, with a depth limit and no Russian roulette.</summary>
    Slide,
    NoAlbedo,
    NoTwoPi,
    NoCosI,
    /// <summary>Correct: cosine-weighted bounces divided by their pdf (the cosines and the pi cancel: weight = albedo).</summary>
    CosineWeighted,
    MirrorIgnoresTint,
    /// <summary>Any reflectivity makes the surface a full mirror (if reflectivity &gt; 0).</summary>
    HalfMirrorAsFullMirror,
    /// <summary>Only material.isMirror is a mirror; a half mirror is plain diffuse.</summary>
    HalfMirrorAsDiffuse,
    GlassAlwaysRefracts,
    FresnelIndicesSwapped,
    /// <summary>Chooses reflection with probability R and then also weights it by R (refraction by 1 - R).</summary>
    GlassWeightsByFresnel,
    /// <summary>Reads the material before testing ray.Hit: Scene.GetMaterial throws for a ray that left the scene (objIdx -1).</summary>
    MaterialBeforeHit,
}

/// <summary>
/// The recursive path tracer of slides 31, 37 and 38 as a student writes it, with one of the usual mistakes
/// (or a correct variation). Paths end when they leave the scene, find a light, or after 64 bounces.
/// </summary>
public sealed class StudentLikePathTracer(Scene scene, PathVariant variant, int maxDepth = 64) : Kernel(scene)
{

    public override Vector3 Sample(Ray ray, ref Rng rng) => Sample(ray, ref rng, 0);

    private Vector3 Sample(Ray ray, ref Rng rng, int depth)
    {
        Scene.Intersect(ref ray);
        Material? early = variant == PathVariant.MaterialBeforeHit ? Scene.GetMaterial(ray) : null;
        if (!ray.Hit) return Scene.environment;
        Material material = early ?? Scene.GetMaterial(ray);
        if (material.isLight) return Scene.Emittance(ray);
        if (depth >= maxDepth) return BLACK;
        Vector3 I = ray.I;
        Lobe lobe = variant switch
        {
            PathVariant.HalfMirrorAsFullMirror when material.reflectivity > 0 => Lobe.Mirror,
            PathVariant.HalfMirrorAsDiffuse => material.isMirror ? Lobe.Mirror : material.refractivity > 0 ? Lobe.Dielectric : Lobe.Diffuse,
            _ => material.ChooseLobe(rng.RandomFloat()),
        };
        if (lobe == Lobe.Mirror)
        {
            if (ray.backFacing && !material.twoSided) return BLACK;
            Vector3 M = Reflect(ray.D, ray.N);
            Vector3 tint = variant == PathVariant.MirrorIgnoresTint ? Vector3.One : material.albedo;
            return tint * Sample(new Ray(I + M * EPSILON, M), ref rng, depth + 1);
        }
        if (lobe == Lobe.Dielectric) return material.albedo * Dielectric(ray, material, ref rng, depth);
        if (ray.backFacing && !material.twoSided) return BLACK;
        if (variant == PathVariant.CosineWeighted)
        {
            Vector3 C = CosineWeightedDiffuseReflection(ray.N, ref rng);
            // BRDF * L * cos / pdf = (albedo / pi) * L * cos / (cos / pi) = albedo * L
            return material.albedo * Sample(new Ray(I + C * EPSILON, C), ref rng, depth + 1);
        }
        Vector3 R = DiffuseReflection(ray.N, ref rng);
        Vector3 BRDF = variant == PathVariant.NoAlbedo ? new Vector3(INVPI) : material.albedo / PI;
        float cos = variant == PathVariant.NoCosI ? 1 : Vector3.Dot(ray.N, R);
        Vector3 Ei = Sample(new Ray(I + R * EPSILON, R), ref rng, depth + 1) * cos;
        return (variant == PathVariant.NoTwoPi ? 1 : PI * 2.0f) * BRDF * Ei;
    }

    private Vector3 Dielectric(in Ray ray, Material material, ref Rng rng, int depth)
    {
        bool entering = !ray.backFacing;
        float n1 = entering ? 1 : material.ior, n2 = entering ? material.ior : 1;
        float cosI = -Vector3.Dot(ray.D, ray.N);
        float R = variant switch
        {
            PathVariant.GlassAlwaysRefracts => 0,
            PathVariant.FresnelIndicesSwapped => Fresnel(cosI, n2, n1),
            _ => Fresnel(cosI, n1, n2),
        };
        Vector3 I = ray.I;
        if (rng.RandomFloat() >= R && Refract(ray.D, ray.N, n1, n2, out Vector3 T))
        {
            float weight = variant == PathVariant.GlassWeightsByFresnel ? 1 - R : 1;
            return weight * Sample(new Ray(I + T * EPSILON, T), ref rng, depth + 1);
        }
        Vector3 M = Reflect(ray.D, ray.N);
        float w = variant == PathVariant.GlassWeightsByFresnel ? R : 1;
        return w * Sample(new Ray(I + M * EPSILON, M), ref rng, depth + 1);
    }
}
