using PathTracing.Kernels;
using PathTracing.Scenes.BuiltIn;

namespace PathTracing.Assignments.Grading;

/// <summary>Exercise 3's graders: Method 2 against the exact direct light of floors under one, two, tilted and shadowed lights.</summary>
public static class Method2Checks
{
    private const int Samples = 200;

    public static IReadOnlyList<Check> All { get; } =
    [
        new(Graders.Method2, "one light over a floor: the exact direct light", 5, (s, seed) => Floor(s, seed, [GradingScenes.OverheadLight], false,
            "floor under a 1 x 1 light at height 1.5")),
        new(Graders.Method2, "two lights: each counts (slide 22's lightCount)", 4, (s, seed) => Floor(s, seed, GradingScenes.TwoLights, false,
            "floor under two lights of different size and colour")),
        new(Graders.Method2, "a light on the wall: cos(theta_i) and cos(theta_o) both count", 4, (s, seed) => Floor(s, seed, [GradingScenes.WallLight], false,
            "floor beside a light standing on it")),
        new(Graders.Method2, "a box casts a shadow: the shadow ray", 3, (s, seed) => Floor(s, seed, [GradingScenes.OverheadLight], true,
            "floor under a light with a box in between")),
        new(Graders.Method2, "the Cornell box agrees with the reference Method 2", 2, (s, seed) =>
#if HANDOUT
            ReferenceComparison.Run(s.Method2, StoredReferences.Method2Cornell(), Cornell.Create, StoredReferences.CornellSamples, seed,
                "Cornell box, 32x32, 32 spp")),
#else
            ReferenceComparison.Run(s.Method2, scene => new Method2(scene), Cornell.Create, 32, 32, seed, "Cornell box, 32x32, 32 spp")),
#endif
        new(Graders.Method2, "radiance is finite and never negative", 2, (s, seed) =>
            Invariants.FiniteAndNotNegative(s.Method2, Cornell.Create(), 16, 16, seed)),
    ];

    private static CheckOutcome Floor(Submission s, uint seed, IReadOnlyList<QuadLight> lights, bool occluder, string what)
    {
        GradingScenes.LitScene lit = GradingScenes.Floor(lights, occluder);
        ProbeSet probes = ProbeCache.Get($"floor, method 2: {what}", () => KernelProbes.FloorDirectLight(lit, 12, method2: true));
        return ProbeTest.Run(s.Method2(lit.Scene), probes, Samples, seed, what);
    }
}
