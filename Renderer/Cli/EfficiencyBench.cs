using System.CommandLine;
using System.Diagnostics;
using System.Globalization;
using System.Security.Cryptography;
using PathTracing.Assignments;
using PathTracing.Imaging;
using PathTracing.Kernels;
using PathTracing.Rendering.Window;
using Spectre.Console;

namespace PathTracing.Rendering.Cli;

/// <summary>
/// One kernel's measured worth: samples per second (of the clock, and of processor time), and the variance of one sample
/// against a converged reference.
/// </summary>
internal sealed record EfficiencyResult(string Kernel, int SamplesPerPixel, double SamplesPerSecond, double SamplesPerCpuSecond,
    double RaysPerSample, double Variance)
{
    /// <summary>
    /// 1 / (variance x time per sample), the time being processor time: on a shared machine whose host takes the cores away
    /// now and then, that is the renderer's own speed (as <c>bench</c>'s Mrays/CPU-s), where the clock's would move with the host.
    /// </summary>
    public double Efficiency => SamplesPerCpuSecond / Variance;
}

/// <summary>
/// <c>bench --efficiency</c>: what each step of the ladder buys (docs/KERNELS.md). Per kernel on a scene, the samples per second,
/// the variance of one sample against a converged reference (the mean over the pixel values below 1 of the squared difference
/// from the reference, times the samples per pixel, on the image of the first <see cref="VarianceSpp"/> samples per pixel; the
/// light seen directly is left out, where every kernel has the same noise of the pixel's area), and the efficiency 1 / (variance x processor time per sample), the last two relative to the
/// slides' path tracer. The reference is Mitsuba's converged image where the scene has one at that size (<c>cornell</c>:
/// <c>cbox-boxes.path.pfm</c>), else a long <c>pathtracer.nee</c> render, cached.
/// </summary>
internal static class EfficiencyBench
{
    /// <summary>The kernel every other is measured against: the slides' path tracer.</summary>
    public const string Yardstick = "pathtracer";

    /// <summary>The kernel that renders a reference where the scene has none of Mitsuba's.</summary>
    public const string ReferenceKernel = "pathtracer.nee";

    /// <summary>The options <c>bench</c> gets for this.</summary>
    internal sealed record Options(Option<bool> Flag, Option<string?> Reference, Option<int?> ReferenceSpp)
    {
        public bool Asked(ParseResult result) => result.GetValue(Flag);
    }

    public static Options AddTo(Command command)
    {
        var options = new Options(
            new Option<bool>("--efficiency")
            {
                Description = "per kernel: samples/s, variance against a converged reference, efficiency 1/(variance x time), relative to pathtracer",
            },
            new Option<string?>("--reference")
            {
                Description = "with --efficiency: the converged image (.pfm) to measure against; rendered there with pathtracer.nee if missing",
                HelpName = "file",
            },
            CliOptions.PositiveCount("--reference-spp", $"with --efficiency: samples per pixel of a rendered reference [default: {DefaultReferenceSpp}]"));
        command.Options.Add(options.Flag);
        command.Options.Add(options.Reference);
        command.Options.Add(options.ReferenceSpp);
        return options;
    }

    public const int DefaultReferenceSpp = 4096;

    /// <summary>
    /// The samples per pixel whose image the variance is measured on; later frames count only for the speed. A reference's own
    /// noise adds to the squared error as if it were the render's, more the more samples the render has: Mitsuba's of 8192 spp
    /// added a tenth to pathtracer.nee's variance at 900 spp, and adds 1/64 of a like kernel's at 128.
    /// </summary>
    public const int VarianceSpp = 128;

    public static int Execute(CliContext context, ParseResult parsed, Options options, string sceneName, string? kernelName, bool all,
        ImageSize? requestedSize, TimeSpan measured, TimeSpan warmup, int? threads, int samplesPerFrame, uint seed)
    {
        if (all && kernelName is not null) throw new CliException(ExitCodes.Usage, "--all and --kernel: give one or the other");
        Scene scene = LoadScene(sceneName, context);
        KernelRegistry.AddAssembly(typeof(AssignmentsAssembly).Assembly);
        IReadOnlyList<string> kernels = Kernels(kernelName, all);
        ImageSize size = requestedSize ?? new ImageSize(scene.DefaultWidth, scene.DefaultHeight);
        MemoryCheck.Check(size, requestedSize, sceneName);
        int threadsUsed = Math.Min(threads ?? Environment.ProcessorCount, Environment.ProcessorCount);
        var settings = new RenderSettings { Seed = seed, SamplesPerFrame = samplesPerFrame, MaxThreads = threads ?? -1 };
        IProgressDisplay display = ProgressDisplay.For(context);
        using var ctrlC = new SignalScope(context);

        (Image reference, Image? referenceVariance, string about) = Reference(context, display, scene, sceneName, size, settings,
            parsed.GetValue(options.Reference), parsed.GetValue(options.ReferenceSpp) ?? DefaultReferenceSpp, ctrlC.Token);
        var results = new List<EfficiencyResult>();
        foreach (string name in kernels)
        {
            if (ctrlC.Token.IsCancellationRequested) break;
            IKernel kernel = SceneSetup.CreateKernel(name, scene);
            try
            {
                results.Add(display.Run($"bench --efficiency {scene.Name} {name}", report =>
                    Measure(kernel, name, size, settings, warmup, measured, reference, referenceVariance, report, ctrlC.Token)));
            }
            catch (NotImplementedException e) when (kernelName is null)
            {
                context.Error.WriteLine($"{name}: skipped, not written yet ({e.Message})");
            }
        }
        WriteTable(context, scene.Name, size, threadsUsed, warmup, measured, about, results);
        return ctrlC.ExitCode(ctrlC.Token.IsCancellationRequested);
    }

    /// <summary>The scene, loaded and prepared as <c>render</c> and <c>bench</c> load theirs, with their messages and exit codes.</summary>
    private static Scene LoadScene(string sceneName, CliContext context) => SceneSetup.LoadScene(sceneName, context.Error);

    /// <summary>The yardstick first, then the kernel asked for, or every path tracer of the framework (with --all: every kernel that estimates all light).</summary>
    private static IReadOnlyList<string> Kernels(string? kernelName, bool all)
    {
        var names = new List<string> { Yardstick };
        if (kernelName is not null) names.Add(Registered(kernelName));
        else
            names.AddRange(KernelRegistry.All.Select(k => k.Name).Where(name => all
                ? ReferenceImages.EstimateOf(name) == LightEstimate.FullLight
                : name.StartsWith(Yardstick, StringComparison.OrdinalIgnoreCase)));
        return names.Distinct(StringComparer.OrdinalIgnoreCase).ToArray();
    }

    private static string Registered(string name)
    {
        try
        {
            return KernelRegistry.Get(name).Name;
        }
        catch (KeyNotFoundException e)
        {
            throw new CliException(ExitCodes.Usage, $"--kernel: {e.Message}", e);
        }
    }

    private static EfficiencyResult Measure(IKernel kernel, string name, ImageSize size, RenderSettings settings, TimeSpan warmup,
        TimeSpan measured, Image reference, Image? referenceVariance, Action<double, string> report, CancellationToken cancel)
    {
        // Warm-up frames (the JIT, the caches) go into an accumulator of their own: the measured image holds only measured frames.
        var clock = Stopwatch.StartNew();
        var warming = new Accumulator(size.Width, size.Height);
        do
        {
            FrameRenderer.RenderFrame(kernel, kernel.Scene.Camera, warming, settings, cancel);
            report(clock.Elapsed / (warmup + measured), "warming up");
        }
        while (clock.Elapsed < warmup && !cancel.IsCancellationRequested);
        TimeSpan warmedUp = clock.Elapsed;
        Accumulator image = new(size.Width, size.Height), later = new(size.Width, size.Height);
        TimeSpan cpuBefore = Process.GetCurrentProcess().TotalProcessorTime;
        var measuring = Stopwatch.StartNew();
        long rays = 0;
        do
        {
            Accumulator into = image.SamplesPerPixel < VarianceSpp ? image : later;
            rays += FrameRenderer.RenderFrame(kernel, kernel.Scene.Camera, into, settings, cancel);
            report((warmedUp + measuring.Elapsed) / (warmedUp + measured), $"{image.SamplesPerPixel + later.SamplesPerPixel} spp");
        }
        while (measuring.Elapsed < measured && !cancel.IsCancellationRequested);
        int spp = image.SamplesPerPixel + later.SamplesPerPixel;
        double seconds = measuring.Elapsed.TotalSeconds, samples = (double)spp * size.Width * size.Height;
        double cpuSeconds = (Process.GetCurrentProcess().TotalProcessorTime - cpuBefore).TotalSeconds;
        return new EfficiencyResult(name, spp, samples / seconds, samples / cpuSeconds, rays / samples,
            VariancePerSample(image, reference, referenceVariance));
    }

    /// <summary>
    /// The variance of one sample: the mean over the pixel values whose reference is below 1 of (render - reference)^2, less the
    /// reference's own variance where it is known, times the samples per pixel.
    /// </summary>
    internal static double VariancePerSample(Accumulator render, Image reference, Image? referenceVariance)
    {
        float[] mean = render.ToImage().Pixels, expected = reference.Pixels;
        float[]? noise = referenceVariance?.Pixels;
        double sum = 0;
        long count = 0;
        for (int i = 0; i < mean.Length; i++)
        {
            if (!(expected[i] < 1)) continue;
            double error = mean[i] - expected[i];
            sum += error * error - (noise is null ? 0 : noise[i]);
            count++;
        }
        if (count == 0) throw new CliException(ExitCodes.Usage, "--efficiency: every pixel of the reference is 1 or brighter; there is nothing to measure the noise on");
        return sum / count * render.SamplesPerPixel;
    }

    /// <summary>
    /// Mitsuba's converged image of the scene at this size, or the given --reference file, or the cache's render of the scene by
    /// <see cref="ReferenceKernel"/>; a missing file is rendered (with its variance beside it) and saved.
    /// </summary>
    private static (Image Image, Image? Variance, string About) Reference(CliContext context, IProgressDisplay display, Scene scene,
        string sceneName, ImageSize size, RenderSettings settings, string? file, int spp, CancellationToken cancel)
    {
        if (file is null && ReferenceImages.Find(scene, Yardstick, size.Width, size.Height) is Image mitsuba)
            return (mitsuba, null, $"{Path.GetFileName(ReferenceImages.FileFor(scene, Yardstick))} (Mitsuba's, its noise not subtracted)");
        string path = file ?? CachePath(scene, sceneName, size, spp);
        string variancePath = Path.ChangeExtension(path, ".variance.pfm");
        if (File.Exists(path))
        {
            Image image = Read(path);
            if (image.Width != size.Width || image.Height != size.Height)
                throw new CliException(ExitCodes.Usage, $"--reference: {path} is {image.Width}x{image.Height}, the render {size}");
            Image? variance = File.Exists(variancePath) ? Read(variancePath) : null;
            return (image, variance, $"{path}{(variance is null ? " (its noise not subtracted)" : "")}");
        }
        IKernel kernel = SceneSetup.CreateKernel(ReferenceKernel, scene);
        var accumulator = new Accumulator(size.Width, size.Height);
        // its own random numbers, not those of the renders it measures
        RenderSettings own = settings with { Seed = settings.Seed ^ 0x9E3779B9u };
        display.Run($"reference {scene.Name} {ReferenceKernel} {spp} spp", report =>
        {
            while (accumulator.SamplesPerPixel < spp)
            {
                cancel.ThrowIfCancellationRequested();
                FrameRenderer.RenderFrame(kernel, scene.Camera, accumulator, own with { SamplesPerFrame = Math.Min(own.SamplesPerFrame, spp - accumulator.SamplesPerPixel) }, cancel);
                report((double)accumulator.SamplesPerPixel / spp, $"{accumulator.SamplesPerPixel} spp");
            }
            return accumulator.SamplesPerPixel;
        });
        Directory.CreateDirectory(Path.GetDirectoryName(Path.GetFullPath(path))!);
        Pfm.Write(variancePath, accumulator.VarianceImage());
        Pfm.Write(path, accumulator.ToImage());
        context.Error.WriteLine($"reference: {ReferenceKernel} at {spp} spp, saved as {path}");
        return (accumulator.ToImage(), accumulator.VarianceImage(), path);
    }

    private static Image Read(string path)
    {
        try
        {
            return Pfm.Read(path);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or FormatException or InvalidDataException)
        {
            throw new CliException(ExitCodes.Usage, $"--reference: {path} cannot be read: {e.Message}", e);
        }
    }

    /// <summary>
    /// Where the cache keeps a rendered reference: the system's temporary folder, under a name that holds the scene, the size, the
    /// samples and a fingerprint of the scene as the reference kernel sees it (a small render's hash), so that a changed scene
    /// or kernel gets a new reference.
    /// </summary>
    private static string CachePath(Scene scene, string sceneName, ImageSize size, int spp)
    {
        IKernel kernel = SceneSetup.CreateKernel(ReferenceKernel, scene);
        float[] probe = FrameRenderer.Render(kernel, scene.Camera, 16, 16, 2, seed: 1).ToImage().Pixels;
        string fingerprint = Convert.ToHexString(SHA256.HashData(System.Runtime.InteropServices.MemoryMarshal.AsBytes(probe.AsSpan())))[..12].ToLowerInvariant();
        string name = $"{SceneSetup.SceneLabel(sceneName)}-{size}-{spp}spp-{fingerprint}.pfm";
        return Path.Combine(Path.GetTempPath(), "pathtracer-references", name);
    }

    private static void WriteTable(CliContext context, string scene, ImageSize size, int threads, TimeSpan warmup, TimeSpan measured,
        string reference, IReadOnlyList<EfficiencyResult> results)
    {
        IAnsiConsole console = BenchCommand.TableConsole(context);
        var table = new Table()
            .Border(context.Interactive ? TableBorder.Rounded : TableBorder.Markdown)
            .Title(Markup.Escape(string.Create(CultureInfo.InvariantCulture,
                $"bench --efficiency {scene} {size}, {threads} threads, {measured.TotalSeconds:0.###} s a kernel after {warmup.TotalSeconds:0.###} s warm-up, against {reference}")))
            .Caption(Markup.Escape($"variance: of one sample, from the first {VarianceSpp} spp, over the pixel values below 1; efficiency: 1 / (variance x processor time per sample); both relative to {Yardstick}"));
        table.AddColumn("kernel");
        foreach (string column in new[] { "spp", "Msamples/s", "Msamples/CPU-s", "rays/sample", "variance", "variance x lower", "efficiency x" })
            table.AddColumn(new TableColumn(column).RightAligned());
        EfficiencyResult? yardstick = results.FirstOrDefault(r => r.Kernel == Yardstick);
        foreach (EfficiencyResult r in results)
        {
            table.AddRow(Markup.Escape(r.Kernel), Number(r.SamplesPerPixel, "0"), Number(r.SamplesPerSecond / 1e6, "0.00"),
                Number(r.SamplesPerCpuSecond / 1e6, "0.00"), Number(r.RaysPerSample, "0.00"), Number(r.Variance, "0.000E+0"),
                yardstick is null ? "-" : Number(yardstick.Variance / r.Variance, "0.00"),
                yardstick is null ? "-" : Number(r.Efficiency / yardstick.Efficiency, "0.00"));
        }
        console.Write(table);
        context.Out.Flush();
    }

    private static string Number(double value, string format) => value.ToString(format, CultureInfo.InvariantCulture);
}
