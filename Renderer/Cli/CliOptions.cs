using System.CommandLine;
using System.CommandLine.Parsing;
using System.Globalization;

namespace PathTracing.Rendering.Cli;

/// <summary>
/// The options the commands share, made fresh for each command. Every parser names the option and the
/// value it could not use, so a mistake is found without reading the help.
/// </summary>
internal static class CliOptions
{
    public static Option<string?> Scene(string? defaultScene = null) => new("--scene", "-s")
    {
        Description = "a built-in scene (see 'list') or a scene file" + (defaultScene is null ? "" : $" [default: {defaultScene}]"),
        HelpName = "name|file",
    };

    public static Option<string?> Kernel() => new("--kernel", "-k")
    {
        Description = "the kernel to render with (see 'list') [default: the scene's, else pathtracer]",
        HelpName = "name",
    };

    public static Option<ImageSize?> Size() => new("--size")
    {
        Description = "image size in pixels [default: the scene's]",
        HelpName = "WxH",
        CustomParser = result => Parse<ImageSize?>(result, "--size", text =>
            ImageSize.TryParse(text, out ImageSize size, out string problem) ? (size, null) : (null, problem)),
    };

    public static Option<uint> Seed() => new("--seed")
    {
        Description = "the seed of every random stream; the same seed gives the same image",
        DefaultValueFactory = _ => 1u,
        CustomParser = result => Parse<uint>(result, "--seed", text =>
            uint.TryParse(text, NumberStyles.None, CultureInfo.InvariantCulture, out uint seed)
                ? (seed, null) : (0u, $"'{text}' is not a whole number from 0 to {uint.MaxValue}")),
    };

    public static Option<int?> Threads() => new("--threads", "-t")
    {
        Description = $"threads to render with [default: all {Environment.ProcessorCount} cores]; the image does not depend on it",
        HelpName = "N",
        CustomParser = result => Parse<int?>(result, "--threads", text => PositiveInteger(text, 1024)),
    };

    public static Option<int?> PositiveCount(string name, string description, int max = 1 << 24) => new(name)
    {
        Description = description,
        HelpName = "N",
        CustomParser = result => Parse<int?>(result, name, text => PositiveInteger(text, max)),
    };

    public static Option<TimeSpan?> Duration(string name, string description) => new(name)
    {
        Description = description,
        HelpName = "duration",
        CustomParser = result => Parse<TimeSpan?>(result, name, text =>
            DurationText.TryParse(text, out TimeSpan duration, out string problem) ? (duration, null) : (null, problem)),
    };

    /// <summary><c>--shutter OPEN,CLOSE</c>, or one time for a shutter closed at that instant (the still picture then).</summary>
    public static Option<Shutter?> Shutter() => new("--shutter")
    {
        Description = "when the shutter is open, OPEN,CLOSE (0,1), or one instant T (a still picture) [default: the scene's]; what moves is blurred",
        HelpName = "OPEN,CLOSE",
        CustomParser = result => Parse<Shutter?>(result, "--shutter", ParseShutter),
    };

    private static (Shutter?, string?) ParseShutter(string text)
    {
        string[] parts = text.Split(',');
        var times = new float[parts.Length];
        for (int i = 0; i < parts.Length; i++)
            if (parts.Length > 2 || !float.TryParse(parts[i], NumberStyles.Float, CultureInfo.InvariantCulture, out times[i]) || !float.IsFinite(times[i]))
                return (null, $"'{text}' is not a time T or two times OPEN,CLOSE (0,1)");
        if (times.Length == 2 && !(times[1] >= times[0])) return (null, $"'{text}': the shutter closes at {parts[1]}, before it opens at {parts[0]}");
        return (times.Length == 1 ? PathTracing.Shutter.Instant(times[0]) : new PathTracing.Shutter(times[0], times[1]), null);
    }

    /// <summary>A distance in scene units: finite, and above 0, or with <paramref name="zeroAllowed"/> 0 or more.</summary>
    public static Option<float?> Distance(string name, string description, bool zeroAllowed) => new(name)
    {
        Description = description,
        HelpName = "distance",
        CustomParser = result => Parse<float?>(result, name, text =>
            float.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out float value) && float.IsFinite(value)
                && (value > 0 || (zeroAllowed && value == 0))
                ? (value, null) : (null, $"'{text}' is not a {(zeroAllowed ? "distance of 0 or more" : "positive distance")}")),
    };

    private static (int?, string?) PositiveInteger(string text, int max) =>
        int.TryParse(text, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out int value) && value >= 1 && value <= max
            ? (value, null)
            : (null, $"'{text}' is not a whole number from 1 to {max}");

    /// <summary>Runs <paramref name="parse"/> on the option's one token and turns its problem into a parse error naming the option.</summary>
    public static T? Parse<T>(ArgumentResult result, string name, Func<string, (T? Value, string? Problem)> parse)
    {
        if (result.Tokens.Count != 1)
        {
            result.AddError($"{name} needs one value");
            return default;
        }
        var (value, problem) = parse(result.Tokens[0].Value);
        if (problem is not null)
        {
            result.AddError($"{name}: {problem}");
            return default;
        }
        return value;
    }
}
