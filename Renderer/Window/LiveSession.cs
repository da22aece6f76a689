using PathTracing.Kernels;

namespace PathTracing.Rendering.Window;

/// <summary>
/// Everything the live window does except the window: the state machine of the keys (kernel, camera,
/// exposure, pause, split screen, noise view, samples per frame), the progressive render on a worker
/// thread, and the RGBA frame the window uploads. The window only forwards events and draws, so all of
/// this is tested without a display. Its parts: the keys (LiveSession.Input.cs), the render worker
/// (LiveSession.Worker.cs), the overlay (LiveSession.Overlay.cs, its text OverlayText.cs), the camera
/// (CameraControl.cs) and its lens (LiveSession.Lens.cs), the lecture hall's projector, split screen and error plot (LectureHall.cs), P (SessionSave.cs)
/// and a kernel that throws (KernelFailure.cs).
/// </summary>
/// <remarks>
/// Threads: <see cref="HandleKey"/>, <see cref="Resize"/>, <see cref="SetPointer"/> and <see cref="Compose"/>
/// are called by the window's thread. The worker (<see cref="Start"/>, or a test calling <see cref="Step"/>)
/// is the only writer and reader of the accumulators: it renders a frame, tone maps it, and publishes the
/// result under a lock. A change that restarts the average cancels the frame being rendered, so the window
/// answers keys at once however slow the kernel.
/// </remarks>
public sealed partial class LiveSession : IDisposable
{
    public const int MaxSamplesPerFrame = 16;
    /// <summary>Each + or - multiplies or divides the exposure by this (half a stop).</summary>
    public static readonly float ExposureStep = MathF.Sqrt(2);
    /// <summary>The noise view shows white for a standard error of a quarter of display white, or more.</summary>
    public const float NoiseViewScale = 4;

    private readonly object gate = new();
    private readonly IKernel?[] kernels;
    private readonly uint seed;
    private readonly string outputFolder;
    private readonly AutoResetEvent wake = new(false);
    private readonly CancellationTokenSource stop = new();
    private Task? worker;

    // Settings: written by the window's thread, read by the worker, under the gate.
    private int kernelIndex, leftKernelIndex, rightKernelIndex;
    private Camera camera;
    private float exposure = 1;
    private bool paused, split, noiseView;
    private int samplesPerFrame = 1;
    private int width, height;
    private int settingsGeneration, displayGeneration;
    private bool saveRequested;
    private bool idle;
    private CancellationTokenSource frameCancel = new();

    // The worker's own: nobody else touches the accumulators while it runs.
    private Accumulator left, right;
    private int accumulatedGeneration = -1, shownDisplayGeneration = -1;
    private double elapsedSeconds;
    private long raysSinceReset, framesSinceReset;
    private byte[] workerFrame;

    // Published by the worker under the gate.
    private byte[] publishedFrame;
    private int publishedWidth, publishedHeight;
    private long publishedSerial;
    private bool publishedNoise;
    private FrameStats stats;
    private string? message;
    private long messageUntil;
    private IReadOnlyList<string> savedPaths = [];

    // The window's thread only.
    private int pointerX = -1, pointerY = -1;
    private long composedSerial = -1;
    private string composedOverlay = "";

    /// <summary>A session on <paramref name="scene"/> starting with <paramref name="kernelName"/> (null: the scene's default).</summary>
    public LiveSession(Scene scene, string? kernelName, int width, int height, uint seed = 1, string outputFolder = ".")
    {
        if (width <= 0 || height <= 0) throw new ArgumentException($"window size {width}x{height} must be positive");
        Scene = scene;
        Kernels = KernelRegistry.All;
        if (Kernels.Count == 0) throw new InvalidOperationException("no kernels are registered");
        kernels = new IKernel?[Kernels.Count];
        kernelIndex = IndexOf(RenderJob.KernelFor(scene, kernelName));
        leftKernelIndex = IndexOf("method1") is int m1 and >= 0 ? m1 : kernelIndex;
        rightKernelIndex = IndexOf("method2") is int m2 and >= 0 ? m2 : kernelIndex;
        KernelFor(kernelIndex);
        camera = scene.Camera;
        this.width = width;
        this.height = height;
        this.seed = seed;
        this.outputFolder = outputFolder;
        left = new Accumulator(width, height);
        right = new Accumulator(width, height);
        workerFrame = new byte[4 * width * height];
        publishedFrame = new byte[4 * width * height];
        publishedWidth = width;
        publishedHeight = height;
        stats = MakeStats();
        HotReload.Register(this);
    }

    public Scene Scene { get; }
    /// <summary>The kernels the number keys pick from, in <see cref="KernelRegistry"/> order.</summary>
    public IReadOnlyList<KernelInfo> Kernels { get; }

    public bool ShowHelp { get; private set; }
    public bool ShowInfo { get; private set; }
    public bool ShowOverlay { get; private set; } = true;
    /// <summary>Set by Esc: the window closes.</summary>
    public bool CloseRequested { get; private set; }
    /// <summary>How many keys <see cref="HandleKey"/> has acted on (tests wait for a key to arrive).</summary>
    public int KeysHandled { get; private set; }

    public string KernelName { get { lock (gate) return Kernels[kernelIndex].Name; } }
    public string LeftKernelName { get { lock (gate) return Kernels[leftKernelIndex].Name; } }
    public string RightKernelName { get { lock (gate) return Kernels[rightKernelIndex].Name; } }
    public Camera Camera { get { lock (gate) return camera; } }
    public float Exposure { get { lock (gate) return exposure; } }
    public bool Paused { get { lock (gate) return paused; } }
    public bool Split { get { lock (gate) return split; } }
    public bool NoiseView { get { lock (gate) return noiseView; } }
    public int SamplesPerFrame { get { lock (gate) return samplesPerFrame; } }
    public (int Width, int Height) Size { get { lock (gate) return (width, height); } }
    /// <summary>The readouts of the newest published frame.</summary>
    public FrameStats Stats { get { lock (gate) return stats; } }
    /// <summary>The files the last P wrote.</summary>
    public IReadOnlyList<string> SavedPaths { get { lock (gate) return savedPaths; } }
    /// <summary>Frames published so far; a new value means a new image to upload.</summary>
    public long PublishedSerial { get { lock (gate) return publishedSerial; } }

    /// <summary>
    /// True when the worker has nothing to do (paused, everything shown, no request pending). Only then may
    /// a test read <see cref="LeftAccumulator"/> and <see cref="RightAccumulator"/>.
    /// </summary>
    public bool IsIdle { get { lock (gate) return idle; } }
    /// <summary>The accumulator of the whole image, or of the left half in the split screen (read only while <see cref="IsIdle"/>).</summary>
    public Accumulator LeftAccumulator => left;
    /// <summary>The accumulator of the split screen's right half (read only while <see cref="IsIdle"/>).</summary>
    public Accumulator RightAccumulator => right;

    /// <summary>The kernel at <paramref name="index"/>, made once; made outside the lock (a student's constructor may be slow), cached under it.</summary>
    private IKernel KernelFor(int index)
    {
        lock (gate)
        {
            if (kernels[index] is { } made) return made;
        }
        IKernel kernel = KernelRegistry.Create(Kernels[index].Name, Scene);
        lock (gate) return kernels[index] ??= kernel;
    }

    private int IndexOf(string name)
    {
        for (int i = 0; i < Kernels.Count; i++)
            if (string.Equals(Kernels[i].Name, name, StringComparison.OrdinalIgnoreCase)) return i;
        return -1;
    }

    private FrameStats MakeStats() =>
        new(Scene.Name, Kernels[kernelIndex].Name, 0, samplesPerFrame, 0, 0, 0, 0, null, exposure, paused);
}
