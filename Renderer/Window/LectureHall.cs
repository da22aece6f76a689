using System.Diagnostics;
using PathTracing.Imaging;

namespace PathTracing.Rendering.Window;

/// <summary>
/// The session's parts for the lecture hall: projector mode (a fixed render size shown scaled into a window of
/// any size, letterboxed, and F11 for fullscreen), the split screen's two whole-frame renders, the live error
/// against the scene's converged reference with its log-log plot, and restarting after a hot reload.
/// </summary>
public sealed partial class LiveSession
{
    // The window's client area, under the gate (0: not told yet, the render size).
    private int displayWidth, displayHeight;
    private int reloads;

    // The worker's: each kernel's own rendering time since the restart, its reference, its error, the history.
    private double leftSeconds, rightSeconds;
    private Image? leftReference, rightReference;
    private double? leftError, rightError;
    private readonly ErrorHistory errorHistory = new();

    // Published under the gate for the overlay's plot.
    private (double Seconds, double Error)[][] publishedCurves = [[], []];

    /// <summary>Set by F11: the window goes fullscreen (the render keeps its size; the picture is scaled).</summary>
    public bool Fullscreen { get; private set; }
    /// <summary>How many hot reloads this session has restarted for.</summary>
    public int Reloads { get { lock (gate) return reloads; } }
    /// <summary>Where the newest frame's picture sits in the window.</summary>
    public Letterbox Letterbox { get { lock (gate) return PublishedBox(); } }
    /// <summary>The curves of the error plot as last published (empty without a reference).</summary>
    public (double Seconds, double Error)[][] ErrorCurves { get { lock (gate) return publishedCurves; } }

    /// <summary>
    /// The window's client area changed: the picture is scaled into it (projector mode). The render keeps its
    /// size and its average, so a larger window costs no more per frame.
    /// </summary>
    public void Resize(int newWidth, int newHeight)
    {
        if (newWidth <= 0 || newHeight <= 0) return;
        lock (gate) (displayWidth, displayHeight) = (newWidth, newHeight);
    }

    /// <summary>The mouse pointer in window pixels: through the letterbox to image pixels (outside the picture clears it).</summary>
    public void SetWindowPointer(int x, int y)
    {
        (int ix, int iy) = Letterbox.ToImage(x, y);
        SetPointer(ix, iy);
    }

    /// <summary>The published frame in the window (the caller holds the gate).</summary>
    private Letterbox PublishedBox() =>
        new(publishedWidth, publishedHeight, displayWidth > 0 ? displayWidth : publishedWidth, displayHeight > 0 ? displayHeight : publishedHeight);

    private void ToggleFullscreen() => Fullscreen = !Fullscreen;

    /// <summary>The kernel instance made for <see cref="Kernels"/>[<paramref name="index"/>], or null while none is (tests).</summary>
    internal PathTracing.Kernels.IKernel? CachedKernel(int index) => kernels[index];

    /// <summary>
    /// A hot reload changed code: drop every kernel instance, so the next frame is made by new ones of the new
    /// code, and restart the average. Called on the runtime's thread.
    /// </summary>
    internal void ReloadKernels(string note)
    {
        lock (gate)
        {
            // A window closing as the reload arrives has nothing left to restart.
            if (stop.IsCancellationRequested) return;
            Array.Clear(kernels);
            reloads++;
            message = note;
            messageUntil = Stopwatch.GetTimestamp() + 4 * Stopwatch.Frequency;
            idle = false;
            Restart();
        }
        wake.Set();
        Console.WriteLine(note);
    }

    /// <summary>
    /// The split screen: both kernels render the whole frame, each into its own accumulator, so each half of the
    /// window shows its own kernel's half and both energies and errors are of the same whole image. Each kernel's
    /// time is its own, for the error plot.
    /// </summary>
    private long RenderBoth(int leftIndex, int rightIndex, Camera view, RenderSettings settings, CancellationToken cancel)
    {
        long start = Stopwatch.GetTimestamp();
        long rays = RenderWith(leftIndex, view, left, settings, cancel);
        double first = Stopwatch.GetElapsedTime(start).TotalSeconds;
        long middle = Stopwatch.GetTimestamp();
        rays += RenderWith(rightIndex, view, right, settings, cancel);
        leftSeconds += first;
        rightSeconds += Stopwatch.GetElapsedTime(middle).TotalSeconds;
        return rays;
    }

    /// <summary>
    /// The worker starts over (a restart, or a kernel that failed): empty averages, and no time, rays, frames or
    /// error measured yet.
    /// </summary>
    private void ClearMeasurements()
    {
        left.Reset();
        right.Reset();
        elapsedSeconds = 0;
        raysSinceReset = framesSinceReset = 0;
        leftSeconds = rightSeconds = 0;
        leftError = rightError = null;
        errorHistory.Clear();
    }

    /// <summary>
    /// After a restart: the references of the kernels on screen (of what each estimates, at the render's size).
    /// A reference is of the scene's own camera: after a move, a turn or a drag there is none until Home.
    /// </summary>
    private void FindReferences(bool isSplit, int single, int leftIndex, int rightIndex, Camera view, int w, int h)
    {
        bool ownView = ReferenceEquals(view, Scene.Camera);
        leftReference = ownView ? ReferenceImages.Find(Scene, Kernels[isSplit ? leftIndex : single].Name, w, h) : null;
        rightReference = ownView && isSplit ? ReferenceImages.Find(Scene, Kernels[rightIndex].Name, w, h) : null;
    }

    /// <summary>After a frame: the relative error against the reference, for the first frames and then every fourth (cheap, on the worker).</summary>
    private void MeasureReferenceError(bool isSplit)
    {
        if (!isSplit) leftSeconds = elapsedSeconds;
        if (leftReference is null && rightReference is null) return;
        if (framesSinceReset > 8 && framesSinceReset % 4 != 0) return;
        if (leftReference is not null && ReferenceImages.RelativeError(left, leftReference) is double l)
        {
            leftError = l;
            errorHistory.Add(0, leftSeconds, l);
        }
        if (rightReference is not null && ReferenceImages.RelativeError(right, rightReference) is double r)
        {
            rightError = r;
            errorHistory.Add(1, rightSeconds, r);
        }
    }

    /// <summary>The readouts with the errors, and the plot's curves published.</summary>
    private FrameStats WithReferenceError(FrameStats readouts)
    {
        var curves = errorHistory.Snapshot();
        lock (gate) publishedCurves = curves;
        return readouts with { Error = leftError, RightError = rightError };
    }

    /// <summary>The error plot at the picture's bottom right, when there is a reference.</summary>
    private void DrawErrorPlot(DisplayFrame frame, Letterbox box, int scale)
    {
        var curves = ErrorCurves;
        if (curves.All(c => c.Length == 0)) return;
        ErrorPlot.Draw(frame.Rgba, frame.Width, frame.Height, ErrorPlot.Box(box.Left, box.Top, box.PictureWidth, box.PictureHeight, scale), curves, scale);
    }
}
