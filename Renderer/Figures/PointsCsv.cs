using System.Globalization;
using System.Text;

namespace PathTracing.Rendering.Figures;

/// <summary>
/// Every point of the figures as CSV, for a lecturer who plots them another way: one row per kernel and point (the
/// budgets, and the powers of two samples per pixel between them, with an empty budget), then Mitsuba's own runs where the
/// scene has them. Numbers in invariant culture, full precision; a value that does not apply is empty.
/// </summary>
internal static class PointsCsv
{
    public const string Header = "kernel,budget,spp,seconds,rel_rmse,block_rel_rmse,energy,reference";

    public static string Write(IReadOnlyList<KernelSeries> series, MitsubaTimings? mitsuba)
    {
        var csv = new StringBuilder();
        csv.Append(Header).Append('\n');
        foreach (KernelSeries kernel in series)
            foreach (FigurePoint point in kernel.Points)
                Row(csv, point.Kernel, point.Budget?.ToString() ?? "", point.SamplesPerPixel.ToString(CultureInfo.InvariantCulture),
                    Number(point.Seconds), Number(point.RelativeRmse), Number(point.BlockRelativeRmse), Number(point.Energy),
                    kernel.Reference?.Description ?? "none");
        if (mitsuba is not null)
            foreach ((double seconds, double error) in mitsuba.Points)
                Row(csv, "mitsuba3.path", Number(seconds) + "s", "", Number(seconds), "", Number(error), "", mitsuba.Source);
        return csv.ToString();
    }

    private static void Row(StringBuilder csv, params string[] fields) =>
        csv.AppendJoin(',', fields.Select(Quote)).Append('\n');

    private static string Number(double? value) => value is double v && double.IsFinite(v) ? v.ToString("R", CultureInfo.InvariantCulture) : "";

    private static string Quote(string field) =>
        field.IndexOfAny([',', '"', '\n']) < 0 ? field : "\"" + field.Replace("\"", "\"\"", StringComparison.Ordinal) + "\"";
}
