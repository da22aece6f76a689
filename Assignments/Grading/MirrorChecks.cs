using System.Numerics;

namespace PathTracing.Assignments.Grading;

/// <summary>Exercise 5's graders: a tinted mirror facing a light, a mirror sphere under the sky, and a half-reflective floor.</summary>
public static class MirrorChecks
{
    public static IReadOnlyList<Check> All { get; } =
    [
        new(Graders.Mirrors, "a tinted mirror facing a light shows tint x light", 5, (s, seed) =>
        {
            GradingScenes.LitScene lit = GradingScenes.MirrorFacingLight();
            return ProbeTest.Run(s.Mirrors(lit.Scene), ProbeCache.Get("mirror facing a light", () => MirrorFacingLight(lit)), 100, seed, "mirror of tint (0.9, 0.6, 0.3) turned towards a light");
        }),
        new(Graders.Mirrors, "a tinted mirror sphere under a white sky shows its tint", 3, (s, seed) =>
        {
            Scene scene = GradingScenes.MirrorSphereUnderSky();
            var probes = new ProbeSet("the mirror's tint is ignored: a red mirror reflects only red light, return material.albedo * Sample(r) (slide 37)");
            foreach (Pixel pixel in GradingScenes.Pixels(scene, 10, 10))
            {
                if (pixel.Hit.Hit) probes.Add(pixel, GradingScenes.MirrorTint, Vector3.One);
                else probes.Add(pixel, Vector3.One, Vector3.One);
            }
            probes.WithFactor(0, "the mirror reflects nothing: does the reflected ray start at I + R * EPSILON, and is R = Reflect(D, N)?");
            return ProbeTest.Run(s.Mirrors(scene), probes, 50, seed, "mirror sphere under a sky of 1");
        }),
        new(Graders.Mirrors, "a half-reflective floor is a mirror for half of the paths", 5, (s, seed) =>
        {
            GradingScenes.LitScene lit = GradingScenes.HalfMirrorFloor();
            return ProbeTest.Run(s.Mirrors(lit.Scene), ProbeCache.Get("half mirror floor", () => HalfMirror(lit)), 1000, seed, "floor of reflectivity 0.5 under a light");
        }),
        new(Graders.Mirrors, "radiance is finite and never negative", 2, (s, seed) =>
            Invariants.FiniteAndNotNegative(s.Mirrors, GradingScenes.CornellWithMirrors(), 16, 16, seed)),
    ];

    /// <summary>The light a mirror at the hit of <paramref name="hit"/> sees along its reflected ray.</summary>
    private static Vector3 Mirrored(Scene scene, in Ray hit) => scene.Emittance(GradingScenes.Traced(scene, Scattering.Reflected(hit)));

    private static ProbeSet MirrorFacingLight(GradingScenes.LitScene lit)
    {
        Scene scene = lit.Scene.Prepare();
        var probes = new ProbeSet(
            "the mirror's tint is ignored: a red mirror reflects only red light, return material.albedo * Sample(r) (slide 37)",
            "the mirror is treated as a diffuse surface: a mirror continues in the fixed direction Reflect(D, N) (slide 37)");
        probes.WithFactor(0, "the mirror shows no light: does the reflected ray start at I + R * EPSILON, and is R = Reflect(D, N) = D - 2 (D.N) N?");
        foreach (Pixel pixel in GradingScenes.Pixels(scene, 10, 10))
        {
            Ray hit = pixel.Hit;
            if (!hit.Hit || !scene.GetMaterial(hit).isMirror || hit.backFacing) continue;
            Vector3 seen = Mirrored(scene, hit);
            Vector3 diffuse = DirectLightIntegral.At(scene, hit.I, hit.N, GradingScenes.MirrorTint, lit.Lights).Correct;
            probes.Add(pixel, GradingScenes.MirrorTint * seen, seen, diffuse);
        }
        return probes;
    }

    private static ProbeSet HalfMirror(GradingScenes.LitScene lit)
    {
        Scene scene = lit.Scene.Prepare();
        float r = GradingScenes.HalfMirrorReflectivity;
        Vector3 albedo = GradingScenes.HalfMirrorAlbedo;
        var probes = new ProbeSet(
            "the half mirror is treated as a full mirror: it must reflect as a mirror only with probability material.reflectivity (slide 37's question)",
            "the half mirror is treated as diffuse: with probability material.reflectivity a hit reflects as a mirror (slide 37's question)",
            "the mirror part ignores the albedo (the tint): return material.albedo * Sample(r)",
            "the reflectivity is used twice: choosing the mirror with probability reflectivity already accounts for it, do not also multiply by it");
        foreach (Pixel pixel in GradingScenes.Pixels(scene, 10, 10))
        {
            Ray hit = pixel.Hit;
            if (!hit.Hit || scene.GetMaterial(hit).isLight) continue;
            Vector3 seen = Mirrored(scene, hit);
            Vector3 diffuse = DirectLightIntegral.At(scene, hit.I, hit.N, albedo, lit.Lights).Correct;
            probes.Add(pixel, r * albedo * seen + (1 - r) * diffuse,
                albedo * seen, diffuse, r * seen + (1 - r) * diffuse, r * r * albedo * seen + (1 - r) * (1 - r) * diffuse);
        }
        return probes;
    }
}
