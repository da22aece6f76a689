using PathTracing.Assignments.Grading;
using PathTracing.Kernels;

namespace PathTracing.Tests.Grading.Solutions;

/// <summary>
/// A submission for one exercise: the reference everywhere else. <paramref name="Diagnosis"/> is a phrase the failure
/// message of some grader must contain (wrong solutions only), so the test proves the message names the mistake.
/// </summary>
public sealed record CatalogueEntry(string Name, Exercise Exercise, Submission Submission, string? Diagnosis = null)
{
    public override string ToString() => Name;
}

/// <summary>
/// The solutions the graders are proven against: wrong ones that students really write, each of which must lose
/// points, and correct alternatives to the reference code, each of which must earn full marks.
/// </summary>
public static class Catalogue
{
    private static Submission With(string name, HemisphereSampler sampler) => Submission.Reference with { Name = name, DiffuseReflection = sampler };

    private static Submission M1(string name, Method1Variant v) => Submission.Reference with { Name = name, Method1 = s => new StudentLikeMethod1(s, v) };

    private static Submission M2(string name, Method2Variant v) => Submission.Reference with { Name = name, Method2 = s => new StudentLikeMethod2(s, v) };

    private static Submission Path(string name, PathVariant v)
    {
        Func<Scene, IKernel> kernel = s => new StudentLikePathTracer(s, v);
        return Submission.Reference with { Name = name, PathTracer = kernel, Mirrors = kernel, Glass = kernel };
    }

    public static IReadOnlyList<CatalogueEntry> Wrong { get; } =
    [
        new("sampler: the whole sphere, not the hemisphere", Graders.DiffuseReflection, With("whole sphere", Samplers.WholeSphere), "whole sphere"),
        new("sampler: a normalised random point of the cube", Graders.DiffuseReflection, With("normalised cube", Samplers.NormalisedCube), "cube"),
        new("sampler: around +z whatever the normal", Graders.DiffuseReflection, With("ignores N", Samplers.IgnoresNormal), "fixed axis"),
        new("sampler: theta uniform instead of cos(theta)", Graders.DiffuseReflection, With("uniform theta", Samplers.UniformTheta), "theta uniform"),
        new("sampler: cosine-weighted instead of uniform", Graders.DiffuseReflection, With("cosine-weighted", Samplers.CosineWeighted), "cosine-weighted"),
        new("sampler: rejection sampling without normalising", Graders.DiffuseReflection, With("not normalised", Samplers.RejectionNotNormalised), "normalise"),
        new("Method 1: forgets the 2 pi", Graders.Method1, M1("M1 no 2 pi", Method1Variant.NoTwoPi), "1/(2 pi)"),
        new("Method 1: forgets the 1/pi of the BRDF", Graders.Method1, M1("M1 no 1/pi", Method1Variant.NoInvPi), "albedo / pi"),
        new("Method 1: forgets cos(theta_i)", Graders.Method1, M1("M1 no cos", Method1Variant.NoCosI), "cos(theta_i)"),
        new("Method 1: no epsilon offset (the ray hits its own surface)", Graders.Method1, M1("M1 no epsilon", Method1Variant.NoEpsilon), "EPSILON"),
        new("Method 1: cosine-weighted directions with the uniform 2 pi", Graders.Method1, M1("M1 cosine no pdf", Method1Variant.CosineWeightedWithoutPdf), "4/3"),
        new("Method 2: forgets cos(theta_o)", Graders.Method2, M2("M2 no cos_o", Method2Variant.NoCosO), "cos(theta_o) = Dot(-L, lightNormal), is missing"),
        new("Method 2: forgets cos(theta_i)", Graders.Method2, M2("M2 no cos_i", Method2Variant.NoCosI), "cos(theta_i)"),
        new("Method 2: forgets 1/dist^2", Graders.Method2, M2("M2 no 1/d^2", Method2Variant.NoDistanceSquared), "dist^2"),
        new("Method 2: forgets the light count", Graders.Method2, M2("M2 no lightCount", Method2Variant.NoLightCount), "lightCount"),
        new("Method 2: forgets the light's area", Graders.Method2, M2("M2 no LIGHTAREA", Method2Variant.NoLightArea), "LIGHTAREA"),
        new("Method 2: forgets the 1/pi of the BRDF", Graders.Method2, M2("M2 no 1/pi", Method2Variant.NoInvPi), "albedo / pi"),
        new("Method 2: shadow ray not shortened (hits the light)", Graders.Method2, M2("M2 shadow ray too long", Method2Variant.ShadowRayNotShortened),
            "dist - 2 * EPSILON"),
        new("Method 2: shadow ray without epsilon offset (self-shadowing)", Graders.Method2, M2("M2 no epsilon", Method2Variant.NoEpsilon), "EPSILON"),
        new("Method 2: no shadow ray at all", Graders.Method2, M2("M2 no shadow ray", Method2Variant.NoShadowRay), "shadows are missing"),
        new("Method 2: divides by the distance, not by its square", Graders.Method2, M2("M2 1/d", Method2Variant.DistanceNotSquared),
            "divided by dist, not by dist^2"),
        new("Method 2: cos_o always negative (Dot(L, lightNormal)), so no shadow ray is ever traced", Graders.Method2,
            M2("M2 cos_o sign", Method2Variant.CosONegative), "no shadow ray was traced"),
        new("path tracer: forgets the albedo", Graders.PathTracer, Path("PT no albedo", PathVariant.NoAlbedo), "albedo is missing"),
        new("path tracer: forgets the 2 pi", Graders.PathTracer, Path("PT no 2 pi", PathVariant.NoTwoPi), "1/(2 pi)"),
        new("path tracer: forgets cos(theta_i)", Graders.PathTracer, Path("PT no cos", PathVariant.NoCosI), "cos(theta_i)"),
        new("path tracer: Russian roulette whose survivors are not divided by the survival probability", Graders.PathTracer,
            Path("PT roulette undivided", PathVariant.RouletteNotDivided), "divided by its survival probability"),
        new("path tracer: reads the material before testing ray.Hit (an exception, named at the student's line)", Graders.PathTracer,
            Path("PT material first", PathVariant.MaterialBeforeHit), "in StudentLikePathTracer.Sample, StudentLikePathTracer.cs line"),
        new("mirror: ignores its tint", Graders.Mirrors, Path("mirror untinted", PathVariant.MirrorIgnoresTint), "tint"),
        new("mirror: a half mirror is a full mirror", Graders.Mirrors, Path("half mirror full", PathVariant.HalfMirrorAsFullMirror), "full mirror"),
        new("mirror: a half mirror is diffuse", Graders.Mirrors, Path("half mirror diffuse", PathVariant.HalfMirrorAsDiffuse), "treated as diffuse"),
        new("mirror: the reflected ray starts exactly at I (no epsilon)", Graders.Mirrors, Path("mirror no epsilon", PathVariant.MirrorNoEpsilon),
            "hits the mirror it leaves"),
        new("mirror: a half mirror returns both lobes at full weight (twice the energy)", Graders.Mirrors,
            Path("half mirror both lobes", PathVariant.HalfMirrorBothLobes), "both lobes at full weight"),
        new("glass: always refracts", Graders.Glass, Path("glass always refracts", PathVariant.GlassAlwaysRefracts), "always refracts"),
        new("glass: Fresnel with the indices swapped", Graders.Glass, Path("glass indices swapped", PathVariant.FresnelIndicesSwapped), "swapped"),
        new("glass: the chosen ray also weighted by Fresnel", Graders.Glass, Path("glass weighted twice", PathVariant.GlassWeightsByFresnel), "weighted"),
        new("glass: reflects or refracts 50/50, without the weights R / 0.5 and (1 - R) / 0.5", Graders.Glass,
            Path("glass 50/50", PathVariant.GlassHalfHalf), "probability 1/2 whatever the angle"),
        new("glass: Schlick's approximation instead of the Fresnel equations", Graders.Glass, Path("glass Schlick", PathVariant.GlassSchlick),
            "Schlick's approximation"),
        new("glass: its own Snell's law with no test for total internal reflection (a NaN direction)", Graders.Glass,
            Path("glass own Snell, no TIR", PathVariant.GlassOwnSnellNoTir), "total internal reflection"),
        new("glass: Schlick, and Refract's false (total internal reflection) ignored", Graders.Glass,
            Path("glass Refract false ignored", PathVariant.GlassSchlickRefractFalseIgnored), "total internal reflection"),
    ];

    public static IReadOnlyList<CatalogueEntry> Correct { get; } =
    [
        new("sampler: rejection-sampled unit ball, normalised", Graders.DiffuseReflection, With("rejection", Samplers.Rejection)),
        new("sampler: uniform sphere flipped into the hemisphere", Graders.DiffuseReflection, With("flipped sphere", Samplers.FlippedSphere)),
        new("Method 1: slide 21 as written", Graders.Method1, M1("M1 slide", Method1Variant.Slide)),
        new("Method 1: cosine-weighted directions divided by their pdf", Graders.Method1, M1("M1 cosine / pdf", Method1Variant.CosineWeightedOverPdf)),
        new("Method 2: slide 22 as written", Graders.Method2, M2("M2 slide", Method2Variant.Slide)),
        new("Method 2: written with the pdf in solid angle", Graders.Method2, M2("M2 pdf form", Method2Variant.PdfForm)),
        new("path tracer: slide 31 as written, depth limit 64, no Russian roulette", Graders.PathTracer, Path("PT slide", PathVariant.Slide)),
        new("path tracer: cosine-weighted bounces divided by their pdf", Graders.PathTracer, Path("PT cosine", PathVariant.CosineWeighted)),
        new("path tracer: Russian roulette with a fixed survival probability, survivors divided by it", Graders.PathTracer,
            Path("PT fixed roulette", PathVariant.RouletteFixedDivided)),
        new("path tracer: iterative, with a throughput", Graders.PathTracer,
            Submission.Reference with { Name = "PT iterative", PathTracer = s => new StudentLikeIterativePathTracer(s) }),
        new("path tracer: the framework's iterative path tracer", Graders.PathTracer,
            Submission.Reference with { Name = "framework iterative", PathTracer = s => new IterativePathTracer(s) }),
        new("mirrors: slide 37 as written, reflectivity chosen per hit", Graders.Mirrors, Path("mirrors slide", PathVariant.Slide)),
        new("mirrors: a half mirror's two lobes both followed, each weighted by its probability", Graders.Mirrors,
            Path("half mirror both lobes weighted", PathVariant.HalfMirrorBothLobesWeighted)),
        new("mirrors: the framework's iterative path tracer", Graders.Mirrors,
            Submission.Reference with { Name = "framework iterative", Mirrors = s => new IterativePathTracer(s) }),
        new("glass: slide 38 as written", Graders.Glass, Path("glass slide", PathVariant.Slide)),
        new("glass: reflects or refracts 50/50, weighted by R / 0.5 and (1 - R) / 0.5", Graders.Glass, Path("glass 50/50 weighted", PathVariant.GlassHalfHalfWeighted)),
        new("glass: its own Snell's law and Fresnel equations, reflecting totally past the critical angle", Graders.Glass,
            Path("glass own Snell", PathVariant.GlassOwnSnell)),
        new("glass: the framework's iterative path tracer", Graders.Glass,
            Submission.Reference with { Name = "framework iterative", Glass = s => new IterativePathTracer(s) }),
    ];

    public static CatalogueEntry Find(string name) => Wrong.Concat(Correct).Single(e => e.Name == name);
}
