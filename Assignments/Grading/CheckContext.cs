using System.Diagnostics;
using System.Numerics;
using PathTracing.Kernels;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// The running check's budget: a cancellation that the measuring loops look at between samples, so that a check
/// that ran out of time stops its threads, and a count of the samples finished, with the time of the last one,
/// so that its message can tell an endless loop (nothing finishes any more) from code that is merely slow.
/// <see cref="Graders.Run(Check, Submission, uint, TimeLimitPolicy?)"/> makes one per check; the threads the check
/// starts see it as <see cref="Current"/>.
/// </summary>
public sealed class CheckContext(CancellationToken cancellation)
{
    private static readonly AsyncLocal<CheckContext?> current = new();
    private readonly long started = Stopwatch.GetTimestamp();
    private long samplesDone, samplesPlanned, lastProgress = Stopwatch.GetTimestamp();

    /// <summary>The check running on this thread (and the threads it started), or null outside a check.</summary>
    public static CheckContext? Current => current.Value;

    /// <summary>Makes <paramref name="context"/> the current one on this thread and on the threads it starts from now on.</summary>
    public static void Enter(CheckContext context) => current.Value = context;

    public CancellationToken Cancellation => cancellation;

    /// <summary>Samples the check has finished so far (kernel samples, or hemisphere directions for Exercise 1).</summary>
    public long SamplesDone => Interlocked.Read(ref samplesDone);

    /// <summary>Samples the check has started measurements for so far: a lower bound on what it will do in all.</summary>
    public long SamplesPlanned => Interlocked.Read(ref samplesPlanned);

    /// <summary>How long ago the last sample finished (or the check started, if none has).</summary>
    public TimeSpan SinceLastProgress => Stopwatch.GetElapsedTime(Interlocked.Read(ref lastProgress));

    public TimeSpan Elapsed => Stopwatch.GetElapsedTime(started);

    public void Plan(long samples) => Interlocked.Add(ref samplesPlanned, samples);

    public void Done(long samples)
    {
        Interlocked.Add(ref samplesDone, samples);
        Interlocked.Exchange(ref lastProgress, Stopwatch.GetTimestamp());
    }

    /// <summary>Throws <see cref="OperationCanceledException"/> once the check has run out of time.</summary>
    public void ThrowIfCancelled() => cancellation.ThrowIfCancellationRequested();

    /// <summary>
    /// <paramref name="kernel"/> as the current check sees it: each sample first looks whether the check ran out of time,
    /// and counts as progress when it returns (for loops the graders do not own, such as <see cref="Rendering.FrameRenderer"/>'s).
    /// </summary>
    public static IKernel Observed(IKernel kernel) => Current is { } context ? new ObservedKernel(kernel, context) : kernel;

    private sealed class ObservedKernel(IKernel inner, CheckContext context) : IKernel
    {
        public Scene Scene => inner.Scene;

        public Vector3 Sample(Ray ray, ref Rng rng)
        {
            context.ThrowIfCancelled();
            Vector3 L = inner.Sample(ray, ref rng);
            context.Done(1);
            return L;
        }
    }
}
