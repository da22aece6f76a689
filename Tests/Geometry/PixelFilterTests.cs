using System.Numerics;
using MathNet.Numerics.Distributions;
using PathTracing.Kernels;
using PathTracing.Rendering;

namespace PathTracing.Tests.Geometry;

/// <summary>
/// The pixel filters (Mitsuba's <c>rfilter</c>): where a pixel's samples fall, against the filter's own formula
/// integrated numerically here (not the filter's table), and what a render through them shows at a sharp edge.
/// Histograms are compared by Pearson's chi-square at p = 1e-6, as in the sampling tests: a correct filter fails
/// about once in a million seeds, a wrong one (another width, no cut-off at the image's edge) by thousands.
/// </summary>
public class PixelFilterTests
{
    private const int Samples = 200_000, Bins = 40;

    /// <summary>Mitsuba's gaussian: exp(-x² / 2s²) less its value at the radius 4s, where it is cut off.</summary>
    private static double Gaussian(double x, double s) =>
        Math.Abs(x) >= 4 * s ? 0 : Math.Exp(-x * x / (2 * s * s)) - Math.Exp(-8);

    private static double Tent(double x, double r) => Math.Max(0, 1 - Math.Abs(x) / r);

    /// <summary>The integral of <paramref name="f"/> over [a, b] by Simpson's rule on 4,000 intervals.</summary>
    private static double Integral(Func<double, double> f, double a, double b)
    {
        if (b <= a) return 0;
        const int n = 4000;
        double h = (b - a) / n, sum = f(a) + f(b);
        for (int i = 1; i < n; i++) sum += (i % 2 == 1 ? 4 : 2) * f(a + i * h);
        return sum * h / 3;
    }

    /// <summary>
    /// Pearson's statistic of <paramref name="Samples"/> positions of pixel <paramref name="pixel"/> binned over
    /// [from, to), against a density proportional to <paramref name="weight"/> of the distance to the pixel's centre.
    /// </summary>
    private static double ChiSquare(PixelFilter filter, int pixel, int size, double from, double to, Func<double, double> weight, uint seed)
    {
        var rng = new Rng(seed);
        var counts = new int[Bins];
        double width = (to - from) / Bins, centre = pixel + 0.5;
        for (int i = 0; i < Samples; i++)
        {
            float p = filter.Position(pixel, size, rng.RandomFloat());
            Assert.InRange(p, from, to);
            counts[Math.Min(Bins - 1, (int)((p - from) / width))]++;
        }
        double total = Integral(x => weight(x - centre), from, to), statistic = 0;
        for (int b = 0; b < Bins; b++)
        {
            double expected = Samples * Integral(x => weight(x - centre), from + b * width, from + (b + 1) * width) / total;
            if (expected == 0)
            {
                Assert.Equal(0, counts[b]);
                continue;
            }
            statistic += (counts[b] - expected) * (counts[b] - expected) / expected;
        }
        return statistic;
    }

    private static readonly double Threshold = ChiSquared.InvCDF(Bins - 1, 1 - 1e-6);

    [Fact]
    public void The_box_is_the_slides_jitter_to_the_bit()
    {
        var rng = new Rng(3UL);
        for (int i = 0; i < 1000; i++)
        {
            float u = rng.RandomFloat();
            int pixel = rng.NextInt(500);
            Assert.Equal(pixel + u, PixelFilter.Box.Position(pixel, 500, u));
        }
        Assert.True(PixelFilter.Box.IsBox);
        Assert.False(PixelFilter.Gaussian().IsBox);
    }

    [Fact]
    public void A_Gaussian_pixel_spreads_its_samples_as_the_Gaussian_over_four_standard_deviations()
    {
        foreach (float s in new[] { 0.5f, 0.25f, 1.3f })
        {
            PixelFilter filter = PixelFilter.Gaussian(s);
            Assert.Equal(4 * s, filter.Radius, 5);
            double statistic = ChiSquare(filter, 50, 100, 50.5 - 4 * s, 50.5 + 4 * s, x => Gaussian(x, s), seed: 5);
            Assert.True(statistic < Threshold, $"stddev {s}: chi-square {statistic:F1} over {Bins} bins exceeds {Threshold:F1} (p = 1e-6)");
        }
        // The same check fails for a filter 10% too narrow: it can tell the width.
        double narrow = ChiSquare(PixelFilter.Gaussian(0.45f), 50, 100, 48.5, 52.5, x => Gaussian(x, 0.5), seed: 5);
        Assert.True(narrow > 10 * Threshold, $"a stddev of 0.45 passed for 0.5 (chi-square {narrow:F1})");
    }

    [Fact]
    public void A_tent_pixel_spreads_its_samples_as_the_tent()
    {
        foreach (float r in new[] { 1f, 2.5f })
        {
            double statistic = ChiSquare(PixelFilter.Tent(r), 20, 100, 20.5 - r, 20.5 + r, x => Tent(x, r), seed: 6);
            Assert.True(statistic < Threshold, $"radius {r}: chi-square {statistic:F1} exceeds {Threshold:F1}");
        }
    }

    [Fact]
    public void At_the_image_edge_the_filter_is_cut_off_unless_the_border_is_sampled()
    {
        // Pixel 0 of a Gaussian of radius 2: its samples stay in [0, 2.5), distributed as the rest of the Gaussian.
        double cut = ChiSquare(PixelFilter.Gaussian(), 0, 64, 0, 2.5, x => Gaussian(x, 0.5), seed: 7);
        Assert.True(cut < Threshold, $"cut off: chi-square {cut:F1} exceeds {Threshold:F1}");
        double last = ChiSquare(PixelFilter.Gaussian(), 63, 64, 61.5, 64, x => Gaussian(x, 0.5), seed: 8);
        Assert.True(last < Threshold, $"last pixel: chi-square {last:F1} exceeds {Threshold:F1}");
        // With sample_border the whole Gaussian, past the edge.
        double whole = ChiSquare(PixelFilter.Gaussian(sampleBorder: true), 0, 64, -1.5, 2.5, x => Gaussian(x, 0.5), seed: 9);
        Assert.True(whole < Threshold, $"sampled border: chi-square {whole:F1} exceeds {Threshold:F1}");
    }

    [Fact]
    public void Bad_filter_sizes_are_refused()
    {
        Assert.Throws<ArgumentException>(() => PixelFilter.Gaussian(0));
        Assert.Throws<ArgumentException>(() => PixelFilter.Gaussian(float.NaN));
        Assert.Throws<ArgumentException>(() => PixelFilter.Tent(-1));
        Assert.Throws<ArgumentException>(() => PixelFilter.Tent(float.PositiveInfinity));
    }

    /// <summary>
    /// A light filling the view left of image column 1 (or, <paramref name="rows"/>, above image row 1), nothing
    /// beyond: each column (row) of a render is the share of its filter that lies on the light's side of the edge,
    /// which a box gives as a step and a Gaussian or a tent as a ramp, cut off at the image's side (which column or
    /// row 0 feels). Each column's (row's) mean is within 5 of its standard errors of the share computed here (32 of
    /// them; a false alarm about once in 50,000 runs at this fixed seed). A Gaussian 10% too wide, or one not cut off
    /// at the side, misses by more than 5.
    /// </summary>
    [Theory]
    [InlineData("box", false)]
    [InlineData("gaussian", false)]
    [InlineData("tent", false)]
    [InlineData("gaussian", true)]
    public void A_render_through_the_filter_blurs_a_sharp_edge_by_the_filter(string name, bool rows)
    {
        const int Long = 32, Short = 8, Spp = 8192, Edge = 1;
        int W = rows ? Short : Long, H = rows ? Long : Short;
        (PixelFilter filter, Func<double, double> weight) = name switch
        {
            "box" => (PixelFilter.Box, (Func<double, double>)(x => Math.Abs(x) <= 0.5 ? 1 : 0)),
            "gaussian" => (PixelFilter.Gaussian(), x => Gaussian(x, 0.5)),
            _ => (PixelFilter.Tent(1.5f), x => Tent(x, 1.5)),
        };
        const float Distance = 5, Fov = 40;
        var scene = new Scene("edge")
        {
            Camera = new Camera(new Vector3(0, 0, Distance), Vector3.Zero, Vector3.UnitY, Fov) { Filter = filter },
        };
        // The light's edge where image column (row) Edge starts: image x and y run linearly across the plane z = 0.
        double tanX = Math.Tan(Fov / 2 * Math.PI / 180), tanY = tanX * H / W;
        if (rows)
        {
            float edgeY = (float)((H / 2.0 - Edge) / (H / 2.0) * Distance * tanY);
            scene.Add(new Rectangle(new Vector3(-20, edgeY, 0), new Vector3(40, 0, 0), new Vector3(0, 20, 0)), Material.Light(Vector3.One));
        }
        else
        {
            float edgeX = (float)((Edge - W / 2.0) / (W / 2.0) * Distance * tanX);
            scene.Add(new Rectangle(new Vector3(edgeX - 20, -20, 0), new Vector3(20, 0, 0), new Vector3(0, 40, 0)), Material.Light(Vector3.One));
        }
        Accumulator image = FrameRenderer.Render(new PathTracer(scene), scene.Camera, W, H, Spp, seed: 4);
        for (int i = 0; i < Long; i++)
        {
            double centre = i + 0.5, low = Math.Max(-filter.Radius, -centre), high = Math.Min(filter.Radius, Long - centre);
            double share = name == "box" ? (i < Edge ? 1 : 0)
                : Integral(weight, low, Math.Min(high, Edge - centre)) / Integral(weight, low, high);
            double mean = 0;
            for (int j = 0; j < Short; j++) mean += (rows ? image.Average(j, i) : image.Average(i, j)).X / Short;
            double error = Math.Sqrt(Math.Max(share * (1 - share), 1.0 / Spp) / (Spp * Short));
            Assert.True(Math.Abs(mean - share) <= 5 * error, $"{name}: {(rows ? "row" : "column")} {i} is {mean:F4}, expected {share:F4} (standard error {error:F4})");
        }
    }
}
