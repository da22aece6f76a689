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
    /// <summary>Russian roulette with survival probability max(albedo), whose survivors are not divided by it.</summary>
    RouletteNotDivided,
    /// <summary>Correct: Russian roulette with a fixed survival probability 0.8 after two bounces, survivors divided by it.</summary>
    RouletteFixedDivided,
    /// <summary>The mirror ray starts exactly at I, not at I + R * EPSILON: it may hit the mirror it leaves.</summary>
    MirrorNoEpsilon,
    /// <summary>A half mirror returns its mirror lobe and its diffuse lobe, both at full weight: twice the energy (at the camera's hit).</summary>
    HalfMirrorBothLobes,
    /// <summary>Correct: a half mirror returns both lobes, each weighted by its probability (reflectivity, 1 - reflectivity), at the camera's hit.</summary>
    HalfMirrorBothLobesWeighted,
    /// <summary>Glass reflects or refracts with probability 1/2 each, and weights neither by R / 0.5 or (1 - R) / 0.5.</summary>
    GlassHalfHalf,
    /// <summary>Correct: glass reflects or refracts with probability 1/2 each, weighted by R / 0.5 and (1 - R) / 0.5.</summary>
    GlassHalfHalfWeighted,
    /// <summary>Schlick's approximation R0 + (1 - R0)(1 - cos)^5 with the incident cosine on both sides (as Ray Tracing in One Weekend), TIR handled.</summary>
    GlassSchlick,
    /// <summary>Schlick's approximation, and Refract's false (total internal reflection) ignored: the zero direction it leaves in T is traced.</summary>
    GlassSchlickRefractFalseIgnored,
    /// <summary>Its own Snell's law and Fresnel equations, with no test for total internal reflection: past the critical angle both are NaN, and the path refracts along a NaN direction.</summary>
    GlassOwnSnellNoTir,
    /// <summary>Correct: its own Snell's law and Fresnel equations, reflecting totally where sin(theta_t) would exceed 1.</summary>
    GlassOwnSnell,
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
        if (!ray.Hit) return Scene.Environment;
        Material material = early ?? Scene.GetMaterial(ray);
        if (material.isLight) return Scene.Emittance(ray);
        if (depth >= maxDepth) return BLACK;
        Lobe lobe = variant switch
        {
            PathVariant.HalfMirrorAsFullMirror when material.Reflectivity > 0 => Lobe.Mirror,
            PathVariant.HalfMirrorAsDiffuse => material.isMirror ? Lobe.Mirror : material.Refractivity > 0 ? Lobe.Dielectric : Lobe.Diffuse,
            _ => material.ChooseLobe(rng.RandomFloat()),
        };
        // Both lobes at the first hit only: followed at every hit, the paths would double at each (2^64 at the depth limit).
        if (variant is PathVariant.HalfMirrorBothLobes or PathVariant.HalfMirrorBothLobesWeighted && depth == 0 &&
            material.Reflectivity is > 0 and < 1 && material.Refractivity == 0)
        {
            if (ray.BackFacing && !material.TwoSided) return BLACK;
            float r = material.Reflectivity;
            bool weighted = variant == PathVariant.HalfMirrorBothLobesWeighted;
            return (weighted ? r : 1) * Mirror(ray, material, ref rng, depth) + (weighted ? 1 - r : 1) * Diffuse(ray, material, ref rng, depth);
        }
        if (lobe == Lobe.Mirror)
        {
            if (ray.BackFacing && !material.TwoSided) return BLACK;
            return Mirror(ray, material, ref rng, depth);
        }
        if (lobe == Lobe.Dielectric) return material.albedo * Dielectric(ray, material, ref rng, depth);
        if (ray.BackFacing && !material.TwoSided) return BLACK;
        return Diffuse(ray, material, ref rng, depth);
    }

    private Vector3 Mirror(in Ray ray, Material material, ref Rng rng, int depth)
    {
        Vector3 M = Reflect(ray.D, ray.N);
        Vector3 tint = variant == PathVariant.MirrorIgnoresTint ? Vector3.One : material.albedo;
        Vector3 from = variant == PathVariant.MirrorNoEpsilon ? ray.I : ray.I + M * EPSILON;
        return tint * Sample(new Ray(from, M), ref rng, depth + 1);
    }

    private Vector3 Diffuse(in Ray ray, Material material, ref Rng rng, int depth)
    {
        Vector3 I = ray.I;
        float survival = 1;
        if (variant == PathVariant.RouletteNotDivided || (variant == PathVariant.RouletteFixedDivided && depth >= 2))
        {
            survival = variant == PathVariant.RouletteNotDivided ? MathF.Min(1, MaxComponent(material.albedo)) : 0.8f;
            if (rng.RandomFloat() >= survival) return BLACK;
            if (variant == PathVariant.RouletteNotDivided) survival = 1;
        }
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
        return (variant == PathVariant.NoTwoPi ? 1 : PI * 2.0f) * BRDF * Ei / survival;
    }

    private Vector3 Dielectric(in Ray ray, Material material, ref Rng rng, int depth)
    {
        bool entering = !ray.BackFacing;
        float n1 = entering ? 1 : material.Ior, n2 = entering ? material.Ior : 1;
        float cosI = -Vector3.Dot(ray.D, ray.N);
        Vector3 I = ray.I;
        if (variant is PathVariant.GlassOwnSnell or PathVariant.GlassOwnSnellNoTir) return OwnOptics(ray, n1, n2, ref rng, depth);
        if (variant is PathVariant.GlassHalfHalf or PathVariant.GlassHalfHalfWeighted) return HalfHalf(ray, n1, n2, ref rng, depth);
        if (variant is PathVariant.GlassSchlick or PathVariant.GlassSchlickRefractFalseIgnored) return Schlick(ray, n1, n2, ref rng, depth);
        float R = variant switch
        {
            PathVariant.GlassAlwaysRefracts => 0,
            PathVariant.FresnelIndicesSwapped => Fresnel(cosI, n2, n1),
            _ => Fresnel(cosI, n1, n2),
        };
        if (rng.RandomFloat() >= R && Refract(ray.D, ray.N, n1, n2, out Vector3 T))
        {
            float weight = variant == PathVariant.GlassWeightsByFresnel ? 1 - R : 1;
            return weight * Sample(new Ray(I + T * EPSILON, T), ref rng, depth + 1);
        }
        Vector3 M = Reflect(ray.D, ray.N);
        float w = variant == PathVariant.GlassWeightsByFresnel ? R : 1;
        return w * Sample(new Ray(I + M * EPSILON, M), ref rng, depth + 1);
    }

    /// <summary>Snell's law and the Fresnel equations written out, as a student who does not use RTTools.Refract and Fresnel does.</summary>
    private Vector3 OwnOptics(in Ray ray, float n1, float n2, ref Rng rng, int depth)
    {
        float eta = n1 / n2, cosI = -Vector3.Dot(ray.D, ray.N);
        float k = 1 - eta * eta * (1 - cosI * cosI);
        Vector3 M = Reflect(ray.D, ray.N), I = ray.I;
        if (k < 0 && variant == PathVariant.GlassOwnSnell) return Sample(new Ray(I + M * EPSILON, M), ref rng, depth + 1);
        float cosT = MathF.Sqrt(k);
        float rs = (n1 * cosI - n2 * cosT) / (n1 * cosI + n2 * cosT), rp = (n2 * cosI - n1 * cosT) / (n2 * cosI + n1 * cosT);
        float R = 0.5f * (rs * rs + rp * rp);
        if (rng.RandomFloat() < R) return Sample(new Ray(I + M * EPSILON, M), ref rng, depth + 1);
        Vector3 T = Vector3.Normalize(eta * ray.D + (eta * cosI - cosT) * ray.N);
        return Sample(new Ray(I + T * EPSILON, T), ref rng, depth + 1);
    }

    private Vector3 HalfHalf(in Ray ray, float n1, float n2, ref Rng rng, int depth)
    {
        float F = Fresnel(-Vector3.Dot(ray.D, ray.N), n1, n2);
        bool weighted = variant == PathVariant.GlassHalfHalfWeighted;
        Vector3 I = ray.I;
        bool refracts = Refract(ray.D, ray.N, n1, n2, out Vector3 T);
        if (rng.RandomFloat() < 0.5f && refracts)
            return (weighted ? (1 - F) / 0.5f : 1) * Sample(new Ray(I + T * EPSILON, T), ref rng, depth + 1);
        Vector3 M = Reflect(ray.D, ray.N);
        // Past the critical angle both halves reflect: the reflected ray then carries all the light.
        return (weighted && refracts ? F / 0.5f : 1) * Sample(new Ray(I + M * EPSILON, M), ref rng, depth + 1);
    }

    private Vector3 Schlick(in Ray ray, float n1, float n2, ref Rng rng, int depth)
    {
        float cosI = -Vector3.Dot(ray.D, ray.N);
        float R0 = (n1 - n2) / (n1 + n2);
        R0 *= R0;
        float schlick = R0 + (1 - R0) * MathF.Pow(1 - cosI, 5);
        Vector3 I = ray.I;
        bool refracts = Refract(ray.D, ray.N, n1, n2, out Vector3 T);
        if (rng.RandomFloat() >= schlick && (refracts || variant == PathVariant.GlassSchlickRefractFalseIgnored))
            return Sample(new Ray(I + T * EPSILON, T), ref rng, depth + 1);
        Vector3 M = Reflect(ray.D, ray.N);
        return Sample(new Ray(I + M * EPSILON, M), ref rng, depth + 1);
    }
}
