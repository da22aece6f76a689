using System.Numerics;
using PathTracing.Rendering;

namespace PathTracing.Tests.Rendering;

public class AccumulatorTests
{
    [Fact]
    public void Average_and_variance_of_the_mean_follow_the_samples()
    {
        var a = new Accumulator(2, 1);
        float[] samples = [1, 2, 3, 4, 10];
        foreach (float s in samples)
        {
            a.Add(0, new Vector3(s, 2 * s, 0));
            a.Add(1, Vector3.One);
            a.CompleteFrame(1);
        }
        Assert.Equal(5, a.SamplesPerPixel);
        Assert.Equal(4f, a.Average(0, 0).X, 6);
        Assert.Equal(8f, a.Average(0, 0).Y, 6);
        // Sample variance of {1,2,3,4,10} is 12.5; over n = 5 that is 2.5.
        Assert.Equal(2.5f, a.VarianceOfMean(0, 0).X, 5);
        Assert.Equal(10f, a.VarianceOfMean(0, 0).Y, 4);
        Assert.Equal(0f, a.VarianceOfMean(1, 0).X);
        Assert.Equal(Vector3.One, a.Average(1, 0));
    }

    [Fact]
    public void Reset_starts_a_new_average()
    {
        var a = new Accumulator(1, 1);
        a.Add(0, new Vector3(5));
        a.CompleteFrame(1);
        a.Reset();
        Assert.Equal(0, a.SamplesPerPixel);
        Assert.Equal(Vector3.Zero, a.Average(0, 0));
        a.Add(0, new Vector3(1));
        a.CompleteFrame(1);
        Assert.Equal(Vector3.One, a.Average(0, 0));
    }

    [Fact]
    public void The_average_stays_exact_after_100000_frames()
    {
        // 0.1 and 0.3 alternate: a float running sum would have drifted by about 1e-3 relative after 1e5 frames.
        var a = new Accumulator(1, 1);
        for (int frame = 0; frame < 100_000; frame++)
        {
            a.Add(0, new Vector3(frame % 2 == 0 ? 0.1f : 0.3f, 1e-3f, 1000f));
            a.CompleteFrame(1);
        }
        Vector3 mean = a.Average(0, 0);
        Assert.True(Math.Abs(mean.X - 0.2) < 1e-6, $"mean {mean.X}");
        Assert.True(Math.Abs(mean.Y - 1e-3) < 1e-9, $"mean {mean.Y}");
        Assert.Equal(1000f, mean.Z);
        // Standard error of the mean of alternating 0.1 and 0.3: sqrt(0.01 / 1e5).
        Assert.True(Math.Abs(Math.Sqrt(a.VarianceOfMean(0, 0).X) - Math.Sqrt(0.01 / 1e5)) < 1e-7);
    }

    [Fact]
    public void Invalid_samples_are_counted_not_averaged()
    {
        var a = new Accumulator(1, 1);
        a.Add(0, new Vector3(float.NaN, 0, 0));
        a.Add(0, new Vector3(float.PositiveInfinity));
        a.Add(0, new Vector3(0, float.NegativeInfinity, 0));
        a.Add(0, new Vector3(0, 0, float.NaN));
        a.CompleteFrame(4);
        Assert.Equal(4, a.InvalidSamples);
        Assert.Equal(Vector3.Zero, a.Average(0, 0));
        // Large, tiny and negative values are finite: averaged, not counted.
        var b = new Accumulator(1, 1);
        b.Add(0, new Vector3(3e38f, float.Epsilon, -2f));
        b.CompleteFrame(1);
        Assert.Equal(0, b.InvalidSamples);
        Assert.Equal(new Vector3(3e38f, float.Epsilon, -2f), b.Average(0, 0));
    }

    [Fact]
    public void Mean_radiance_is_the_mean_luminance()
    {
        var a = new Accumulator(2, 1);
        a.Add(0, new Vector3(1, 1, 1));
        a.Add(1, new Vector3(0, 0, 0));
        a.CompleteFrame(1);
        Assert.Equal(0.5, a.MeanRadiance(), 6);
    }
}
