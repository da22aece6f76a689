namespace PathTracing;

/// <summary>
/// How a pixel weighs the image around it (Mitsuba's <c>rfilter</c>): a box (each pixel is the mean over its own
/// square, the slides' jittered sample), or a Gaussian or a tent reaching into the neighbouring pixels, which
/// blurs edges a little and steps less.
/// </summary>
/// <remarks>
/// Mitsuba samples each pixel uniformly and adds every sample to each pixel within the filter's radius,
/// weighted by the filter, separately along x and y; a pixel is the weighted sum over the weights' sum. Here a
/// pixel's sample is instead placed at random with a density proportional to the filter around the pixel's
/// centre (filter importance sampling), so each sample has weight 1 and a pixel stays the plain mean of its
/// own samples, which the accumulator and its variance need. Both converge to the filter-weighted mean of the
/// image around the pixel. Near the image's edges Mitsuba has no samples outside the film (its default,
/// <c>sample_border</c> false), so the filter is cut off there and weighs what is left: so is the density here.
/// Only filters without negative lobes can be sampled so (box, tent, Gaussian).
/// </remarks>
public sealed class PixelFilter
{
    /// <summary>Bins of the tabulated filter: its density is constant across each.</summary>
    private const int Bins = 1024;

    // cumulative[k] is the tabulated filter's integral from -Radius to the start of bin k (cumulative[Bins] is the whole).
    private readonly double[] cumulative = [];
    private readonly double binWidth;

    private PixelFilter(string name, float radius, Func<double, double>? weight, bool sampleBorder = false)
    {
        Name = name;
        Radius = radius;
        SampleBorder = sampleBorder;
        if (weight is null) return;
        binWidth = 2.0 * radius / Bins;
        cumulative = new double[Bins + 1];
        for (int k = 0; k < Bins; k++)
            cumulative[k + 1] = cumulative[k] + Math.Max(0, weight(-radius + (k + 0.5) * binWidth)) * binWidth;
    }

    /// <summary>Each pixel the mean of its own square: a uniform point of the pixel (the slides' jitter).</summary>
    public static PixelFilter Box { get; } = new("box", 0.5f, null);

    /// <summary>
    /// Mitsuba's <c>gaussian</c>, its films' default: exp(-x² / (2 stddev²)) cut off at 4 stddev, less its
    /// value there so that it falls to 0.
    /// </summary>
    public static PixelFilter Gaussian(float stddev = 0.5f, bool sampleBorder = false)
    {
        if (!(stddev > 0) || !float.IsFinite(stddev) || stddev > 64)
            throw new ArgumentException($"Gaussian pixel filter: standard deviation {stddev} must be positive and at most 64 pixels");
        double radius = 4.0 * stddev, bias = Math.Exp(-0.5 * radius * radius / (stddev * (double)stddev));
        return new PixelFilter($"gaussian (stddev {stddev:0.###})", (float)radius,
            x => Math.Exp(-0.5 * x * x / (stddev * (double)stddev)) - bias, sampleBorder);
    }

    /// <summary>Mitsuba's <c>tent</c>: 1 - |x| / radius.</summary>
    public static PixelFilter Tent(float radius = 1f, bool sampleBorder = false)
    {
        if (!(radius > 0) || !float.IsFinite(radius) || radius > 256)
            throw new ArgumentException($"tent pixel filter: radius {radius} must be positive and at most 256 pixels");
        return new PixelFilter($"tent (radius {radius:0.###})", radius, x => 1 - Math.Abs(x) / radius, sampleBorder);
    }

    /// <summary>The filter's name and parameter, for messages.</summary>
    public string Name { get; }

    /// <summary>How far from a pixel's centre, in pixels, the filter reaches.</summary>
    public float Radius { get; }

    /// <summary>
    /// True when the filter is not cut off at the image's edges: samples may fall outside the image (Mitsuba's
    /// film option <c>sample_border</c>). False, the default, keeps them inside.
    /// </summary>
    public bool SampleBorder { get; }

    /// <summary>True for the box: a pixel's sample falls in the pixel itself.</summary>
    public bool IsBox => cumulative.Length == 0;

    /// <summary>
    /// Where along one image axis a sample of pixel <paramref name="pixel"/> (of <paramref name="size"/> along
    /// that axis) falls, in pixels from the image's edge, given a uniform <paramref name="u"/> in [0, 1).
    /// For the box exactly <c>pixel + u</c>; otherwise distributed as the filter around the pixel's centre, cut
    /// off at the image's edges unless <see cref="SampleBorder"/>.
    /// </summary>
    public float Position(int pixel, int size, float u)
    {
        if (IsBox) return pixel + u;
        double centre = pixel + 0.5;
        double low = SampleBorder ? -Radius : Math.Max(-Radius, -centre), high = SampleBorder ? Radius : Math.Min(Radius, size - centre);
        double from = Integral(low), to = Integral(high);
        double target = from + u * (to - from);
        // The last bin starting at or below the target whose mass is not zero.
        int lo = 0, hi = Bins - 1;
        while (lo < hi)
        {
            int mid = (lo + hi + 1) >> 1;
            if (cumulative[mid] <= target) lo = mid;
            else hi = mid - 1;
        }
        while (lo > 0 && cumulative[lo + 1] == cumulative[lo]) lo--;
        double mass = cumulative[lo + 1] - cumulative[lo];
        double x = -Radius + (lo + (mass > 0 ? Math.Clamp((target - cumulative[lo]) / mass, 0, 1) : 0.5)) * binWidth;
        float position = (float)(centre + Math.Clamp(x, low, high));
        // Inside the film, [0, size), as Mitsuba's samples are (also after rounding to a float).
        return SampleBorder ? position : Math.Clamp(position, 0f, MathF.BitDecrement(size));
    }

    /// <summary>The tabulated filter's integral from -Radius to <paramref name="x"/>.</summary>
    private double Integral(double x)
    {
        double t = Math.Clamp((x + Radius) / binWidth, 0, Bins);
        int k = Math.Min((int)t, Bins - 1);
        return cumulative[k] + (t - k) * (cumulative[k + 1] - cumulative[k]);
    }

    public override string ToString() => Name;
}
