using System.Numerics;
using MathNet.Numerics.Distributions;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Scenes;

namespace PathTracing.Tests.Geometry;

/// <summary>
/// The thin lens (slide 11, depth of field: sample the aperture), as Mitsuba's <c>thinlens</c> has it: a camera ray leaves a
/// uniform point of the lens's disk towards the point where the pinhole's ray meets the plane of focus, and a camera without
/// an aperture is the pinhole it was, ray for ray and random number for random number.
/// </summary>
public class ThinLensTests(ITestOutputHelper output)
{
    private static readonly Camera Pinhole = new(new Vector3(0.3f, 1.1f, 4), new Vector3(0, 1, 0), Vector3.UnitY, 40, FovAxis.X);

    /// <summary>
    /// With ApertureRadius 0 every camera ray is the pinhole's through the pixel's jittered point, to the bit, from the two
    /// numbers the pixel's jitter draws and no more: the kernel then draws the same next number as before the lens. So every
    /// picture rendered before the lens keeps its bytes (the pinned hashes too), whatever focus distance it is given.
    /// </summary>
    [Fact]
    public void Aperture_zero_gives_the_pinholes_rays_and_draws_no_extra_random_numbers()
    {
        var filtered = new Camera(Pinhole.Position, Pinhole.Target, Pinhole.Up, 40) { Filter = PixelFilter.Gaussian(), NearClip = 0.01f, FarClip = 100 };
        foreach (Camera pinhole in new[] { Pinhole, filtered })
        {
            CameraView view = pinhole.ForImage(24, 16), closed = pinhole.WithLens(0, 0.7f).ForImage(24, 16);
            for (uint pixel = 0; pixel < 24 * 16; pixel++)
            {
                int px = (int)pixel % 24, py = (int)pixel / 24;
                var rng = new Rng(5, 3, pixel);
                var jitter = rng;
                float jx = jitter.RandomFloat(), jy = jitter.RandomFloat();
                Ray expected = view.Generate(pinhole.Filter.Position(px, 24, jx), pinhole.Filter.Position(py, 16, jy));
                Ray ray = closed.Generate(px, py, ref rng);
                Assert.Equal((expected.O, expected.D, expected.t), (ray.O, ray.D, ray.t));
                Assert.Equal(jitter.NextUInt(), rng.NextUInt());
            }
        }
        Scene scene = SceneLibrary.Load("cornell").Prepare();
        Accumulator before = FrameRenderer.Render(KernelRegistry.Create("pathtracer", scene), scene.Camera, 32, 24, 4, seed: 3);
        Accumulator after = FrameRenderer.Render(KernelRegistry.Create("pathtracer", scene), scene.Camera.WithLens(0, 1.5f), 32, 24, 4, seed: 3);
        Assert.Equal(before.ToImage().Pixels, after.ToImage().Pixels);
    }

    /// <summary>
    /// Each lens ray starts on the lens (within the aperture, in the plane through the camera across the view direction)
    /// and passes through the point where the pinhole's ray through the same image point meets the plane of focus, so a
    /// point on that plane is sharp. With a near clipping plane it starts where it crosses that plane, as in Mitsuba's.
    /// </summary>
    [Theory]
    [InlineData(0f)]
    [InlineData(0.2f)]
    public void A_lens_ray_leaves_the_lens_through_the_pinhole_rays_point_on_the_plane_of_focus(float near)
    {
        Camera lens = new Camera(Pinhole.Position, Pinhole.Target, Pinhole.Up, 40) { NearClip = near, FarClip = 50 }.WithLens(0.3f, 2.5f);
        CameraView view = lens.ForImage(40, 30), pinholeView = Pinhole.ForImage(40, 30);
        Vector3 forward = lens.Forward;
        var rng = new Rng(17UL);
        foreach ((float x, float y) in new[] { (20f, 15f), (0f, 0f), (40f, 30f), (7.25f, 22.5f) })
        {
            Ray pinhole = pinholeView.Generate(x, y);
            Vector3 focus = pinhole.O + pinhole.D * (2.5f / Vector3.Dot(pinhole.D, forward));
            for (int i = 0; i < 50; i++)
            {
                Ray ray = view.Generate(x, y, RTTools.RandomPointOnDisk(ref rng));
                float along = Vector3.Dot(ray.D, forward);
                Assert.Equal(near, Vector3.Dot(ray.O - lens.Position, forward), 4);
                Vector3 onLens = ray.O - ray.D * (near / along);
                Assert.True(Vector3.Distance(onLens, lens.Position) <= 0.3f + 1e-5f, $"lens point {onLens} is outside the aperture");
                Vector3 throughFocus = onLens + ray.D * (2.5f / along);
                Assert.True(Vector3.Distance(focus, throughFocus) < 1e-4f, $"the ray misses the focus point {focus} by {Vector3.Distance(focus, throughFocus)}");
                Assert.Equal(50f, Vector3.Dot(ray.O + ray.t * ray.D - lens.Position, forward), 2);
                Assert.Equal(1f, ray.D.Length(), 5);
            }
        }
    }

    private const int Rings = 10, Sectors = 16, LensSamples = 160_000;

    /// <summary>
    /// The camera's lens points are uniform on the aperture's disk: 160,000 camera rays' origins, in units of the radius, binned
    /// in 10 rings of equal area (edges at sqrt(k / 10)) times 16 sectors, 1,000 expected in each of the 160 cells; a point
    /// beyond the rim counts in the outer ring (and none may be there). Pearson's statistic must stay below the chi-square
    /// quantile at 1 - 1e-4 with 159 degrees of freedom (234): a correct lens fails one seed in 10,000, while a lens twice
    /// too large (three quarters of the points beyond the rim) or a radius uniform in r instead of sqrt(u) (the centre's ring
    /// holding 32% of the points, not 10%) gives statistics in the tens of thousands.
    /// </summary>
    [Fact]
    public void The_lens_samples_are_uniform_on_the_aperture()
    {
        const float radius = 0.3f;
        Camera lens = Pinhole.WithLens(radius, 2.5f);
        CameraView view = lens.ForImage(40, 30);
        Vector3 right = lens.Right, up = Vector3.Cross(right, lens.Forward);
        var counts = new int[Rings, Sectors];
        int beyondRim = 0;
        for (uint i = 0; i < LensSamples; i++)
        {
            var rng = new Rng(29, i, i % 1200);
            Ray ray = view.Generate((int)(i % 40), (int)(i / 40 % 30), ref rng);
            // Without a near clipping plane the ray starts on the lens itself.
            float u = Vector3.Dot(ray.O - lens.Position, right) / radius, v = Vector3.Dot(ray.O - lens.Position, up) / radius;
            float r2 = u * u + v * v;
            if (r2 > 1 + 1e-5f) beyondRim++;
            int ring = Math.Min(Rings - 1, (int)(r2 * Rings));
            double angle = Math.Atan2(v, u) + Math.PI;
            counts[ring, Math.Min(Sectors - 1, (int)(angle / (2 * Math.PI) * Sectors))]++;
        }
        double expected = (double)LensSamples / (Rings * Sectors), statistic = 0;
        foreach (int count in counts) statistic += (count - expected) * (count - expected) / expected;
        double threshold = ChiSquared.InvCDF(Rings * Sectors - 1, 1 - 1e-4);
        output.WriteLine($"chi-square {statistic:F1} over {Rings * Sectors} cells (threshold {threshold:F1} at p = 1e-4); {beyondRim} points beyond the rim");
        Assert.Equal(0, beyondRim);
        Assert.True(statistic < threshold, $"chi-square {statistic:F1} exceeds {threshold:F1}: the lens points are not uniform on the disk");
    }

    /// <summary>The camera's lens and focus are checked as they are set, with messages that say what is wrong.</summary>
    [Fact]
    public void A_negative_or_infinite_aperture_and_a_focus_distance_not_above_zero_are_refused()
    {
        Assert.Contains("aperture radius -1", Assert.Throws<ArgumentException>(() => Pinhole.WithLens(-1, 2)).Message);
        Assert.Contains("aperture radius", Assert.Throws<ArgumentException>(() => Pinhole.WithLens(float.PositiveInfinity, 2)).Message);
        Assert.Contains("aperture radius NaN", Assert.Throws<ArgumentException>(() => Pinhole.WithLens(float.NaN, 2)).Message);
        Assert.Contains("focus distance 0 must be", Assert.Throws<ArgumentException>(() => Pinhole.WithLens(0.1f, 0)).Message);
        Assert.Contains("focus distance -3", Assert.Throws<ArgumentException>(() => Pinhole.WithLens(0.1f, -3)).Message);
        Assert.Contains("focus distance", Assert.Throws<ArgumentException>(() => new Camera(Vector3.Zero, -Vector3.UnitZ, Vector3.UnitY, 40) { FocusDistance = float.NaN }).Message);
        // Unless set: a pinhole, focused on the target; the window's moves and turns keep both.
        Assert.Equal((0f, (Pinhole.Target - Pinhole.Position).Length()), (Pinhole.ApertureRadius, Pinhole.FocusDistance));
        Camera moved = Pinhole.WithLens(0.2f, 3).Moved(new Vector3(1, 0, 0)).Turned(5, 5);
        Assert.Equal((0.2f, 3f), (moved.ApertureRadius, moved.FocusDistance));
    }
}
