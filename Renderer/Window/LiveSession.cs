using System.Diagnostics;
using System.Globalization;
using System.Numerics;
using OpenTK.Input;
using PathTracing.Imaging;
using PathTracing.Kernels;

namespace PathTracing.Rendering.Window;

/// <summary>
/// Everything the live window does except the window: the state machine of the keys (kernel, camera,
/// exposure, pause, split screen, noise view, samples per frame), the progressive render on a worker
/// thread, and the RGBA frame the window uploads. The window only forwards events and draws, so all of
/// this is tested without a display.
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
        string name = kernelName ?? scene.DefaultKernel ?? KernelRegistry.DefaultName;
        kernelIndex = IndexOf(KernelRegistry.Get(name).Name);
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

    /// <summary>Starts the worker thread that renders frames until <see cref="Dispose"/>.</summary>
    public void Start()
    {
        if (worker is not null) return;
        worker = Task.Factory.StartNew(WorkerLoop, CancellationToken.None, TaskCreationOptions.LongRunning, TaskScheduler.Default);
    }

    /// <summary>Acts on one key, as the window's KeyDown event does. Returns false for keys the window does not use.</summary>
    public bool HandleKey(Key key, bool shift = false)
    {
        bool used = true;
        lock (gate)
        {
            switch (key)
            {
                case >= Key.Number1 and <= Key.Number9:
                    used = PickKernel(key - Key.Number1, shift);
                    break;
                case >= Key.Keypad1 and <= Key.Keypad9:
                    used = PickKernel(key - Key.Keypad1, shift);
                    break;
                // 0 comes after 9 on a keyboard's number row: the tenth kernel
                case Key.Number0 or Key.Keypad0:
                    used = PickKernel(9, shift);
                    break;
                case Key.W: Move(new Vector3(0, 0, 1)); break;
                case Key.S: Move(new Vector3(0, 0, -1)); break;
                case Key.A: Move(new Vector3(-1, 0, 0)); break;
                case Key.D: Move(new Vector3(1, 0, 0)); break;
                case Key.Q: Move(new Vector3(0, -1, 0)); break;
                case Key.E: Move(new Vector3(0, 1, 0)); break;
                case Key.Left: Turn(-TurnDegrees, 0); break;
                case Key.Right: Turn(TurnDegrees, 0); break;
                case Key.Up: Turn(0, TurnDegrees); break;
                case Key.Down: Turn(0, -TurnDegrees); break;
                case Key.Space:
                    paused = !paused;
                    displayGeneration++; // the readouts say PAUSED
                    break;
                case Key.R: Restart(); break;
                case Key.Home: ResetView(); break;
                case Key.Plus or Key.KeypadPlus:
                    exposure = Math.Min(exposure * ExposureStep, 1 << 16);
                    displayGeneration++;
                    break;
                case Key.Minus or Key.KeypadMinus:
                    exposure = Math.Max(exposure / ExposureStep, 1f / (1 << 16));
                    displayGeneration++;
                    break;
                case Key.BracketLeft or Key.PageDown: samplesPerFrame = Math.Max(1, samplesPerFrame - 1); break;
                case Key.BracketRight or Key.PageUp: samplesPerFrame = Math.Min(MaxSamplesPerFrame, samplesPerFrame + 1); break;
                case Key.P: saveRequested = true; break;
                case Key.V:
                    noiseView = !noiseView;
                    displayGeneration++;
                    break;
                case Key.F:
                    split = !split;
                    // The worker makes the kernels it lacks (after a hot reload, none are made): a constructor that
                    // throws is then a kernel failure on screen, not an exception out of the window's KeyDown.
                    Restart();
                    break;
                case Key.I: ShowInfo = !ShowInfo; break;
                case Key.O: ShowOverlay = !ShowOverlay; break;
                case Key.H: ShowHelp = !ShowHelp; break;
                case Key.F11: ToggleFullscreen(); break;
                case Key.Escape: CloseRequested = true; break;
                default: used = false; break;
            }
            if (used)
            {
                KeysHandled++;
                idle = false;
            }
        }
        if (used) wake.Set();
        return used;
    }

    private const float TurnDegrees = 5;

    /// <summary>Number key <paramref name="index"/> + 1: the kernel (in the split screen, of the left half, or with Shift the right).</summary>
    private bool PickKernel(int index, bool shift)
    {
        if (index >= Kernels.Count) return false;
        try
        {
            KernelFor(index);
        }
        catch (Exception e) when (e is not OutOfMemoryException)
        {
            // A student's kernel whose constructor throws: keep the current one and say why.
            message = $"kernel {Kernels[index].Name} cannot be made: {e.Message}";
            messageUntil = Stopwatch.GetTimestamp() + 8 * Stopwatch.Frequency;
            Console.Error.WriteLine(message);
            return true;
        }
        if (!split) kernelIndex = index;
        else if (shift) rightKernelIndex = index;
        else leftKernelIndex = index;
        Restart();
        return true;
    }

    private void Move(Vector3 direction)
    {
        // A step of a twentieth of the distance to the point looked at suits any scene's scale.
        float step = MathF.Max(0.01f, 0.05f * (camera.Target - camera.Position).Length());
        camera = camera.Moved(direction * step);
        Restart();
    }

    private void Turn(float yaw, float pitch)
    {
        camera = camera.Turned(yaw, pitch);
        Restart();
    }

    /// <summary>Starts the average over: the frame being rendered is cancelled, the worker resets before the next.</summary>
    private void Restart()
    {
        settingsGeneration++;
        frameCancel.Cancel();
        frameCancel = new CancellationTokenSource();
    }

    /// <summary>The mouse pointer, in image pixels from the top-left; outside the image clears it.</summary>
    public void SetPointer(int x, int y)
    {
        (pointerX, pointerY) = (x, y);
    }

    /// <summary>
    /// Fills <paramref name="frame"/> with what the window shows: the newest published image and, unless
    /// hidden with O, the readouts, help and probe drawn on it. Returns false when nothing changed since the
    /// last call, so the window uploads a texture only when there is something new.
    /// </summary>
    public bool Compose(DisplayFrame frame)
    {
        string overlay = ShowOverlay ? string.Join("\n", OverlayLines()) : "";
        Letterbox box;
        bool noise;
        lock (gate)
        {
            box = PublishedBox();
            noise = publishedNoise; // of the frame drawn here, read with it
            if (publishedSerial == composedSerial && overlay == composedOverlay && frame.Width == box.WindowWidth
                && frame.Height == box.WindowHeight) return false;
            frame.Resize(box.WindowWidth, box.WindowHeight);
            box.Draw(publishedFrame, frame.Rgba); // projector mode: scaled into the window, letterboxed
            composedSerial = publishedSerial;
        }
        composedOverlay = overlay;
        if (overlay.Length > 0) DrawOverlay(frame, box, noise);
        return true;
    }

    private void DrawOverlay(DisplayFrame frame, Letterbox box, bool noise)
    {
        int scale = box.FontScale;
        int lineHeight = BitmapFont.LineHeight * scale, margin = 3 * scale;
        // Readouts wrap to the window's width: at 160x90 they take several short lines.
        List<string> lines = OverlayLayout(frame.Width, scale);
        for (int i = 0; i < lines.Count; i++)
            BitmapFont.DrawLine(frame.Rgba, frame.Width, frame.Height, margin, margin + i * lineHeight, lines[i], scale);
        // The labels follow the frame on screen, which may still be the one from before F was pressed.
        FrameStats shown = Stats;
        if (noise) NoiseHeatMap.DrawLegend(frame, shown.Exposure, scale);
        if (shown.RightEnergy is not null && shown.Kernel.Split(" | ") is [string leftLabel, string rightLabel])
        {
            // The window column where the image's right half starts, and the picture's bottom corners.
            int middle = box.Left + (int)(((long)(box.ImageWidth / 2) * box.PictureWidth + box.ImageWidth - 1) / box.ImageWidth);
            for (int y = box.Top; y < box.Top + box.PictureHeight; y++)
            {
                int p = 4 * (y * frame.Width + middle);
                frame.Rgba[p] = frame.Rgba[p + 1] = frame.Rgba[p + 2] = 255;
            }
            int bottom = box.Top + box.PictureHeight - margin - BitmapFont.GlyphHeight * scale;
            BitmapFont.DrawLine(frame.Rgba, frame.Width, frame.Height, box.Left + margin, bottom, leftLabel, scale);
            BitmapFont.DrawLine(frame.Rgba, frame.Width, frame.Height,
                box.Left + box.PictureWidth - margin - BitmapFont.Measure(rightLabel, scale), bottom, rightLabel, scale);
        }
        DrawErrorPlot(frame, box, scale);
    }

    /// <summary>
    /// One unit of the worker's work: reset if the settings changed, save if asked, render a frame unless
    /// paused, and publish the tone-mapped image. Returns false when there was nothing to do.
    /// </summary>
    public bool Step()
    {
        bool reset, save, show, isPaused, isSplit, isNoise;
        int w, h, spp, generation, display, single, leftIndex, rightIndex;
        float shownExposure;
        Camera view;
        CancellationToken cancel;
        lock (gate)
        {
            generation = settingsGeneration;
            display = displayGeneration;
            (w, h, spp, view, shownExposure) = (width, height, samplesPerFrame, camera, exposure);
            (isPaused, isSplit, isNoise) = (paused, split, noiseView);
            (single, leftIndex, rightIndex) = (kernelIndex, leftKernelIndex, rightKernelIndex);
            reset = generation != accumulatedGeneration || left.Width != w || left.Height != h;
            save = saveRequested;
            saveRequested = false;
            show = display != shownDisplayGeneration;
            cancel = frameCancel.Token;
            if (!reset && !save && !show && (isPaused || HasFailed(generation)))
            {
                idle = true;
                return false;
            }
        }
        if (reset)
        {
            ClearMeasurements(); // the render's size is fixed: a larger window shows the picture scaled
            accumulatedGeneration = generation;
            FindReferences(isSplit, single, leftIndex, rightIndex, view, w, h);
            show = true;
        }
        if (save) Save(isSplit, single, leftIndex, rightIndex, shownExposure);
        if (!isPaused && !HasFailed(generation))
        {
            var settings = new RenderSettings { Seed = seed, SamplesPerFrame = FrameSamples(left, spp) };
            long start = Stopwatch.GetTimestamp();
            try
            {
                long rays;
                if (isSplit)
                {
                    rays = RenderBoth(leftIndex, rightIndex, view, settings, cancel);
                }
                else rays = RenderWith(single, view, left, settings, cancel);
                raysSinceReset += rays;
                elapsedSeconds += Stopwatch.GetElapsedTime(start).TotalSeconds;
                framesSinceReset++;
                MeasureReferenceError(isSplit);
            }
            catch (OperationCanceledException)
            {
                accumulatedGeneration = -1; // a cancelled frame leaves the accumulator half written
                return true;
            }
            catch (KernelFailedException e)
            {
                Failed(e, generation); // black, with the message, until the settings change
            }
            show = true;
        }
        if (show) Publish(isSplit, isNoise, shownExposure, display, single, leftIndex, rightIndex, isPaused, spp);
        return true;
    }

    private void Publish(bool isSplit, bool isNoise, float shownExposure, int display, int single, int leftIndex, int rightIndex,
        bool isPaused, int spp)
    {
        int w = left.Width, h = left.Height, middle = isSplit ? w / 2 : w;
        // Rows in parallel: at 640x360 tone mapping on one core would add several milliseconds to every frame.
        Parallel.For(0, h, y =>
        {
            for (int x = 0; x < w; x++)
            {
                Accumulator source = x < middle ? left : right;
                int i = 4 * (y * w + x);
                if (isNoise) NoiseHeatMap.Pixel(source, x, y, shownExposure, workerFrame.AsSpan(i, 3));
                else
                {
                    Vector3 average = source.Average(x, y);
                    workerFrame[i] = DisplayEncoder.ToByte(average.X, shownExposure);
                    workerFrame[i + 1] = DisplayEncoder.ToByte(average.Y, shownExposure);
                    workerFrame[i + 2] = DisplayEncoder.ToByte(average.Z, shownExposure);
                }
                workerFrame[i + 3] = 255;
            }
        });
        string kernel = isSplit ? $"{Kernels[leftIndex].Name} | {Kernels[rightIndex].Name}" : Kernels[single].Name;
        double energy = left.MeanRadiance(); // in the split screen each kernel's whole image
        double? rightEnergy = isSplit ? right.MeanRadiance() : null;
        var newStats = new FrameStats(Scene.Name, kernel, left.SamplesPerPixel, spp, elapsedSeconds,
            framesSinceReset == 0 ? 0 : 1000 * elapsedSeconds / framesSinceReset,
            elapsedSeconds == 0 ? 0 : raysSinceReset / elapsedSeconds / 1e6, energy, rightEnergy, shownExposure, isPaused);
        newStats = WithReferenceError(newStats);
        lock (gate)
        {
            if (publishedFrame.Length != workerFrame.Length) publishedFrame = new byte[workerFrame.Length];
            workerFrame.CopyTo(publishedFrame, 0);
            (publishedWidth, publishedHeight) = (w, h);
            publishedSerial++;
            stats = newStats;
            shownDisplayGeneration = display;
            publishedNoise = isNoise;
        }
    }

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

    private void WorkerLoop()
    {
        while (!stop.IsCancellationRequested)
        {
            try
            {
                if (!Step()) WaitHandle.WaitAny([wake, stop.Token.WaitHandle]);
            }
            catch (Exception e) when (e is not OperationCanceledException)
            {
                // A kernel that throws must not take the window down silently: say so, pause, keep answering keys.
                Console.Error.WriteLine($"rendering stopped: {e.GetType().Name}: {e.Message}");
                accumulatedGeneration = -1;
                lock (gate)
                {
                    paused = true;
                    message = $"rendering stopped: {e.Message}";
                    messageUntil = long.MaxValue;
                    displayGeneration++;
                }
            }
        }
    }

    /// <summary>Stops the worker, cancelling the frame in flight, and waits for it.</summary>
    public void Dispose()
    {
        HotReload.Unregister(this);
        lock (gate) stop.Cancel();
        lock (gate) frameCancel.Cancel();
        wake.Set();
        try
        {
            worker?.Wait(TimeSpan.FromSeconds(10));
        }
        catch (AggregateException)
        {
        }
        wake.Dispose();
    }
}
