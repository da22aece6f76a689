using System.Globalization;
using ScottPlot;

namespace PathTracing.Rendering.Figures;

/// <summary>
/// Slide 27 as two plots (ScottPlot 5, log-log): the relative RMSE of each kernel against rendering time, and against
/// samples per pixel, one line per kernel, with a line of slope -1/2 to compare them with: an unbiased kernel's error falls
/// as 1/sqrt(N), so its line runs parallel to it, offset by its variance. Each caption says what the error is measured
/// against. Both are drawn with the embedded font (<see cref="FigureFont"/>).
/// </summary>
internal static class ErrorPlots
{
    public const int Width = 900, Height = 600;

    /// <summary>The relative RMSE against rendering time; with <paramref name="mitsuba"/>, its blockRelRMSE beside <c>pathtracer.nee</c>'s.</summary>
    public static Plot AgainstTime(string title, IReadOnlyList<KernelSeries> series, MitsubaTimings? mitsuba, IReadOnlyList<string> caption)
    {
        Plot plot = NewPlot(title, "rendering time (s), after a warm-up", caption);
        var all = new List<(double X, double Y)>();
        for (int k = 0; k < series.Count; k++)
        {
            var line = series[k].Points.Where(p => p.RelativeRmse > 0 && p.Seconds > 0).Select(p => (p.Seconds, p.RelativeRmse!.Value)).ToArray();
            Add(plot, line, series[k].Kernel, Colour(k));
            all.AddRange(line);
        }
        if (mitsuba is not null && series.FirstOrDefault(s => s.Kernel == "pathtracer.nee") is { } nee)
        {
            int k = series.ToList().IndexOf(nee);
            var blocks = nee.Points.Where(p => p.BlockRelativeRmse > 0 && p.Seconds > 0).Select(p => (p.Seconds, p.BlockRelativeRmse!.Value)).ToArray();
            Add(plot, blocks, "pathtracer.nee, blockRelRMSE (of 8x8 block means)", Colour(k).WithOpacity(0.55), MarkerShape.OpenCircle);
            Add(plot, mitsuba.Points.ToArray(), $"{mitsuba.Label}, blockRelRMSE as given (its own runs)", Colors.Black, MarkerShape.FilledSquare);
            all.AddRange(blocks);
            all.AddRange(mitsuba.Points);
        }
        Finish(plot, all, "1/sqrt(t)");
        return plot;
    }

    /// <summary>The relative RMSE against samples per pixel.</summary>
    public static Plot AgainstSamples(string title, IReadOnlyList<KernelSeries> series, IReadOnlyList<string> caption)
    {
        Plot plot = NewPlot(title, "samples per pixel", caption);
        var all = new List<(double X, double Y)>();
        for (int k = 0; k < series.Count; k++)
        {
            var line = series[k].Points.Where(p => p.RelativeRmse > 0).Select(p => ((double)p.SamplesPerPixel, p.RelativeRmse!.Value))
                .DistinctBy(p => p.Item1).ToArray();
            Add(plot, line, series[k].Kernel, Colour(k));
            all.AddRange(line);
        }
        Finish(plot, all, "1/sqrt(N)");
        return plot;
    }

    /// <summary>A kernel's colour, the same in both plots.</summary>
    public static Color Colour(int index) => new ScottPlot.Palettes.Category10().GetColor(index);

    private static Plot NewPlot(string title, string xLabel, IReadOnlyList<string> caption)
    {
        string font = FigureFont.Use();
        var plot = new Plot();
        plot.Font.Set(font);
        plot.Title(title, 16);
        plot.XLabel(string.Join('\n', new[] { xLabel }.Concat(caption)), 13);
        plot.YLabel("relative RMSE against the reference", 14);
        plot.Legend.FontName = font;
        plot.Grid.MajorLineColor = Colors.Black.WithOpacity(0.12);
        plot.Grid.MinorLineColor = Colors.Black.WithOpacity(0.05);
        return plot;
    }

    /// <summary>A line with markers; always solid, since SkiaSharp's SVG output draws no dashes (it drops them, with a message on stderr).</summary>
    private static void Add(Plot plot, (double X, double Y)[] points, string label, Color colour, MarkerShape marker = MarkerShape.FilledCircle)
    {
        if (points.Length == 0) return;
        var scatter = plot.Add.Scatter(points.Select(p => Math.Log10(p.X)).ToArray(), points.Select(p => Math.Log10(p.Y)).ToArray());
        scatter.LegendText = label;
        scatter.Color = colour;
        scatter.LineWidth = 2;
        scatter.MarkerShape = marker;
        scatter.MarkerSize = 6;
    }

    /// <summary>The slope -1/2 line through the points' middle (in log-log), the log axes' ticks, and the legend.</summary>
    private static void Finish(Plot plot, List<(double X, double Y)> points, string slopeLabel)
    {
        if (points.Count == 0)
        {
            plot.Add.Annotation("no kernel here has a reference to measure its error against");
            return;
        }
        double minX = points.Min(p => Math.Log10(p.X)), maxX = points.Max(p => Math.Log10(p.X));
        double minY = points.Min(p => Math.Log10(p.Y)), maxY = points.Max(p => Math.Log10(p.Y));
        if (maxX > minX)
        {
            // log y = c - x / 2 through the points' centre of gravity: a guide at the height of the lines.
            double c = points.Average(p => Math.Log10(p.Y) + 0.5 * Math.Log10(p.X));
            var slope = plot.Add.Line(minX, c - 0.5 * minX, maxX, c - 0.5 * maxX);
            slope.LegendText = $"slope -1/2: {slopeLabel}";
            slope.Color = Colors.Gray.WithOpacity(0.8);
            slope.LineWidth = 1;
        }
        double padX = Math.Max(0.05, 0.04 * (maxX - minX)), padY = Math.Max(0.05, 0.06 * (maxY - minY));
        plot.Axes.SetLimits(minX - padX, maxX + padX, minY - padY, maxY + padY);
        plot.Axes.Bottom.TickGenerator = LogTicks(minX - padX, maxX + padX);
        plot.Axes.Left.TickGenerator = LogTicks(minY - padY, maxY + padY);
        plot.ShowLegend(Alignment.UpperRight);
    }

    /// <summary>Ticks for a log10 axis from <paramref name="min"/> to <paramref name="max"/>: labelled at 1, 2 and 5 times a power of ten (at powers of ten alone over more than three decades), the other digits unlabelled.</summary>
    private static ScottPlot.TickGenerators.NumericManual LogTicks(double min, double max)
    {
        var ticks = new ScottPlot.TickGenerators.NumericManual();
        bool wide = max - min > 3;
        for (int decade = (int)Math.Floor(min); decade <= (int)Math.Ceiling(max); decade++)
            for (int digit = 1; digit <= 9; digit++)
            {
                double value = digit * Math.Pow(10, decade), position = Math.Log10(value);
                if (position < min || position > max) continue;
                if (digit == 1 || (!wide && digit is 2 or 5)) ticks.AddMajor(position, value.ToString(value >= 1 ? "0" : "0.#########", CultureInfo.InvariantCulture));
                else ticks.AddMinor(position);
            }
        return ticks;
    }
}
