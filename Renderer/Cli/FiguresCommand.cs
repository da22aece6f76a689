using System.CommandLine;
using System.CommandLine.Parsing;
using System.Globalization;
using PathTracing.Kernels;
using PathTracing.Rendering.Figures;
using PathTracing.Rendering.Window;
using ScottPlot;

namespace PathTracing.Rendering.Cli;

/// <summary>What <c>figures</c> renders: the kernels in order, the budgets (times or sample counts, increasing), and how.</summary>
internal sealed record FiguresRequest(IReadOnlyList<string> Kernels, IReadOnlyList<Budget> Budgets, ImageSize? Size, uint Seed,
    int? Threads, float Exposure, string Out);

/// <summary>
/// <c>figures</c>: slides 23 to 27 made by the framework. Each kernel renders the scene progressively through the budgets
/// (by default the lecture's order, Method 1, Method 2, the path tracer, next event estimation, after 0.1, 0.5, 2 and 30 s),
/// and the command writes the strip of pictures, the error against time and against samples per pixel as plots (PNG and
/// SVG), and every point as CSV (<see cref="FigureFiles"/>; docs/COMMAND-LINE.md, "figures").
/// </summary>
internal static class FiguresCommand
{
    public static readonly string[] DefaultKernels = ["method1", "method2", "pathtracer", "pathtracer.nee"];
    public static readonly double[] DefaultSeconds = [0.1, 0.5, 2, 30];

    public static Command Create(CliContext context)
    {
        Option<string?> scene = CliOptions.Scene("cornell");
        Option<string[]?> kernels = new("--kernels", "-k")
        {
            Arity = ArgumentArity.ExactlyOne,
            Description = $"the kernels, one row each, in order [default: {string.Join(',', DefaultKernels)}]",
            HelpName = "a,b,c",
            CustomParser = result => CliOptions.Parse<string[]?>(result, "--kernels", ParseKernels),
        };
        Option<TimeSpan[]?> times = new("--times")
        {
            Arity = ArgumentArity.ExactlyOne,
            Description = $"time budgets, one column each (100ms, 0.5s, 2) [default: {string.Join(',', DefaultSeconds.Select(s => s.ToString(CultureInfo.InvariantCulture)))}]",
            HelpName = "t1,t2,..",
            CustomParser = result => CliOptions.Parse<TimeSpan[]?>(result, "--times", ParseTimes),
        };
        Option<int[]?> spp = new("--spp")
        {
            Arity = ArgumentArity.ExactlyOne,
            Description = "sample budgets instead of times, one column each (1,4,16,64); the figures are then the same for the same seed",
            HelpName = "n1,n2,..",
            CustomParser = result => CliOptions.Parse<int[]?>(result, "--spp", ParseCounts),
        };
        Option<ImageSize?> size = CliOptions.Size();
        Option<uint> seed = CliOptions.Seed();
        Option<int?> threads = CliOptions.Threads();
        Option<float> exposure = new("--exposure", "-e")
        {
            Description = "multiplies the radiance before the strip's tone mapping",
            DefaultValueFactory = _ => 1f,
            CustomParser = result => CliOptions.Parse<float>(result, "--exposure", text =>
                float.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out float value) && value > 0 && float.IsFinite(value)
                    ? (value, null) : (0f, $"'{text}' is not a positive number")),
        };
        Option<string?> output = new("--out", "-o") { Description = "the folder to write into (made if missing) [default: figures]", HelpName = "folder" };
        var command = new Command("figures", "the lecture's figures: a strip of pictures at time or sample budgets, error plots against time and samples, a CSV")
        {
            scene, kernels, times, spp, size, seed, threads, exposure, output,
        };
        command.Validators.Add(result =>
        {
            if (result.GetResult(times) is not null && result.GetResult(spp) is not null)
                result.AddError("--times and --spp: give one or the other");
        });
        command.SetAction(result => Cli.Guard(context, () =>
        {
            // An option not given reads as an empty list.
            IReadOnlyList<Budget> budgets = result.GetValue(spp) is { Length: > 0 } counts ? counts.Select(Budget.OfSamples).ToArray()
                : (result.GetValue(times) is { Length: > 0 } given ? given : DefaultSeconds.Select(TimeSpan.FromSeconds).ToArray()).Select(Budget.OfTime).ToArray();
            return Execute(context, result.GetValue(scene) ?? "cornell", new FiguresRequest(result.GetValue(kernels) is { Length: > 0 } named ? named : DefaultKernels, budgets,
                result.GetValue(size), result.GetValue(seed), result.GetValue(threads), result.GetValue(exposure), result.GetValue(output) ?? "figures"));
        }));
        return command;
    }

    /// <summary>Renders and writes the figures <paramref name="request"/> asks for on <paramref name="sceneName"/>; returns the exit code.</summary>
    public static int Execute(CliContext context, string sceneName, FiguresRequest request)
    {
        RenderJob job = SceneSetup.Resolve(sceneName, null, request.Size, request.Seed, context.Error);
        string[] kernels = request.Kernels.Select(name => RegisteredName(job.Scene, name)).ToArray();
        var size = new ImageSize(job.Width, job.Height);
        MemoryCheck.Check(size, request.Size, job.SceneArgument);
        string label = SceneSetup.SceneLabel(job.SceneArgument);
        var files = new FigureFiles(request.Out, label);
        using var signals = new SignalScope(context);
        files.CheckWritable();
        UsePlotFont();
        IProgressDisplay display = ProgressDisplay.For(context);
        var settings = new RenderSettings { Seed = job.Seed, MaxThreads = request.Threads ?? -1 };

        MitsubaTimings? mitsuba = MitsubaFor(job, size, kernels);
        var references = new Dictionary<string, FigureReference?>();
        var made = new Dictionary<LightEstimate, FigureReference?>();
        foreach (string kernel in kernels)
        {
            LightEstimate estimate = ReferenceImages.EstimateOf(kernel);
            if (estimate == LightEstimate.Unknown) references[kernel] = null;
            else if (FigureReferences.Mitsuba(job.Scene, kernel, size) is { } converged) references[kernel] = converged;
            else
            {
                if (!made.TryGetValue(estimate, out FigureReference? reference))
                    made[estimate] = reference = FigureReferences.Made(job, files.Folder, estimate, request.Budgets, request.Threads, display, context.Out, signals.Token);
                if (reference is null)
                {
                    context.Error.WriteLine("interrupted while the reference was made: nothing written");
                    return signals.ExitCode(interrupted: true);
                }
                references[kernel] = reference;
            }
        }

        var series = new List<KernelSeries>();
        foreach (string kernel in kernels)
        {
            if (signals.Token.IsCancellationRequested) break;
            KernelSeries row = display.Run($"figures {label} {kernel} {size}", report => SeriesRenderer.Run(kernel, job.Scene, size,
                request.Budgets, settings, references[kernel], request.Exposure, report, signals.Token));
            series.Add(row);
            FigureReport.WriteSeries(context.Out, row);
        }
        bool interrupted = signals.Token.IsCancellationRequested;
        if (interrupted) context.Error.WriteLine($"interrupted: writing the figures of what was rendered ({series.Count} of {kernels.Length} kernels)");
        Write(context, job, size, request, files, series, mitsuba);
        return signals.ExitCode(interrupted);
    }

    /// <summary>
    /// Mitsuba's own error against time, read before anything is rendered, where <c>pathtracer.nee</c> is rendered and
    /// measured against Mitsuba's reference that has such a file beside it (exit 3 for one that cannot be read).
    /// </summary>
    private static MitsubaTimings? MitsubaFor(RenderJob job, ImageSize size, string[] kernels)
    {
        if (!kernels.Contains("pathtracer.nee") || FigureReferences.Mitsuba(job.Scene, "pathtracer.nee", size) is null
            || ReferenceImages.FileFor(job.Scene, "pathtracer.nee") is not string referenceFile) return null;
        try
        {
            return MitsubaTimingsFile.Beside(referenceFile);
        }
        catch (Exception e) when (e is InvalidDataException or IOException or UnauthorizedAccessException)
        {
            throw new CliException(ExitCodes.Scene, e.Message, e);
        }
    }

    private static void Write(CliContext context, RenderJob job, ImageSize size, FiguresRequest request, FigureFiles files, List<KernelSeries> series,
        MitsubaTimings? mitsuba)
    {
        string label = SceneSetup.SceneLabel(job.SceneArgument);
        IReadOnlyList<string> captions = FigureReport.References(series);
        double? ratio = FigureReport.VarianceRatio(series);
        string budgets = string.Join(", ", request.Budgets.Select(Strip.Label));

        var strip = Strip.Compose(string.Create(CultureInfo.InvariantCulture, $"{label} {size}, seed {job.Seed}: {budgets}"), series, request.Budgets, size);
        FigureFiles.Write(files.Strip, stream => Strip.WritePng(stream, strip));
        var timeCaption = captions.Concat(mitsuba is null ? [] : [mitsuba.Source]).ToArray();
        WritePlot(files.TimePng, files.TimeSvg, ErrorPlots.AgainstTime($"{label} {size}: error against rendering time", series, mitsuba, timeCaption));
        var sppCaption = captions.Concat(ratio is double r ? [FigureReport.VarianceLine(r)] : []).ToArray();
        WritePlot(files.SamplesPng, files.SamplesSvg, ErrorPlots.AgainstSamples($"{label} {size}: error against samples per pixel", series, sppCaption));
        FigureFiles.Write(files.Csv, PointsCsv.Write(series, mitsuba));

        foreach (string line in captions) context.Out.WriteLine($"reference: {line}");
        if (ratio is double v) context.Out.WriteLine(FigureReport.VarianceLine(v));
        if (mitsuba is not null && series.FirstOrDefault(s => s.Kernel == "pathtracer.nee") is { } nee)
            foreach ((double seconds, double? block, double? pixel, double theirs) in FigureReport.EqualTime(nee, mitsuba))
                context.Out.WriteLine(string.Create(CultureInfo.InvariantCulture,
                    $"equal time {seconds:0.##} s: pathtracer.nee blockRelRMSE {Text(block)} (relative RMSE {Text(pixel)}), {mitsuba.Label} blockRelRMSE {theirs:0.0000}"));
        foreach (string file in files.All) context.Out.WriteLine($"-> {file}");
    }

    private static string Text(double? value) => value is double v ? v.ToString("0.0000", CultureInfo.InvariantCulture) : "(outside this run's times)";

    private static void WritePlot(string png, string svg, Plot plot)
    {
        byte[] bytes = plot.GetImageBytes(ErrorPlots.Width, ErrorPlots.Height, ImageFormat.Png);
        FigureFiles.Write(png, stream => stream.Write(bytes));
        FigureFiles.Write(svg, plot.GetSvgXml(ErrorPlots.Width, ErrorPlots.Height));
    }

    /// <summary>Loads the plots' font before anything is rendered, so a program that cannot draw them says so at once.</summary>
    private static void UsePlotFont()
    {
        try
        {
            FigureFont.Use();
        }
        catch (InvalidOperationException e)
        {
            throw new CliException(ExitCodes.Unexpected, $"the plots cannot be drawn: {e.Message}", e);
        }
    }

    private static string RegisteredName(Scene scene, string name)
    {
        try
        {
            return RenderJob.KernelFor(scene, name);
        }
        catch (KeyNotFoundException e)
        {
            throw new CliException(ExitCodes.Usage, $"--kernels: {e.Message}", e);
        }
    }

    private static (string[]?, string?) ParseKernels(string text)
    {
        string[] names = text.Split(',', StringSplitOptions.TrimEntries);
        if (names.Any(n => n.Length == 0)) return (null, $"'{text}' has an empty name; write for example method1,method2");
        string? twice = names.GroupBy(n => n, StringComparer.OrdinalIgnoreCase).FirstOrDefault(g => g.Count() > 1)?.Key;
        return twice is null ? (names, null) : (null, $"'{twice}' is named twice");
    }

    private static (TimeSpan[]?, string?) ParseTimes(string text)
    {
        var times = new List<TimeSpan>();
        foreach (string part in text.Split(',', StringSplitOptions.TrimEntries))
        {
            if (!DurationText.TryParse(part, out TimeSpan time, out string problem)) return (null, problem);
            times.Add(time);
        }
        return Increasing(times, text);
    }

    private static (int[]?, string?) ParseCounts(string text)
    {
        var counts = new List<int>();
        foreach (string part in text.Split(',', StringSplitOptions.TrimEntries))
        {
            if (!int.TryParse(part, NumberStyles.None, CultureInfo.InvariantCulture, out int count) || count < 1 || count > 1 << 20)
                return (null, $"'{part}' is not a whole number from 1 to {1 << 20}");
            counts.Add(count);
        }
        return Increasing(counts, text);
    }

    private static (T[]?, string?) Increasing<T>(List<T> values, string text) where T : IComparable<T>
    {
        for (int i = 1; i < values.Count; i++)
            if (values[i].CompareTo(values[i - 1]) <= 0) return (null, $"'{text}': give the budgets in increasing order, each once");
        return (values.ToArray(), null);
    }
}
