using System.Numerics;
using PathTracing.Kernels;

namespace PathTracing.Rendering;

/// <summary>What to render into an accumulator, and how.</summary>
public sealed record RenderSettings
{
    /// <summary>The seed every random stream derives from, with the sample index and the pixel.</summary>
    public uint Seed { get; init; } = 1;
    /// <summary>Samples per pixel per frame (the slides take one).</summary>
    public int SamplesPerFrame { get; init; } = 1;
    /// <summary>Threads to render with; -1 for all cores. The image does not depend on it.</summary>
    public int MaxThreads { get; init; } = -1;
    /// <summary>The columns to render, [first, end); the rest of the accumulator is left alone (the window's split screen).</summary>
    public int FirstColumn { get; init; }
    public int EndColumn { get; init; } = int.MaxValue;
}

/// <summary>
/// Renders frames into an <see cref="Accumulator"/> on all cores. A pixel's samples come from random
/// streams keyed by (seed, sample index, pixel), and a pixel is only ever written by the thread
/// rendering its row, so the image is the same bytes whatever the number of threads.
/// </summary>
public static class FrameRenderer
{
    /// <summary>
    /// Adds <see cref="RenderSettings.SamplesPerFrame"/> samples to every pixel and returns the number of
    /// rays traced. A cancelled frame throws <see cref="OperationCanceledException"/> and leaves the
    /// accumulator to be reset.
    /// </summary>
    public static long RenderFrame(IKernel kernel, Camera camera, Accumulator accumulator, RenderSettings settings,
        CancellationToken cancel = default)
    {
        CameraView view = camera.ForImage(accumulator.Width, accumulator.Height);
        int firstColumn = Math.Clamp(settings.FirstColumn, 0, accumulator.Width);
        int endColumn = Math.Clamp(settings.EndColumn, firstColumn, accumulator.Width);
        int spp = Math.Max(1, settings.SamplesPerFrame);
        uint firstSample = (uint)accumulator.SamplesPerPixel;
        long rays = 0;
        var options = new ParallelOptions { MaxDegreeOfParallelism = settings.MaxThreads, CancellationToken = cancel };
        try
        {
            RenderRows(kernel, accumulator, view, ExposureOf(camera, kernel.Scene), options, settings.Seed, firstSample, spp, firstColumn, endColumn, ref rays);
        }
        catch (AggregateException e) when (e.InnerExceptions.Count > 0)
        {
            // A kernel's own exception (a student's NotImplementedException) says more than Parallel's wrapper.
            System.Runtime.ExceptionServices.ExceptionDispatchInfo.Capture(e.InnerExceptions[0]).Throw();
        }
        accumulator.CompleteFrame(spp);
        return rays;
    }

    private static void RenderRows(IKernel kernel, Accumulator accumulator, CameraView view, Shutter shutter, ParallelOptions options, uint seed,
        uint firstSample, int spp, int firstColumn, int endColumn, ref long rays)
    {
        // The first sample's stream key is the same for every pixel: one SplitMix64 per frame, not per pixel.
        ulong firstKey = Rng.SampleKey(seed, firstSample);
        kernel = ForCameraRays(kernel);
        long total = 0;
        Parallel.For(0, accumulator.Height, options, () => 0L, (y, _, raysOnThread) =>
        {
            long before = RayCounter.Count;
            for (int x = firstColumn; x < endColumn; x++)
            {
                int pixel = y * accumulator.Width + x;
                for (int s = 0; s < spp; s++)
                {
                    var rng = s == 0 ? Rng.ForPixel(firstKey, (uint)pixel) : new Rng(seed, firstSample + (uint)s, (uint)pixel);
                    Ray ray = view.Generate(x, y, ref rng);
                    ray.Time = shutter.SampleTime(ref rng);
                    accumulator.Add(pixel, kernel.Sample(ray, ref rng));
                }
            }
            return raysOnThread + (RayCounter.Count - before);
        }, raysOnThread => Interlocked.Add(ref total, raysOnThread));
        rays = total;
    }

    /// <summary>Renders <paramref name="samplesPerPixel"/> samples per pixel into a new accumulator (tests, the command line).</summary>
    public static Accumulator Render(IKernel kernel, Camera camera, int width, int height, int samplesPerPixel,
        uint seed = 1, int maxThreads = -1)
    {
        var accumulator = new Accumulator(width, height);
        var settings = new RenderSettings { Seed = seed, MaxThreads = maxThreads, SamplesPerFrame = 1 };
        for (int i = 0; i < samplesPerPixel; i++) RenderFrame(kernel, camera, accumulator, settings);
        return accumulator;
    }

    /// <summary>The radiance of one sample through image point (x, y), for probing a kernel.</summary>
    public static Vector3 SamplePixel(IKernel kernel, Camera camera, int width, int height, int x, int y, uint seed, uint sample)
    {
        var rng = new Rng(seed, sample, (uint)(y * width + x));
        Ray ray = camera.ForImage(width, height).Generate(x, y, ref rng);
        ray.Time = ExposureOf(camera, kernel.Scene).SampleTime(ref rng);
        return ForCameraRays(kernel).Sample(ray, ref rng);
    }

    /// <summary>
    /// The interval the camera rays' times are drawn from (slide 11's motion blur, after the pixel's position, as Mitsuba
    /// draws them): the camera's shutter, in a scene where something moves; elsewhere the one instant it opens, for which
    /// no random number is drawn, so that a still scene renders the same bytes whatever its shutter.
    /// </summary>
    public static Shutter ExposureOf(Camera camera, Scene scene) => scene.HasMotion ? camera.Shutter : Shutter.Instant(camera.Shutter.Open);

    /// <summary>The kernel that camera rays go to: <paramref name="kernel"/>, or for a scene that hides its lights, <see cref="HiddenEmitters"/> around it.</summary>
    private static IKernel ForCameraRays(IKernel kernel) => kernel.Scene.HideEmitters ? new HiddenEmitters(kernel) : kernel;

    /// <summary>
    /// A kernel whose camera rays first pass the lights, for a scene that hides them from the camera
    /// (<see cref="Scene.HideEmitters"/>, Mitsuba's <c>hide_emitters</c>). A wrapper, so that the render loop of every other
    /// scene stays as it is.
    /// </summary>
    internal sealed class HiddenEmitters(IKernel inner) : IKernel
    {
        public Scene Scene => inner.Scene;

        public Vector3 Sample(Ray ray, ref Rng rng) => PastLights(Scene, ref ray) ? inner.Sample(ray, ref rng) : Vector3.Zero;

        /// <summary>
        /// Moves a camera ray past the lights it meets before anything else (as Mitsuba skips them), and returns false when
        /// the camera sees black along it: when it then leaves the scene, or passes more lights than any real scene stacks up.
        /// </summary>
        internal static bool PastLights(Scene scene, ref Ray ray)
        {
            for (int passed = 0; passed < 1000; passed++)
            {
                Ray probe = new(ray.O, ray.D, ray.t) { Time = ray.Time };
                scene.Intersect(ref probe);
                if (!probe.Hit) return false;
                if (!scene.GetMaterial(probe.objIdx).isLight) return true;
                Vector3 I = probe.I;
                float epsilon = RTTools.EpsilonAt(I);
                ray = new Ray(I + epsilon * ray.D, ray.D, ray.t - probe.t - epsilon) { Time = ray.Time };
            }
            return false;
        }
    }
}
