using System.Globalization;

namespace PathTracing.Rendering.Cli;

/// <summary>Durations as the command line writes them: <c>100ms</c>, <c>0.5s</c>, <c>2s</c>, <c>1m</c>; a bare number is seconds.</summary>
public static class DurationText
{
    private static readonly (string Suffix, double Seconds)[] Units = [("ms", 0.001), ("s", 1), ("m", 60), ("min", 60), ("h", 3600)];

    /// <summary>Reads a positive duration; on failure says why in <paramref name="problem"/>.</summary>
    public static bool TryParse(string? text, out TimeSpan duration, out string problem)
    {
        duration = default;
        string trimmed = (text ?? "").Trim().ToLowerInvariant();
        double unit = 1;
        string number = trimmed;
        // Longest suffix first, so "ms" and "min" are not read as "s" and "m".
        foreach (var (suffix, seconds) in Units.OrderByDescending(u => u.Suffix.Length))
        {
            if (trimmed.EndsWith(suffix, StringComparison.Ordinal))
            {
                unit = seconds;
                number = trimmed[..^suffix.Length];
                break;
            }
        }
        if (!double.TryParse(number, NumberStyles.AllowLeadingSign | NumberStyles.AllowDecimalPoint, CultureInfo.InvariantCulture, out double value) || !double.IsFinite(value))
        {
            problem = $"'{text}' is not a duration; write for example 100ms, 0.5s, 2s or 1m";
            return false;
        }
        double total = value * unit;
        if (total <= 0 || total > TimeSpan.FromDays(1).TotalSeconds)
        {
            problem = $"'{text}': the duration must be more than 0 and at most a day";
            return false;
        }
        duration = TimeSpan.FromSeconds(total);
        problem = "";
        return true;
    }
}
