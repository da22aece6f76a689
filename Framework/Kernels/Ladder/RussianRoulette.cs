using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Kernels;

/// <summary>
/// Russian roulette by the path's throughput, as Mitsuba 3 plays it (its <c>rr_depth</c> 5): the first four bounces always go
/// on; from the fifth on a path survives with probability min(largest channel of its throughput, 0.95), and a survivor
/// carries 1 / survival more. Slide 36's roulette (<see cref="Material.SurvivalProbability"/>) plays at every hit by the
/// albedo; this one lets the short paths that carry most of the light live, and ends a path once it carries little,
/// whatever the surfaces it met. (smallpt also waits five bounces, but then plays by the albedo of the surface.)
/// </summary>
public static class RussianRoulette
{
    /// <summary>The first bounce at which the roulette is played (Mitsuba's default <c>rr_depth</c>).</summary>
    public const int FirstBounce = 5;

    /// <summary>The most a survival probability can be, so that a path that carries much still ends some time (Mitsuba's 0.95).</summary>
    public const float MaxSurvival = 0.95f;

    /// <summary>
    /// The probability that a path whose throughput after this bounce is <paramref name="throughput"/> goes on, at the path's
    /// <paramref name="bounce"/>-th bounce (1 for the bounce at the first hit): 1 before <see cref="FirstBounce"/> (0 for a path
    /// that carries nothing), from it on min(largest channel, <see cref="MaxSurvival"/>).
    /// </summary>
    public static float Survival(Vector3 throughput, int bounce)
    {
        float largest = MaxComponent(throughput);
        return bounce < FirstBounce && largest > 0 ? 1 : MathF.Min(largest, MaxSurvival);
    }
}
