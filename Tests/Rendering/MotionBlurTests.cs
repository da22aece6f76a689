using System.Numerics;
using PathTracing.Imaging;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Scenes;
using PathTracing.Scenes.BuiltIn;
using PathTracing.Statistics;
using static PathTracing.RTTools;

namespace PathTracing.Tests.Rendering;

/// <summary>
/// Slide 11's motion blur: a picture taken while the shutter is open is the average over the shutter of the still pictures,
/// each sample at its own time. Mitsuba 3 renders no moving shapes, so the reference is this average itself.
/// </summary>
public class MotionBlurTests(ITestOutputHelper output)
{
    private const int Size = 32, SamplesPerPixel = 512;

    /// <summary>
    /// How many still pictures stand for the shutter: at 1/64 of the shutter apart the flying ball of <c>motion</c> moves a third
    /// of a pixel (at 32x32). A pixel's value is a smooth function of time but where an edge enters or leaves the pixel, so the
    /// midpoint rule over 64 instants is off by a few parts in ten thousand of the ball's contrast, far below the noise of a block
    /// at 512 samples per pixel (a per cent or more of its value).
    /// </summary>
    private const int StillCount = 64;

    /// <summary>
    /// The blurred picture (512 spp) and the mean of 64 stills at the midpoints (k + 0.5) / 64 of the shutter (8 spp each, the
    /// moving shapes placed there as still ones: the same samples in all) agree block by block (4x4 pixels), by z-scores whose
    /// standard error has both renders' noise (ImageComparison, as against Mitsuba's references, with the second image's variance
    /// added rather than modelled). The bound on |z| is 5: of about 190 scores, under agreement the largest passes 5 with
    /// probability about 1e-4; a time drawn wrongly puts a moving shape or its shadow somewhere else in a whole block, tens of
    /// standard errors. The scenes and kernels: on <c>motion</c>, <c>pathtracer.nee</c> (bounces and shadow rays) and
    /// <c>method2</c> (shadow rays from the camera's hit); on <see cref="SlidingUnderALamp"/>, where bounces and mirror rays
    /// decide what is seen, <c>pathtracer</c> (its shadows are found by bounces) and <c>pathtracer.nee</c> (in the mirror, and in
    /// a rough metal in its place); <c>method1</c> there (its hemisphere ray finds the lamp past the box); a glass ball before
    /// the box's path (refracted and reflected rays) with <c>pathtracer</c>; and under a sky with <c>method2</c> (its ray to the sky).
    /// </summary>
    [Theory]
    [InlineData("motion", "pathtracer.nee")]
    [InlineData("motion", "method2")]
    [InlineData("sliding", "pathtracer")]
    [InlineData("sliding", "pathtracer.nee")]
    [InlineData("sliding glossy", "pathtracer.nee")]
    [InlineData("sliding", "method1")]
    [InlineData("sliding glass", "pathtracer")]
    [InlineData("sliding sky", "method2")]
    public void The_blurred_picture_is_the_average_of_the_still_pictures_over_the_shutter(string scene, string kernel)
    {
        ComparisonResult result = CompareWithStills(scene, kernel, TimeDraw.PerSample);
        output.WriteLine($"{scene}, {kernel}: {result}");
        Assert.True(result.Agrees, $"{scene}, {kernel}: the blurred picture is not the stills' average: {result}");
    }

    /// <summary>
    /// A floor under a large square lamp, a box that slides across it while the shutter is open, and a mirror behind that shows
    /// both: the box's shadow, which the plain path tracer finds only by its bounces, and its image in the mirror are where the
    /// bounce and the mirror ray say the box is.
    /// </summary>
    internal static Scene SlidingUnderALamp(bool glossy = false, bool glass = false, bool sky = false)
    {
        var scene = new Scene("sliding")
        {
            Environment = sky ? new Vector3(0.6f, 0.7f, 0.9f) : Vector3.Zero,
            Camera = new Camera(new Vector3(0, 1.2f, 2.5f), new Vector3(0, 0.3f, 0), Vector3.UnitY, 50) { Shutter = new Shutter(0, 1) },
        };
        scene.Add(Rectangle.FromTransform(Matrix4x4.CreateScale(2, 2, 1) * Transforms.RotateX(-90)), Material.Diffuse(new Vector3(0.8f)), "floor");
        scene.Add(Rectangle.FromTransform(Matrix4x4.CreateScale(0.6f) * Transforms.RotateX(90) * Transforms.Translate(0, 1.5f, 0)), Material.Light(new Vector3(4)), "lamp");
        scene.Add(new Moving(Box.FromCorners(new Vector3(-0.7f, 0, -0.2f), new Vector3(-0.3f, 0.4f, 0.2f)), new Vector3(1, 0, 0)),
            Material.Diffuse(new Vector3(0.7f, 0.3f, 0.2f)), "sliding box");
        scene.Add(Rectangle.FromTransform(Matrix4x4.CreateScale(1.5f, 0.8f, 1) * Transforms.Translate(0, 0.8f, -1.2f)), glossy ? Material.Glossy(new Vector3(0.9f), 0.1f) : Material.Mirror(new Vector3(0.9f)), "mirror");
        // a glass ball before the box's path, through which the camera sees it refracted
        if (glass) scene.Add(new Sphere(new Vector3(0, 0.3f, 0.7f), 0.3f), Material.Glass(1.5f), "glass ball");
        return scene;
    }

    private static Scene Named(string scene) =>
        scene == "motion" ? Motion.Create() : SlidingUnderALamp(glossy: scene == "sliding glossy", glass: scene == "sliding glass", sky: scene == "sliding sky");

    /// <summary>What a broken renderer does with the time.</summary>
    public enum TimeDraw
    {
        /// <summary>Each sample its own, uniform in the shutter (the frame renderer's).</summary>
        PerSample,
        /// <summary>One time for all samples of a pixel: each pixel is one still picture, not their average.</summary>
        PerPixel,
        /// <summary>Time 0 for every ray: the still picture at the shutter's opening.</summary>
        Zero,
    }

    /// <summary>
    /// The same comparison fails for a time drawn once a pixel (each pixel shows one instant: measured mean z^2 11.7, max |z| 16.8)
    /// and for time 0 throughout (the still picture at the opening: 128, 52). One time a frame for all pixels is not caught here:
    /// each frame is then a still at a uniform time, and their average converges to the same picture (mean z^2 0.95, max |z|
    /// 2.3); <see cref="Each_camera_sample_draws_its_time_uniformly_in_the_shutter"/> catches it, within one frame.
    /// </summary>
    [Theory]
    [InlineData(TimeDraw.PerPixel)]
    [InlineData(TimeDraw.Zero)]
    public void A_time_not_drawn_for_each_sample_fails_the_comparison(TimeDraw draw)
    {
        ComparisonResult result = CompareWithStills("motion", "pathtracer.nee", draw);
        output.WriteLine($"time {draw}: {result}");
        Assert.False(result.Agrees, $"time {draw}: the comparison should fail, yet {result}");
    }

    /// <summary>
    /// Method 2 whose shadow rays forget the camera ray's time (they test the shapes where they are at time 0) fails it too: the
    /// moving shapes' shadows stay where they start (measured mean z^2 443, max |z| 92). The framework's own shadow ray
    /// (Method2.VisibleLight) without the time, tried once, failed <c>pathtracer.nee</c>'s comparison on <c>motion</c> the same
    /// way (68, 39), a diffuse bounce without it <c>pathtracer</c>'s on <c>sliding</c> (3.2, 7.2), a mirror ray without it
    /// <c>pathtracer.nee</c>'s there (4.2, 13), a rough metal's ray without it <c>pathtracer.nee</c>'s with the metal (2.6, 9.5).
    /// </summary>
    [Fact]
    public void Shadow_rays_that_forget_the_time_fail_the_comparison()
    {
        Scene scene = Motion.Create();
        var broken = new Method2WithTimelessShadowRays(scene);
        Accumulator blurred = FrameRenderer.Render(broken, scene.Camera, Size, Size, SamplesPerPixel, seed: 1);
        ComparisonResult result = Compare(blurred, Stills.Average(scene, "method2", StillCount, Size, SamplesPerPixel / StillCount, seed: 1000));
        output.WriteLine($"method2, shadow rays at time 0: {result}");
        Assert.False(result.Agrees, $"shadow rays without the time should fail, yet {result}");
    }

    private static ComparisonResult CompareWithStills(string sceneName, string kernel, TimeDraw draw)
    {
        Scene scene = Named(sceneName);
        Accumulator blurred = Render(KernelRegistry.Create(kernel, scene), draw, seed: 1);
        return Compare(blurred, Stills.Average(scene, kernel, StillCount, Size, SamplesPerPixel / StillCount, seed: 1000));
    }

    /// <summary>Blocks of 4x4 pixels, z against both images' standard errors, |z| &lt; 5 (see the theory above).</summary>
    private static ComparisonResult Compare(Accumulator blurred, (Image Mean, Image VarianceOfMean) stills)
    {
        Image variance = blurred.VarianceImage();
        for (int i = 0; i < variance.Pixels.Length; i++) variance.Pixels[i] += stills.VarianceOfMean.Pixels[i];
        return ImageComparison.Compare(blurred.ToImage(), variance, stills.Mean, blockSize: 4, referenceVarianceScale: 0, maxZ: 5);
    }

    /// <summary>The frame renderer's picture, or for a broken way of drawing the time its loop with the time drawn that way.</summary>
    private static Accumulator Render(IKernel kernel, TimeDraw draw, uint seed)
    {
        Camera camera = kernel.Scene.Camera;
        if (draw == TimeDraw.PerSample) return FrameRenderer.Render(kernel, camera, Size, Size, SamplesPerPixel, seed);
        var accumulator = new Accumulator(Size, Size);
        CameraView view = camera.ForImage(Size, Size);
        Shutter shutter = camera.Shutter;
        for (uint s = 0; s < SamplesPerPixel; s++)
        {
            Parallel.For(0, Size, y =>
            {
                for (int x = 0; x < Size; x++)
                {
                    int pixel = y * Size + x;
                    var rng = new Rng(seed, s, (uint)pixel);
                    Ray ray = view.Generate(x, y, ref rng);
                    var pixelRng = new Rng(seed + 2, 0, (uint)pixel);
                    ray.Time = draw switch
                    {
                        TimeDraw.PerPixel => shutter.SampleTime(ref pixelRng),
                        _ => 0,
                    };
                    accumulator.Add(pixel, kernel.Sample(ray, ref rng));
                }
            });
            accumulator.CompleteFrame(1);
        }
        return accumulator;
    }

    /// <summary>
    /// A shutter that opens and closes at the same instant renders the still picture of that instant: at time 0 the same bytes
    /// as the scene with its moving shapes standing still where they start (no time is drawn, and a ray moved back by 0 is the
    /// ray); at time 0.5 the same picture within the noise (by other seeds: the shape moved by a float's 0.5 * velocity and the
    /// ray moved back by as much are not the same sums to the bit), |z| &lt; 5 per 4x4 block as above.
    /// </summary>
    [Fact]
    public void A_zero_length_shutter_renders_the_still_picture_of_that_instant()
    {
        Scene scene = Motion.Create();
        scene.Camera = scene.Camera.WithShutter(Shutter.Instant(0));
        IKernel moving = KernelRegistry.Create("pathtracer.nee", scene);
        Scene still = Stills.At(scene, 0);
        Assert.False(still.HasMotion);
        Assert.Equal(FrameRenderer.Render(KernelRegistry.Create("pathtracer.nee", still), still.Camera, Size, Size, 16, seed: 3).ToImage().Pixels,
            FrameRenderer.Render(moving, scene.Camera, Size, Size, 16, seed: 3).ToImage().Pixels);

        Scene half = Motion.Create();
        half.Camera = half.Camera.WithShutter(Shutter.Instant(0.5f));
        Accumulator blurredAtHalf = FrameRenderer.Render(KernelRegistry.Create("pathtracer.nee", half), half.Camera, Size, Size, 256, seed: 5);
        Scene placed = Stills.At(half, 0.5f);
        Accumulator stillAtHalf = FrameRenderer.Render(KernelRegistry.Create("pathtracer.nee", placed), placed.Camera, Size, Size, 256, seed: 6);
        ComparisonResult result = Compare(blurredAtHalf, (stillAtHalf.ToImage(), stillAtHalf.VarianceImage()));
        output.WriteLine($"shutter closed at 0.5 against the shapes placed at 0.5: {result}");
        Assert.True(result.Agrees, result.ToString());
    }

    /// <summary>
    /// The camera rays' times are uniform in the shutter: 64x64 pixels at one sample, shutter from 2 to 5, the times in 16
    /// equal bins: chi-square with 15 degrees of freedom, below 37.7 with probability 0.999 when they are uniform (one time for
    /// the whole frame puts them all in one bin). And each pixel's four samples do not share one time.
    /// </summary>
    [Fact]
    public void Each_camera_sample_draws_its_time_uniformly_in_the_shutter()
    {
        Scene scene = Motion.Create();
        var camera = scene.Camera.WithShutter(new Shutter(2, 5));
        var times = new TimeOfRay(scene);
        Image one = FrameRenderer.Render(times, camera, 64, 64, 1, seed: 9).ToImage();
        var bins = new int[16];
        for (int y = 0; y < 64; y++)
            for (int x = 0; x < 64; x++)
            {
                float t = one[x, y].X;
                Assert.InRange(t, 2f, 5f);
                bins[Math.Min(15, (int)((t - 2) / 3 * 16))]++;
            }
        double expected = 64 * 64 / 16.0, chiSquare = bins.Sum(n => (n - expected) * (n - expected) / expected);
        output.WriteLine($"chi-square of 4096 times in 16 bins: {chiSquare:F1} (bins {string.Join(" ", bins)})");
        Assert.True(chiSquare < 37.7, $"the times are not uniform in the shutter: chi-square {chiSquare:F1}, bins {string.Join(" ", bins)}");

        Accumulator four = FrameRenderer.Render(times, camera, 8, 8, 4, seed: 9);
        for (int y = 0; y < 8; y++)
            for (int x = 0; x < 8; x++)
                Assert.True(four.VarianceOfMean(x, y).X > 0, $"pixel ({x}, {y}): its four samples have one time");
    }

    /// <summary>A scene where nothing moves draws no time, whatever its shutter: an open shutter renders the bytes of a closed one.</summary>
    [Fact]
    public void A_still_scene_renders_the_same_bytes_whatever_its_shutter()
    {
        Scene scene = Cornell.Create();
        IKernel kernel = KernelRegistry.Create("pathtracer.nee", scene);
        Assert.Equal(FrameRenderer.Render(kernel, scene.Camera, 16, 16, 4, seed: 2).ToImage().Pixels,
            FrameRenderer.Render(kernel, scene.Camera.WithShutter(new Shutter(0, 1)), 16, 16, 4, seed: 2).ToImage().Pixels);
    }

    /// <summary>Returns the camera ray's time as its red channel.</summary>
    private sealed class TimeOfRay(Scene scene) : Kernel(scene)
    {
        public override Vector3 Sample(Ray ray, ref Rng rng) => new(ray.Time, 0, 0);
    }

    /// <summary>Method 2 as slide 22 writes it, but its shadow ray is made without the time: it sees the moving shapes where they start.</summary>
    private sealed class Method2WithTimelessShadowRays(Scene scene) : Method2(scene)
    {
        protected override Vector3 AreaLight(in Ray ray, Material material, ref Rng rng)
        {
            Vector3 I = ray.I;
            LightPoint light = Scene.RandomPointOnLight(ref rng);
            Vector3 L = light.P - I;
            float dist = L.Length();
            L /= dist;
            float cos_o = light.Cosine(-L), cos_i = Vector3.Dot(L, ray.N);
            if (!(cos_o > 0) || !(cos_i > 0)) return BLACK;
            float epsilon = MathF.Max(EpsilonAt(I), EpsilonAt(light.P));
            // the mistake: a new shadow ray at time 0, whatever the time of the ray that found I
            if (Scene.IsOccluded(new Ray(I + epsilon * L, L, dist - 2 * epsilon))) return BLACK;
            float solidAngle = cos_o * light.LIGHTAREA / (dist * dist);
            return material.diffuse * INVPI * Scene.lightCount * light.lightColor * solidAngle * cos_i;
        }
    }
}
