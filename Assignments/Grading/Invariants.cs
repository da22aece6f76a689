using PathTracing.Kernels;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// The invariants every kernel keeps whatever the scene: each sample is a finite colour and none is
/// negative (radiance is never negative: a negative sample means a cosine below zero was used).
/// </summary>
public static class Invariants
{
    public static CheckOutcome FiniteAndNotNegative(Func<Scene, IKernel> kernel, Scene scene, int grid, int samples, uint seed)
    {
        IKernel k = kernel(scene);
        Measurement m = Measurement.Of(k, GradingScenes.PixelCentres(scene, grid, grid).ToArray(), samples, seed);
        string where = $"{scene.Name}, {grid}x{grid} pixels x {samples} samples";
        if (m.InvalidSamples > 0)
            return CheckOutcome.Fail($"{where}: {m.InvalidSamples} of {m.TotalSamples} samples were NaN or infinite " +
                "(a division by zero, a zero-length vector normalised, an unbounded recursion's overflow?)");
        if (m.NegativeSamples > 0)
            return CheckOutcome.Fail($"{where}: {m.NegativeSamples} of {m.TotalSamples} samples were negative: a cosine below zero " +
                "was used (a direction below the surface, or a light seen from behind)");
        return CheckOutcome.Pass($"{where}: all {m.TotalSamples} samples finite and not negative");
    }
}
