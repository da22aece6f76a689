using System.Numerics;
using Xunit;
using PathTracing.Rendering;

namespace PathTracing.Tests.Window;

/// <summary>The split screen's per-half energy (Accumulator.MeanRadiance over a column range).</summary>
[Trait("Category", "Window")]
public sealed class AccumulatorColumnEnergyTests
{
    [Fact]
    public void Column_energy_is_the_mean_luminance_of_those_columns()
    {
        var accumulator = new Accumulator(4, 2);
        for (int y = 0; y < 2; y++)
            for (int x = 0; x < 4; x++)
                accumulator.Add(y * 4 + x, new Vector3(x < 2 ? 1 : 3));
        accumulator.CompleteFrame(1);
        Assert.Equal(1, accumulator.MeanRadiance(0, 2), 6);
        Assert.Equal(3, accumulator.MeanRadiance(2, 4), 6);
        Assert.Equal(accumulator.MeanRadiance(), accumulator.MeanRadiance(0, 4), 9);
        Assert.Equal(0, accumulator.MeanRadiance(3, 3));
    }
}
