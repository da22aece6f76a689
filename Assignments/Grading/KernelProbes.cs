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
        foreach (Ray ray in GradingScenes.PixelCentres(scene, grid, grid))
        {
            Ray hit = GradingScenes.Traced(scene, ray);
            if (!hit.Hit)
                set.Add(ray, sky, mistakes.Select(_ => sky).ToArray());
            else
                set.Add(ray, albedo * sky, mistakes.Select(m => m.Factor * albedo * sky).ToArray());
        }
        return set;
    }

    /// <summary>
    /// Pixel centres that see a scene where every path ends in a white sky without loss: all converge to 1.
    /// </summary>
    public static ProbeSet AllOne(Scene scene, int grid, string? hint)
    {
        var set = new ProbeSet { Hint = hint };
        set.WithFactor(0, "no light at all: paths never reach the sky");
        foreach (Ray ray in GradingScenes.PixelCentres(scene, grid, grid)) set.Add(ray, Vector3.One);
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
        if (method2) messages.Add("the light's area is missing: a point uniform on a light has density 1 / LIGHTAREA, so solidAngle = cos(theta_o) * LIGHTAREA / dist^2 (slide 22)");
        var set = new ProbeSet(messages.ToArray())
        {
            HintWhenTooDark = method2
                ? "Some light is lost at random: does the shadow ray start at I + EPSILON * L (without the offset it may hit the floor it " +
                    "leaves: self-shadowing) and end at dist - 2 * EPSILON (else it hits the light itself)?"
                : "Does the hemisphere ray start at I + R * EPSILON, and does it count a light only when it hits its front (Scene.Emittance)?",
        };
        set.WithFactor(PI, "radiance is about pi times too large: the diffuse BRDF is albedo / pi (slide 9), and the 1/pi is missing");
        set.WithFactor(INVPI, "radiance is about 1/pi of the expected value: divided by pi once too often");
        set.WithFactor(0, method2
            ? "no light arrives at all: every shadow ray is blocked. Is it shortened to dist - 2 * EPSILON (else it hits the light itself), " +
                "and does it start at I + EPSILON * L (else it hits the floor it starts on)?"
            : "no light arrives at all: the hemisphere rays never find the light");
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
        foreach (Ray ray in GradingScenes.PixelCentres(scene, grid, grid))
        {
            Ray hit = GradingScenes.Traced(scene, ray);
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
            }
            set.Add(ray, t.Correct, alternatives.ToArray());
        }
        return set;
    }
}
