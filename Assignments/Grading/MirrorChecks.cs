using System.Numerics;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// Exercise 5's graders: a tinted mirror facing a light, a mirror sphere under the sky, a half-reflective floor, and a white
/// half mirror under a white sky, which must neither lose nor create light.
/// </summary>
public static class MirrorChecks
{
    public static IReadOnlyList<Check> All { get; } =
    [
        new(Graders.Mirrors, "a tinted mirror facing a light shows tint x light", 3, (s, seed) =>
        {
            GradingScenes.LitScene lit = GradingScenes.MirrorFacingLight();
            return ProbeTest.Run(s.Mirrors(lit.Scene), ProbeCache.Get("mirror facing a light", () => MirrorFacingLight(lit)), 100, seed, "mirror of tint (0.9, 0.6, 0.3) turned towards a light");
        }),
        new(Graders.Mirrors, "a tinted mirror sphere under a white sky shows its tint", 2, (s, seed) =>
        {
            Scene scene = GradingScenes.MirrorSphereUnderSky();
            var probes = new ProbeSet("the mirror's tint is ignored: a red mirror reflects only red light, return material.albedo * Sample(r) (slide 37)");
            var onMirror = new List<int>();
            foreach (Pixel pixel in GradingScenes.Pixels(scene, 10, 10))
            {
                if (pixel.Hit.Hit) onMirror.Add(probes.Count);
                if (pixel.Hit.Hit) probes.Add(pixel, GradingScenes.MirrorTint, Vector3.One);
                else probes.Add(pixel, Vector3.One, Vector3.One);
            }
            probes.WithFactor(0, "the mirror reflects nothing: does the reflected ray start at I + R * EPSILON, and is R = Reflect(D, N)?");
            probes.Explain(m => SelfHits(probes, m, onMirror));
            return ProbeTest.Run(s.Mirrors(scene), probes, 50, seed, "mirror sphere under a sky of 1");
        }),
        new(Graders.Mirrors, "a half-reflective floor is a mirror for half of the paths", 5, (s, seed) =>
        {
            GradingScenes.LitScene lit = GradingScenes.HalfMirrorFloor();
            return ProbeTest.Run(s.Mirrors(lit.Scene), ProbeCache.Get("half mirror floor", () => HalfMirror(lit)), 1000, seed, "floor of reflectivity 0.5 under a light");
        }),
        new(Graders.Mirrors, "a white half mirror under a white sky: every pixel is 1 (no energy lost or created)", 3, (s, seed) =>
        {
            Scene scene = GradingScenes.HalfMirrorSphereUnderSky();
            var probes = new ProbeSet(
                "twice the light on the sphere: energy is created. The half mirror follows both lobes at full weight (the mirror's and the " +
                "diffuse one); follow one, the mirror with probability material.Reflectivity (slide 37), or weight each by its probability.")
            {
                Hint = "A white surface reflects all the light it gets, as a mirror or diffusely: with probability material.Reflectivity the " +
                    "path goes on as a mirror, otherwise diffusely, and either way keeps its weight (slide 37).",
            };
            probes.WithFactor(0, "no light at all: paths never reach the sky");
            foreach (Pixel pixel in GradingScenes.Pixels(scene, 10, 10)) probes.Add(pixel, Vector3.One, new Vector3(pixel.Hit.Hit ? 2 : 1));
            return ProbeTest.Run(s.Mirrors(scene), probes, 200, seed, "a white sphere of reflectivity 0.5 under a sky of 1");
        }),
        new(Graders.Mirrors, "radiance is finite and never negative", 2, (s, seed) =>
            Invariants.FiniteAndNotNegative(s.Mirrors, GradingScenes.CornellWithMirrors(), 16, 16, seed)),
    ];

    /// <summary>
    /// Read from the rays: a path that meets a mirror needs two rays here, the camera's and the reflected one. When the mirror's
    /// samples traced more and the mirror shows less light than it reflects, the reflected ray hit the mirror it leaves.
    /// </summary>
    private static string? SelfHits(ProbeSet set, Measurement m, IReadOnlyList<int> onMirror)
    {
        double rays = set.RaysPerSample(m, onMirror), ratio = set.Ratio(m, onMirror);
        if (!(rays > 2.05) || !(ratio < 0.99)) return null;
        return $"The mirror's samples traced {rays.ToString("0.00", System.Globalization.CultureInfo.InvariantCulture)} rays each, where two suffice " +
            $"(the camera's, and the reflected ray to what the mirror shows), and the mirror shows {Numbers.F(ratio, 3)} of what it reflects: " +
            "the reflected ray hits the mirror it leaves, at the point it starts from. Start it at I + R * EPSILON (slide 37), not at I.";
    }

    /// <summary>The light a mirror at the hit of <paramref name="hit"/> sees along its reflected ray.</summary>
    private static Vector3 Mirrored(Scene scene, in Ray hit) => scene.Emittance(GradingScenes.Traced(scene, Scattering.Reflected(hit)));

    private static ProbeSet MirrorFacingLight(GradingScenes.LitScene lit)
    {
        Scene scene = lit.Scene.Prepare();
        var probes = new ProbeSet(
            "the mirror's tint is ignored: a red mirror reflects only red light, return material.albedo * Sample(r) (slide 37)",
            "the mirror is treated as a diffuse surface: a mirror continues in the fixed direction Reflect(D, N) (slide 37)");
        probes.WithFactor(0, "the mirror shows no light: does the reflected ray start at I + R * EPSILON, and is R = Reflect(D, N) = D - 2 (D.N) N?");
        var onMirror = new List<int>();
        probes.Explain(m => SelfHits(probes, m, onMirror));
        foreach (Pixel pixel in GradingScenes.Pixels(scene, 10, 10))
        {
            Ray hit = pixel.Hit;
            if (!hit.Hit || !scene.GetMaterial(hit).isMirror || hit.BackFacing) continue;
            Vector3 seen = Mirrored(scene, hit);
            Vector3 diffuse = DirectLightIntegral.At(scene, hit.I, hit.N, GradingScenes.MirrorTint, lit.Lights).Correct;
            onMirror.Add(probes.Count);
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
            "the half mirror is treated as a full mirror: it must reflect as a mirror only with probability material.Reflectivity (slide 37's question)",
            "the half mirror is treated as diffuse: with probability material.Reflectivity a hit reflects as a mirror (slide 37's question)",
            "the mirror part ignores the albedo (the tint): return material.albedo * Sample(r)",
            "the reflectivity is used twice: choosing the mirror with probability reflectivity already accounts for it, do not also multiply by it",
            "twice the light: the half mirror follows both lobes at full weight (the mirror's and the diffuse one), which creates energy; " +
                "follow one, the mirror with probability material.Reflectivity (slide 37), or weight each by its probability");
        foreach (Pixel pixel in GradingScenes.Pixels(scene, 10, 10))
        {
            Ray hit = pixel.Hit;
            if (!hit.Hit || scene.GetMaterial(hit).isLight) continue;
            Vector3 seen = Mirrored(scene, hit);
            Vector3 diffuse = DirectLightIntegral.At(scene, hit.I, hit.N, albedo, lit.Lights).Correct;
            probes.Add(pixel, r * albedo * seen + (1 - r) * diffuse,
                albedo * seen, diffuse, r * seen + (1 - r) * diffuse, r * r * albedo * seen + (1 - r) * (1 - r) * diffuse, albedo * seen + diffuse);
        }
        return probes;
    }
}
