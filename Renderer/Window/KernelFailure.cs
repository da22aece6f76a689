namespace PathTracing.Rendering.Window;

/// <summary>A kernel threw while rendering a frame (a student's kernel not written yet throws NotImplementedException).</summary>
public sealed class KernelFailedException(string kernel, Exception inner)
    : Exception($"kernel {kernel} failed: {inner.Message}", inner)
{
    public string Kernel { get; } = kernel;
}

/// <summary>
/// A kernel that throws does not wedge the window: the frame it was rendering is dropped, the image goes
/// black with a message naming the kernel and the exception's message, and the worker waits. The message
/// belongs to those settings: it goes as soon as anything restarts the average (another kernel, R, a move),
/// and rendering goes on at once with the new settings (with the same kernel, it fails and says so again).
/// </summary>
public sealed partial class LiveSession
{
    // Under the gate: the settings generation whose render failed (-1: none), and why.
    private int failedGeneration = -1;
    private string failure = "";

    /// <summary>The message for the kernel that failed under the current settings, or null while rendering works.</summary>
    public string? Failure
    {
        get
        {
            lock (gate) return failedGeneration == settingsGeneration ? failure : null;
        }
    }

    /// <summary>Renders one frame with kernel <paramref name="index"/>; a kernel's own exception comes out as <see cref="KernelFailedException"/>.</summary>
    private long RenderWith(int index, Camera view, Accumulator target, RenderSettings settings, CancellationToken cancel)
    {
        try
        {
            return FrameRenderer.RenderFrame(KernelFor(index), view, target, settings, cancel);
        }
        catch (Exception e) when (e is not OperationCanceledException and not OutOfMemoryException)
        {
            throw new KernelFailedException(Kernels[index].Name, e);
        }
    }

    /// <summary>The worker's side of a failure: forget the half-rendered frame and keep the message for <paramref name="generation"/>.</summary>
    private void Failed(KernelFailedException e, int generation)
    {
        Console.Error.WriteLine($"{e.Message} ({e.InnerException?.GetType().Name}); pick another kernel");
        ClearMeasurements(); // nor the error of the frames before it: the picture is black
        lock (gate)
        {
            failedGeneration = generation;
            failure = e.Message + "; pick another kernel";
        }
    }

    /// <summary>True when the settings of <paramref name="generation"/> have failed: nothing to render until they change.</summary>
    private bool HasFailed(int generation) => failedGeneration == generation;
}
