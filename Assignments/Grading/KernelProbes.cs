using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Assignments.Grading;

/// <summary>The probe sets the kernel graders share: a furnace, a floor under lights, and "every pixel is 1".</summary>
public static class KernelProbes
{
    /// <summary>The mistakes that scale the light reflected under a uniform sky, with what each means on the slides.</summary>
    public static IReadOnlyList<(Vector3 Factor, string Message)> FurnaceMistakes(Vector3 albedo) =>
    [
        (new Vector3(1 / TWOPI), "radiance is about 1/(2 pi) of the expected value: the hemisphere estimator multiplies by 2 pi, " +
            "the hemisphere's solid angle, because a uniform direction has density 1/(2 pi) (slide 16)"),
        (new Vector3(TWOPI), "radiance is about 2 pi times too large: the 2 pi is applied twice, or divided by instead of multiplied"),
        (new Vector3(PI), "radiance is about pi times too large: the diffuse BRDF is albedo / pi (slide 9), and the 1/pi is missing"),
        (new Vector3(INVPI), "radiance is about 1/pi of the expected value: divided by pi once too often (the BRDF is albedo / pi, not albedo / pi^2)"),
        (new Vector3(2), "radiance is about twice too large: the cosine cos(theta_i) = Dot(N, R) is missing (over the uniform hemisphere " +
            "its mean is 1/2, slides 7 and 16)"),
        (new Vector3(0.5f), "radiance is about half the expected value: half of the directions are wasted, as when sampling the whole sphere " +
            "instead of the hemisphere (directions into the surface find no light)"),
        (new Vector3(4f / 3), "radiance is about 4/3 of the expected value: cosine-weighted directions (density cos / pi) used with the " +
            "uniform estimator's 2 pi; with cosine-weighted sampling divide by the pdf cos(theta) / pi instead (the cosines cancel)"),
        (Vector3.One / albedo, "the colour is wrong: each channel is off by 1 / albedo, so the albedo is missing (BRDF = albedo / pi, slide 9)"),
        (Vector3.Zero, "no light is reflected at all: the new ray finds nothing; does it start at I + R * EPSILON, and is its result read with " +
            "Scene.Emittance (a light's colour or the sky)?"),
    ];

    /// <summary>
    /// Pixel centres of a <paramref name="grid"/> x <paramref name="grid"/> image of a furnace: a diffuse convex object of
    /// <paramref name="albedo"/> under a uniform sky converges to albedo * sky; the sky to itself.
    /// </summary>
    public static ProbeSet Furnace(Scene scene, Vector3 albedo, int grid)
    {
        var mistakes = FurnaceMistakes(albedo);
        var set = new ProbeSet(mistakes.Select(m => m.Message).ToArray());
        Vector3 sky = scene.Environment;
        var onSphere = new List<int>();
        foreach (Pixel pixel in GradingScenes.Pixels(scene, grid, grid))
        {
            if (!pixel.Hit.Hit)
            {
                set.Add(pixel, sky, mistakes.Select(_ => sky).ToArray());
                continue;
            }
            onSphere.Add(set.Count);
            set.Add(pixel, albedo * sky, mistakes.Select(m => m.Factor * albedo * sky).ToArray());
        }
        set.Explain(m => RouletteNotDivided(set, m, onSphere));
        return set;
    }

    /// <summary>
    /// Read from the rays: a path that reaches the furnace's sphere needs one more ray, to the sky. When only a fraction q of
    /// the paths traced it (1 + q rays per sample) and the sphere came out q times its albedo, the paths that were ended at
    /// random (Russian roulette) were not made up for: the survivors must be divided by their survival probability.
    /// </summary>
    private static string? RouletteNotDivided(ProbeSet set, Measurement m, IReadOnlyList<int> onSphere)
    {
        double continued = set.RaysPerSample(m, onSphere) - 1, ratio = set.Ratio(m, onSphere);
        if (!(continued < 0.98) || Math.Abs(ratio - continued) > 0.03) return null;
        string Percent(double v) => Numbers.F(100 * v, 0) + "%";
        return $"Only {Percent(continued)} of the paths that reached the sphere went on to the sky after it (the rest ended there, at random: " +
            $"Russian roulette, slide 36), and the sphere came out {Numbers.F(ratio, 3)} times its albedo: the paths that ended were not made up for. " +
            "A path that survives with probability p must be divided by its survival probability (weight / p), so that the survivors carry " +
            "the light of the paths that ended.";
    }

    /// <summary>
    /// Pixel centres that see a scene where every path ends in a white sky without loss: all converge to 1.
    /// </summary>
    public static ProbeSet AllOne(Scene scene, int grid, string? hint)
    {
        var set = new ProbeSet { Hint = hint };
        set.WithFactor(0, "no light at all: paths never reach the sky");
        foreach (Pixel pixel in GradingScenes.Pixels(scene, grid, grid)) set.Add(pixel, Vector3.One);
        return set;
    }

    /// <summary>
    /// Pixel centres of the floor of <paramref name="lit"/>, with the direct light each converges to (by
    /// <see cref="DirectLightIntegral"/>) and what the usual mistakes of Method 1 or Method 2 converge to.
    /// Points in a penumbra are left out, where the quadrature is not exact.
    /// </summary>
    public static ProbeSet FloorDirectLight(GradingScenes.LitScene lit, int grid, bool method2)
    {
        Scene scene = lit.Scene.Prepare();
        int lights = lit.Lights.Count;
        bool occluded = lit.HasOccluder;
        var messages = new List<string>
        {
            "the cosine at the surface, cos(theta_i) = Dot(L, N), is missing (slides 16 and 22)",
            "the cosine at the light, cos(theta_o) = Dot(-L, lightNormal), is missing: a light seen at an angle looks smaller (slides 19 and 22)",
            "the 1 / dist^2 of the solid angle is missing: solidAngle = cos(theta_o) * LIGHTAREA / (dist * dist) (slides 19 and 22)",
        };
        if (occluded) messages.Add("shadows are missing: the visibility V(p, p') is never tested (trace a shadow ray with Scene.IsOccluded, slide 22)");
        if (method2)
        {
            messages.Add("the light's area is missing: a point uniform on a light has density 1 / LIGHTAREA, so solidAngle = cos(theta_o) * LIGHTAREA / dist^2 (slide 22)");
            messages.Add("the solid angle is divided by dist, not by dist^2: a light looks smaller with the square of its distance, " +
                "solidAngle = cos(theta_o) * LIGHTAREA / (dist * dist) (slides 19 and 22)");
        }
        var set = new ProbeSet(messages.ToArray())
        {
            HintWhenTooDark = method2
                ? "Some light is lost at random: does the shadow ray start at I + EPSILON * L (without the offset it may hit the floor it " +
                    "leaves: self-shadowing) and end at dist - 2 * EPSILON (else it hits the light itself)?"
                : "Does the hemisphere ray start at I + R * EPSILON, and does it count a light only when it hits its front (Scene.Emittance)?",
        };
        set.WithFactor(PI, "radiance is about pi times too large: the diffuse BRDF is albedo / pi (slide 9), and the 1/pi is missing");
        set.WithFactor(INVPI, "radiance is about 1/pi of the expected value: divided by pi once too often");
        // The floor's probes that light reaches: on them slide 22 traces a shadow ray for (nearly) every sample.
        var reached = new List<int>();
        set.WithFactor(0, method2
            ? m => NoShadowRays(set, m, reached) is not null ? null
                : "no light arrives at all: every shadow ray is blocked. Is it shortened to dist - 2 * EPSILON (else it hits the light itself), " +
                    "and does it start at I + EPSILON * L (else it hits the floor it starts on)?"
            : _ => "no light arrives at all: the hemisphere rays never find the light");
        if (method2) set.Explain(m => NoShadowRays(set, m, reached));
        if (method2)
        {
            if (lights > 1)
                set.WithFactor(1f / lights, $"radiance is 1/{lights} of the expected value: with {lights} lights a random one is picked with " +
                    "probability 1 / lightCount, so the estimate is multiplied by lightCount (slide 22)");
        }
        else
        {
            set.WithFactor(1 / TWOPI, "radiance is about 1/(2 pi) of the expected value: the hemisphere estimator multiplies by 2 pi, " +
                "the hemisphere's solid angle (density 1/(2 pi), slide 16)");
            set.WithFactor(TWOPI, "radiance is about 2 pi times too large: the 2 pi is applied twice");
        }
        foreach (Pixel pixel in GradingScenes.Pixels(scene, grid, grid))
        {
            Ray hit = pixel.Hit;
            if (!hit.Hit || scene.Objects[hit.objIdx].Name != "floor") continue;
            DirectLightIntegral.Terms t = DirectLightIntegral.At(scene, hit.I, hit.N, scene.GetMaterial(hit).albedo, lit.Lights);
            if (t.VisibleFraction > 1e-9 && t.VisibleFraction < 1 - 1e-9) continue;
            var alternatives = new List<Vector3> { t.NoCosI, t.NoCosO, t.NoDistanceSquared };
            if (occluded) alternatives.Add(t.NoShadowRay);
            if (method2)
            {
                Vector3 noArea = Vector3.Zero;
                foreach (QuadLight light in lit.Lights)
                    noArea += DirectLightIntegral.At(scene, hit.I, hit.N, scene.GetMaterial(hit).albedo, [light]).Correct / light.Area;
                alternatives.Add(noArea);
                alternatives.Add(t.DistanceNotSquared);
            }
            if (Luminance(t.Correct) > 1e-6) reached.Add(set.Count);
            set.Add(pixel, t.Correct, alternatives.ToArray());
        }
        return set;
    }

    /// <summary>
    /// Read from the rays Method 2's samples traced: on the probes light reaches, how many traced nothing but the camera's ray,
    /// so that every sample returned before its shadow ray (at the test of the cosines), and what that means; null when few did.
    /// </summary>
    private static string? NoShadowRays(ProbeSet set, Measurement m, IReadOnlyList<int> lit)
    {
        int[] untraced = lit.Where(i => m.RaysPerSample[i] < 1.02).ToArray();
        if (lit.Count == 0 || untraced.Length < lit.Count / 4.0) return null;
        return $"On {untraced.Length} of the {lit.Count} pixels the light reaches, no shadow ray was traced at all " +
            $"({set.RaysPerSample(m, untraced).ToString("0.00", System.Globalization.CultureInfo.InvariantCulture)} rays per sample there: the camera's alone, where slide 22 traces a shadow ray " +
            "towards every point of the light that the surface faces). So every sample there returned before its shadow ray, at the test " +
            "if ((cos_o <= 0) || (cos_i <= 0)): check the sign of cos_o = Dot(-L, lightNormal), with L from the surface to the light. " +
            "A light that faces the surface has its normal against L, so -L runs along it and cos_o is positive.";
    }
}
