using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Assignments.Grading;

/// <summary>Exercise 6's graders: a glass slab in front of a light, head on and at 60 degrees, and a glass sphere under the sky.</summary>
public static class GlassChecks
{
    public static IReadOnlyList<Check> All { get; } =
    [
        new(Graders.Glass, "a glass slab seen head on transmits (1 - R) / (1 + R)", 6, (s, seed) => Slab(s, seed, 0)),
        new(Graders.Glass, "a glass slab at 60 degrees: Fresnel at oblique incidence", 7, (s, seed) => Slab(s, seed, 60)),
        new(Graders.Glass, "a glass sphere under a white sky: every pixel is 1 (no energy lost or created)", 5, (s, seed) =>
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

    private static CheckOutcome Slab(Submission s, uint seed, float degrees)
    {
        GradingScenes.LitScene lit = GradingScenes.GlassSlab(degrees);
        Scene scene = lit.Scene.Prepare();
        Vector3 light = lit.Lights[0].Emittance;
        float n = GradingScenes.GlassIor;
        var probes = new ProbeSet(
            "the glass always refracts: a path must reflect with the Fresnel probability R and refract with 1 - R (slide 38)",
            "the indices of refraction are swapped: entering glass goes from n1 = 1 (air) to n2 = ior, leaving it (ray.backFacing) the other way",
            "the chosen ray is also weighted by its Fresnel probability: choosing with probability R already accounts for R")
        {
            Hint = "Check Refract's result (false: total internal reflection, reflect instead) and that new rays start at I + D * EPSILON.",
        };
        probes.WithFactor(0, "no light comes through: the rays never leave the glass towards the light (always reflecting? indices swapped, " +
            "so that entering the glass looks like total internal reflection?)");
        foreach (Pixel pixel in GradingScenes.Pixels(scene, 8, 8))
        {
            Ray hit = pixel.Hit;
            if (!hit.Hit || hit.backFacing || scene.GetMaterial(hit).refractivity < 1) continue;
            float cosI = -Vector3.Dot(hit.D, hit.N);
            float R = Fresnel(cosI, 1, n);
            float sinT = MathF.Sqrt(MathF.Max(0, 1 - cosI * cosI)) / n, cosT = MathF.Sqrt(1 - sinT * sinT);
            float swappedIn = Fresnel(cosI, n, 1), swappedOut = Fresnel(cosT, 1, n);
            float swapped = (1 - swappedIn) * (1 - swappedOut) / (1 - swappedOut * swappedOut);
            float weighted = MathF.Pow(1 - R, 4) / (1 - MathF.Pow(R, 4));
            probes.Add(pixel, (1 - R) / (1 + R) * light, light, swapped * light, weighted * light);
        }
        return ProbeTest.Run(s.Glass(scene), probes, 400, seed, $"glass slab (ior {n}) at {degrees} degrees in front of a light");
    }
}
