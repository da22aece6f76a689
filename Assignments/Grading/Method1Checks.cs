using PathTracing.Scenes.BuiltIn;

namespace PathTracing.Assignments.Grading;

/// <summary>Exercise 2's graders: Method 1 against exact values in a furnace and on a floor under a light.</summary>
public static class Method1Checks
{
    public static IReadOnlyList<Check> All { get; } =
    [
        new(Graders.Method1, "tinted furnace: the sphere converges to its albedo", 5, (s, seed) =>
        {
            Scene scene = GradingScenes.TintedFurnace();
            ProbeSet probes = ProbeCache.Get("tinted furnace 12", () => KernelProbes.Furnace(scene, GradingScenes.FurnaceAlbedo, 12));
            return ProbeTest.Run(s.Method1(scene), probes, 400, seed,
                "sphere of albedo (0.8, 0.5, 0.2) under a sky of 1");
        }),
        new(Graders.Method1, "the built-in furnace: 0.5 on the sphere, 1 beside it", 2, (s, seed) =>
        {
            Scene scene = Furnace.Create();
            return ProbeTest.Run(s.Method1(scene), KernelProbes.Furnace(scene, new(Furnace.Albedo), 10), 300, seed, "furnace");
        }),
        new(Graders.Method1, "area light over a floor: the exact direct light", 6, (s, seed) =>
        {
            GradingScenes.LitScene lit = GradingScenes.Floor([GradingScenes.OverheadLight]);
            ProbeSet probes = ProbeCache.Get("floor, overhead light, method 1", () => KernelProbes.FloorDirectLight(lit, 12, method2: false));
            return ProbeTest.Run(s.Method1(lit.Scene), probes, 1500, seed,
                "floor under a 1 x 1 light at height 1.5");
        }),
        new(Graders.Method1, "radiance is finite and never negative", 2, (s, seed) =>
            Invariants.FiniteAndNotNegative(s.Method1, Cornell.Create(), 16, 16, seed)),
    ];
}
