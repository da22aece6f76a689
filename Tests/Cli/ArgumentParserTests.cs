using Xunit;
using PathTracing.Rendering.Cli;

namespace PathTracing.Tests.Cli;

public sealed class ArgumentParserTests
{
    [Theory]
    [InlineData("200x200", 200, 200)]
    [InlineData("640x360", 640, 360)]
    [InlineData("1X2", 1, 2)]
    [InlineData(" 32x16 ", 32, 16)]
    public void Size_reads_width_x_height(string text, int width, int height)
    {
        Assert.True(ImageSize.TryParse(text, out ImageSize size, out string problem), problem);
        Assert.Equal(new ImageSize(width, height), size);
    }

    [Theory]
    [InlineData("0x5")]
    [InlineData("5x0")]
    [InlineData("abc")]
    [InlineData("200")]
    [InlineData("200x")]
    [InlineData("x200")]
    [InlineData("-5x5")]
    [InlineData("2.5x4")]
    [InlineData("1x2x3")]
    [InlineData("99999x10")]
    [InlineData("")]
    public void Size_rejects_and_quotes_what_is_not_a_positive_size(string text)
    {
        Assert.False(ImageSize.TryParse(text, out _, out string problem));
        Assert.Contains($"'{text}'", problem);
    }

    [Theory]
    [InlineData("100ms", 0.1)]
    [InlineData("0.5s", 0.5)]
    [InlineData("2s", 2)]
    [InlineData("1m", 60)]
    [InlineData("2min", 120)]
    [InlineData("1h", 3600)]
    [InlineData("5", 5)]
    [InlineData("1.5S", 1.5)]
    public void Duration_reads_milliseconds_seconds_and_minutes(string text, double seconds)
    {
        Assert.True(DurationText.TryParse(text, out TimeSpan duration, out string problem), problem);
        Assert.Equal(seconds, duration.TotalSeconds, 9);
    }

    [Theory]
    [InlineData("abc")]
    [InlineData("0s")]
    [InlineData("-1s")]
    [InlineData("ms")]
    [InlineData("2 weeks")]
    [InlineData("1e400s")]
    [InlineData("")]
    public void Duration_rejects_and_quotes_what_is_not_a_positive_time(string text)
    {
        Assert.False(DurationText.TryParse(text, out _, out string problem));
        Assert.Contains($"'{text}'", problem);
    }
}
