using PathTracing.Kernels;
using PathTracing.Scenes.BuiltIn;

namespace PathTracing.Assignments.Grading;

/// <summary>Exercise 4's graders: the diffuse path tracer in a tinted furnace, a white furnace with many bounces, and the Cornell box.</summary>
public static class PathTracerChecks
{
    public static IReadOnlyList<Check> All { get; } =
    [
        new(Graders.PathTracer, "tinted furnace: the sphere converges to its albedo", 6, (s, seed) =>
        {
            Scene scene = GradingScenes.TintedFurnace();
            ProbeSet probes = ProbeCache.Get("tinted furnace 12", () => KernelProbes.Furnace(scene, GradingScenes.FurnaceAlbedo, 12));
            return ProbeTest.Run(s.PathTracer(scene), probes, 300, seed,
                "sphere of albedo (0.8, 0.5, 0.2) under a sky of 1");
        }),
        new(Graders.PathTracer, "white box under a white sky: every pixel is 1 (no energy lost or created, any number of bounces)", 5, (s, seed) =>
        {
            Scene scene = GradingScenes.WhiteOpenBox();
            return ProbeTest.Run(s.PathTracer(scene), KernelProbes.AllOne(scene, 12,
                "With albedo 1 nothing is absorbed: each bounce's weight 2 pi * (albedo / pi) * cos(theta) has mean exactly 1 over the " +
                "uniform hemisphere. Paths cut short (a small depth limit, a missing bounce) lose light; a wrong factor compounds with every bounce."),
                300, seed, "open white box with a white sphere under a sky of 1");
        }),
        new(Graders.PathTracer, "a lit box agrees with the reference path tracer, bounce for bounce", 6, (s, seed) =>
        {
            Scene scene = GradingScenes.BrightBox();
#if HANDOUT
            return ProbeTest.RunAgainst(s.PathTracer(scene), StoredReferences.PathTracerLitBox(), GradingScenes.Pixels(scene, 12, 12).ToArray(), seed,
#else
            return ProbeTest.RunAgainst(s.PathTracer(scene), new PathTracer(scene), GradingScenes.Pixels(scene, 12, 12).ToArray(), 400, seed,
#endif
                "box with coloured walls under a large ceiling light",
                "Light that bounces several times (the walls' colours on the floor) must come out as the reference's: every bounce " +
                "multiplies by 2 pi * (albedo / pi) * cos(theta_i) (slide 31).");
        }),
        new(Graders.PathTracer, "radiance is finite and never negative", 3, (s, seed) =>
            Invariants.FiniteAndNotNegative(s.PathTracer, Cornell.Create(), 16, 16, seed)),
    ];
}
