using System.Globalization;

namespace PathTracing.Rendering.Figures;

/// <summary>
/// Reads Mitsuba 3's measured error against time for a scene (<see cref="MitsubaTimings"/>): the file beside its reference
/// <c>name.path.pfm</c> named <c>name.path.times.csv</c>, with a comment line saying where it comes from, a header
/// <c>seconds,block_rel_rmse</c> and one line a run.
/// </summary>
internal static class MitsubaTimingsFile
{
    /// <summary>The timings beside <paramref name="referenceFile"/>, or null when there are none.</summary>
    public static MitsubaTimings? Beside(string referenceFile)
    {
        string file = Path.ChangeExtension(referenceFile, ".times.csv");
        return File.Exists(file) ? Read(file) : null;
    }

    /// <summary>Reads <paramref name="file"/>; <see cref="InvalidDataException"/> naming the file and line for one it cannot read.</summary>
    public static MitsubaTimings Read(string file)
    {
        string source = "";
        var points = new List<(double, double)>();
        string[] lines = File.ReadAllLines(file);
        for (int i = 0; i < lines.Length; i++)
        {
            string line = lines[i].Trim();
            if (line.Length == 0) continue;
            if (line.StartsWith('#'))
            {
                if (source.Length == 0) source = line.TrimStart('#').Trim();
                continue;
            }
            if (line.StartsWith("seconds", StringComparison.Ordinal)) continue;
            string[] parts = line.Split(',');
            if (parts.Length != 2
                || !double.TryParse(parts[0], NumberStyles.Float, CultureInfo.InvariantCulture, out double seconds) || !(seconds > 0)
                || !double.TryParse(parts[1], NumberStyles.Float, CultureInfo.InvariantCulture, out double error) || !(error > 0))
                throw new InvalidDataException($"{file}:{i + 1}: expected 'seconds,block_rel_rmse' (two positive numbers), found '{line}'");
            points.Add((seconds, error));
        }
        return new MitsubaTimings("Mitsuba 3 path", source, points.OrderBy(p => p.Item1).ToArray());
    }
}
