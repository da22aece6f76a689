using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// Exercise 6's graders: a glass slab in front of a light, head on and at 60 degrees; a glass prism that shows a light only by
/// total internal reflection; and a glass sphere under the sky.
/// </summary>
public static class GlassChecks
{
    public static IReadOnlyList<Check> All { get; } =
    [
        new(Graders.Glass, "a glass slab seen head on transmits (1 - R) / (1 + R)", 5, (s, seed) => Slab(s, seed, 0)),
        new(Graders.Glass, "a glass slab at 60 degrees: Fresnel at oblique incidence", 5, (s, seed) => Slab(s, seed, 60)),
        new(Graders.Glass, "a glass prism shows a light by total internal reflection", 4, (s, seed) =>
        {
            GradingScenes.LitScene lit = GradingScenes.GlassPrism();
            return ProbeTest.Run(s.Glass(lit.Scene), ProbeCache.Get("glass prism", () => Prism(lit)), 800, seed,
                "a right-angled glass prism (ior 1.5) that turns the view to a light beside it");
        }),
        new(Graders.Glass, "a glass sphere under a white sky: every pixel is 1 (no energy lost or created)", 4, (s, seed) =>
        {
            Scene scene = GradingScenes.GlassSphereUnderSky();
            return ProbeTest.Run(s.Glass(scene), KernelProbes.AllOne(scene, 10,
                "Glass absorbs nothing: a path that reflects or refracts, chosen with the Fresnel probabilities, keeps its weight (slide 38). " +
                "Light is lost if the chosen ray is also weighted by its probability, or if paths inside the glass are cut off."),
                200, seed, "glass sphere under a sky of 1");
        }),
        new(Graders.Glass, "radiance is finite and never negative", 2, (s, seed) =>
            Invariants.FiniteAndNotNegative(s.Glass, Scenes.BuiltIn.Lecture.Create(), 16, 8, seed)),
    ];

    /// <summary>Schlick's approximation of the reflectance, R0 + (1 - R0)(1 - cos(theta))^5, with the cosine of the incident side.</summary>
    public static float Schlick(float cosI, float n1, float n2)
    {
        float R0 = (n1 - n2) / (n1 + n2);
        R0 *= R0;
        return R0 + (1 - R0) * MathF.Pow(1 - cosI, 5);
    }

    private const string AlwaysRefracts = "the glass always refracts: a path must reflect with the Fresnel probability R and refract with 1 - R (slide 38)";
    private const string IndicesSwapped = "the indices of refraction are swapped: entering glass goes from n1 = 1 (air) to n2 = ior, leaving it " +
        "(ray.BackFacing) the other way";
    private const string WeightedTwice = "the chosen ray is also weighted by its Fresnel probability: choosing with probability R already accounts for R";
    private const string HalfHalf = "glass reflects and refracts with probability 1/2 each, whatever the angle, and the choice is not weighted: " +
        "choosing 50/50 needs the weights R / 0.5 for the reflected path and (1 - R) / 0.5 for the refracted one; or choose reflection with " +
        "probability R itself, and weight neither (slide 38)";

    private static CheckOutcome Slab(Submission s, uint seed, float degrees)
    {
        GradingScenes.LitScene lit = GradingScenes.GlassSlab(degrees);
        Scene scene = lit.Scene.Prepare();
        Vector3 light = lit.Lights[0].Emittance;
        float n = GradingScenes.GlassIor;
        float cosEntry = MathF.Cos(degrees * PI / 180);
        float sinInside = MathF.Sqrt(1 - cosEntry * cosEntry) / n, cosInside = MathF.Sqrt(1 - sinInside * sinInside);
        string schlick = $"Schlick's approximation R0 + (1 - R0)(1 - cos(theta))^5 instead of the Fresnel equations: at {degrees} degrees " +
            $"it gives R = {Numbers.F(Schlick(cosEntry, 1, n), 3)} entering and {Numbers.F(Schlick(cosInside, n, 1), 3)} leaving (with the " +
            $"cosine inside the glass), where the Fresnel equations give {Numbers.F(Fresnel(cosEntry, 1, n), 3)} at both faces. Slide 38 asks " +
            "for the Fresnel equations: use RTTools.Fresnel(cosI, n1, n2).";
        var probes = new ProbeSet(AlwaysRefracts, IndicesSwapped, WeightedTwice, schlick)
        {
            Hint = "Check Refract's result (false: total internal reflection, reflect instead) and that new rays start at I + D * EPSILON.",
        };
        probes.WithFactor(0, "no light comes through: the rays never leave the glass towards the light (always reflecting? indices swapped, " +
            "so that entering the glass looks like total internal reflection?)");
        foreach (Pixel pixel in GradingScenes.Pixels(scene, 8, 8))
        {
            Ray hit = pixel.Hit;
            if (!hit.Hit || hit.BackFacing || scene.GetMaterial(hit).Refractivity < 1) continue;
            float cosI = -Vector3.Dot(hit.D, hit.N);
            float sinT = MathF.Sqrt(MathF.Max(0, 1 - cosI * cosI)) / n, cosT = MathF.Sqrt(1 - sinT * sinT);
            // A path crosses when it enters (1 - Ra) and, after any number of reflections inside (Rb each), leaves (1 - Rb):
            // (1 - Ra)(1 - Rb)(1 + Rb^2 + Rb^4 + ...) = (1 - Ra) / (1 + Rb).
            float Crossing(float Ra, float Rb) => (1 - Ra) / (1 + Rb);
            float R = Fresnel(cosI, 1, n);
            float swapped = Crossing(Fresnel(cosI, n, 1), Fresnel(cosT, 1, n));
            float weighted = MathF.Pow(1 - R, 4) / (1 - MathF.Pow(R, 4));
            probes.Add(pixel, Crossing(R, R) * light, light, swapped * light, weighted * light, Crossing(Schlick(cosI, 1, n), Schlick(cosT, n, 1)) * light);
        }
        probes.Explain(m => ReflectionInferred(probes, m, Fresnel(cosEntry, 1, n), degrees));
        return ProbeTest.Run(s.Glass(scene), probes, 400, seed, $"glass slab (ior {n}) at {degrees} degrees in front of a light");
    }

    /// <summary>
    /// Read from the light that crossed the slab: a fraction f crosses when each face reflects a path with probability p
    /// (f = (1 - p) / (1 + p)), so the measurement says which p the code used, to set beside the Fresnel equations' R.
    /// </summary>
    private static string? ReflectionInferred(ProbeSet probes, Measurement m, float fresnel, float degrees)
    {
        double f = probes.Ratio(m) * (1 - fresnel) / (1 + fresnel);
        if (!(f > 0) || f > 1) return null;
        double p = (1 - f) / (1 + f);
        if (Math.Abs(p - fresnel) < 0.005) return null;
        string said = $"The slab passes {Numbers.F(f, 3)} of the light behind it, as if each face reflected a path with probability {Numbers.F(p, 3)}, " +
            $"where the Fresnel equations give R = {Numbers.F(fresnel, 3)} at {degrees} degrees.";
        if (Math.Abs(p - 0.5) < 0.02)
            said += " That is a choice with probability 1/2 whatever the angle: choosing 50/50 is fine only with the weights R / 0.5 for the " +
                "reflected path and (1 - R) / 0.5 for the refracted one; or choose reflection with probability R itself, and weight neither (slide 38).";
        return said;
    }

    /// <summary>
    /// The prism's pixels, each with its exact value (every path followed, <see cref="SpecularPaths"/>) and what it would be if
    /// the paths that must reflect totally were lost instead (a NaN direction from a Snell's law with no test, or Refract's
    /// false ignored).
    /// </summary>
    private static ProbeSet Prism(GradingScenes.LitScene lit)
    {
        Scene scene = lit.Scene.Prepare();
        var probes = new ProbeSet(
            "paths that must reflect totally are lost: inside the glass, past the critical angle (sin(theta_t) = n1 / n2 * sin(theta_i) > 1), " +
            "there is no refracted ray, and a path must reflect with probability 1 (total internal reflection, slide 38). " + TotalInternalReflection,
            AlwaysRefracts, WeightedTwice, HalfHalf)
        {
            HintWhenTooDark = TotalInternalReflection,
            ScoresLuminance = true,
        };
        SpecularPaths.Optics[] optics =
        [
            SpecularPaths.Optics.Fresnel, SpecularPaths.Optics.WithoutTotalInternalReflection, SpecularPaths.Optics.AlwaysRefracts,
            SpecularPaths.Optics.WeightedTwice, SpecularPaths.Optics.HalfHalf,
        ];
        foreach (Pixel pixel in GradingScenes.Pixels(scene, 8, 8))
        {
            if (!pixel.Hit.Hit || !SpecularPaths.MainPathReflectsTotally(scene, pixel.Ray))
                throw new InvalidOperationException($"{scene.Name}: {pixel} does not see the light by total internal reflection");
            Vector3[] values = optics.Select(o => SpecularPaths.Radiance(scene, pixel.Ray, o)).ToArray();
            probes.Add(pixel, values[0], values[1..]);
        }
        return probes;
    }

    private static string TotalInternalReflection =>
        "Every path here reaches the light by total internal reflection: inside the glass it meets the long face at 45 degrees, past the " +
        $"critical angle (asin(1 / ior) = {Numbers.F(MathF.Asin(1 / GradingScenes.GlassIor) * 180 / PI, 1)} degrees for ior {GradingScenes.GlassIor}), " +
        "where there is no refracted ray and the path must reflect with probability 1: RTTools.Refract returns false there, and RTTools.Fresnel " +
        "gives 1. Does your code reflect when Refract returns false, and does a Snell's law of your own take the square root of a negative " +
        "number (NaN) there?";
}
