using PathTracing.Imaging;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Statistics;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// The render test: a submission's kernel and the framework's reference kernel render the same small
/// image with different seeds, and <see cref="ImageComparison"/> compares them block by block (z-scores
/// of block means against the two renders' noise). Where no exact answer is known, as in the Cornell box
/// with its many bounces, this is how a kernel is held to the reference behaviour.
/// </summary>
public static class ReferenceComparison
{
    /// <summary>Renders both kernels at <paramref name="size"/> x <paramref name="size"/> and compares them.</summary>
    public static CheckOutcome Run(Func<Scene, IKernel> submission, Func<Scene, IKernel> reference, Func<Scene> makeScene,
        int size, int samplesPerPixel, uint seed, string what)
    {
        Scene scene = makeScene();
        IKernel tested = submission(scene);
        IKernel correct = reference(scene);
        Accumulator mine = Render(tested, scene.Camera, size, samplesPerPixel, seed);
        Accumulator theirs = Render(correct, scene.Camera, size, samplesPerPixel, seed ^ 0x5EED5EEDu);
        return Compare(mine, theirs.ToImage(), what);
    }

    /// <summary>
    /// <see cref="Run(Func{Scene, IKernel}, Func{Scene, IKernel}, Func{Scene}, int, int, uint, string)"/> against the reference's
    /// render made already with as many samples per pixel (the student edition stores it: <see cref="StoredReferences"/>).
    /// </summary>
    public static CheckOutcome Run(Func<Scene, IKernel> submission, Image theirs, Func<Scene> makeScene, int samplesPerPixel, uint seed, string what)
    {
        Scene scene = makeScene();
        Accumulator mine = Render(submission(scene), scene.Camera, theirs.Width, samplesPerPixel, seed);
        return Compare(mine, theirs, what);
    }

    /// <summary>The reference's render of <see cref="Run(Func{Scene, IKernel}, Func{Scene, IKernel}, Func{Scene}, int, int, uint, string)"/>.</summary>
    public static Image RenderReference(IKernel reference, Camera camera, int size, int samplesPerPixel, uint seed) =>
        Render(reference, camera, size, samplesPerPixel, seed ^ 0x5EED5EEDu).ToImage();

    private static CheckOutcome Compare(Accumulator mine, Image theirs, string what)
    {
        if (mine.InvalidSamples > 0)
            return CheckOutcome.Fail($"{what}: {mine.InvalidSamples} samples were NaN or infinite; radiance must be a finite colour");
        // Both renders are estimates with the same number of samples: the reference's variance is taken as the
        // render's (scale 1). Blocks of 4 x 4 pixels; |z| below 6 (about 2e-9 per score if Gaussian, a margin for heavy-tailed light paths).
        ComparisonResult result = ImageComparison.Compare(mine.ToImage(), mine.VarianceImage(), theirs, 4, 1.0, 6.0);
        if (result.Agrees) return CheckOutcome.Pass($"{what}: agrees with the reference kernel ({result})");
        string energy = result.RelativeEnergyError switch
        {
            < -0.5 => " The image is much too dark: light is lost (a missing factor, or paths that end too early).",
            > 0.5 => " The image is much too bright: energy is created (a factor applied twice, or a missing albedo).",
            _ => "",
        };
        return CheckOutcome.Fail($"{what}: differs from the reference kernel ({result}).{energy}");
    }

    /// <summary>
    /// <see cref="FrameRenderer.Render"/>'s frames, one sample per pixel each, inside the check's budget: every sample counts
    /// as progress, and a check that ran out of time stops at its next row.
    /// </summary>
    private static Accumulator Render(IKernel kernel, Camera camera, int size, int samplesPerPixel, uint seed)
    {
        var accumulator = new Accumulator(size, size);
        var settings = new RenderSettings { Seed = seed, SamplesPerFrame = 1 };
        CheckContext? context = CheckContext.Current;
        context?.Plan((long)size * size * samplesPerPixel);
        IKernel observed = CheckContext.Observed(kernel);
        for (int i = 0; i < samplesPerPixel; i++)
            FrameRenderer.RenderFrame(observed, camera, accumulator, settings, context?.Cancellation ?? default);
        return accumulator;
    }
}
