using System.Diagnostics;
using System.Numerics;

namespace PathTracing.Rendering.Window;

public sealed partial class LiveSession
{
    /// <summary>Starts the worker thread that renders frames until <see cref="Dispose"/>.</summary>
    public void Start()
    {
        if (worker is not null) return;
        worker = Task.Factory.StartNew(WorkerLoop, CancellationToken.None, TaskCreationOptions.LongRunning, TaskScheduler.Default);
    }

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
