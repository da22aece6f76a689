using System.Numerics;
using PathTracing.Imaging;
using PathTracing.Rendering;
using PathTracing.Rendering.Figures;

namespace PathTracing.Tests.Rendering;

/// <summary>The figures' two errors, on images small enough to work out by hand: 16x8 pixels, two 8x8 blocks, a reference of 1.</summary>
public sealed class FigureErrorTests
{
    [Fact]
    public void Grain_that_averages_out_within_a_block_counts_for_the_relative_rmse_but_not_for_the_block_one()
    {
        // The left block alternates 1.5 and 0.5 (its mean is 1), the right block is exactly 1.
        Accumulator render = Render((x, y) => x < 8 ? ((x + y) % 2 == 0 ? 1.5f : 0.5f) : 1f);
        Image reference = Constant(1f);
        Assert.Equal(Math.Sqrt(0.5 * 0.25), ErrorMeasures.RelativeRmse(render, reference)!.Value, 6);
        Assert.Equal(0, ErrorMeasures.BlockRelativeRmse(render, reference)!.Value, 6);
    }

    [Fact]
    public void An_offset_of_a_whole_block_counts_for_both()
    {
        // The left block is 1.5 throughout: each error is sqrt((half the values off by 0.5)^2 mean / 1).
        Accumulator render = Render((x, _) => x < 8 ? 1.5f : 1f);
        Image reference = Constant(1f);
        Assert.Equal(Math.Sqrt(0.5 * 0.25), ErrorMeasures.RelativeRmse(render, reference)!.Value, 6);
        Assert.Equal(Math.Sqrt(0.5 * 0.25), ErrorMeasures.BlockRelativeRmse(render, reference)!.Value, 6);
    }

    [Fact]
    public void The_variance_per_sample_is_the_samples_variance_whatever_their_number()
    {
        // Every pixel's samples alternate 0 and 2: variance 1 per sample (the n - 1 estimate: 4/3 for four, 8/7 for eight).
        var four = new Accumulator(16, 8);
        var eight = new Accumulator(16, 8);
        for (int s = 0; s < 8; s++)
        {
            for (int p = 0; p < 16 * 8; p++)
            {
                var value = new Vector3(s % 2 == 0 ? 0 : 2);
                if (s < 4) four.Add(p, value);
                eight.Add(p, value);
            }
            if (s < 4) four.CompleteFrame(1);
            eight.CompleteFrame(1);
        }
        Assert.Equal(4.0 / 3, ErrorMeasures.VariancePerSample(four), 5);
        Assert.Equal(8.0 / 7, ErrorMeasures.VariancePerSample(eight), 5);
    }

    private static Accumulator Render(Func<int, int, float> value)
    {
        var render = new Accumulator(16, 8);
        for (int y = 0; y < 8; y++)
            for (int x = 0; x < 16; x++)
                render.Add(y * 16 + x, new Vector3(value(x, y)));
        render.CompleteFrame(1);
        return render;
    }

    private static Image Constant(float value)
    {
        var image = new Image(16, 8);
        Array.Fill(image.Pixels, value);
        return image;
    }
}
