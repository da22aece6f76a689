using System.CommandLine;
using System.Diagnostics;
using System.Globalization;
using PathTracing.Kernels;
using PathTracing.Scenes;
using Spectre.Console;

namespace PathTracing.Rendering.Cli;

/// <summary>
/// One kernel's measured speed: frames rendered in the measured time, the samples and rays they took, and
/// the processor time the process used meanwhile (<see cref="CpuTime"/>).
/// </summary>
internal sealed record BenchResult(string Kernel, int Frames, long Samples, long Rays, TimeSpan Elapsed, int Threads, TimeSpan CpuTime)
{
    public double SamplesPerSecond => Samples / Elapsed.TotalSeconds;
    public double RaysPerSecond => Rays / Elapsed.TotalSeconds;
    public double RaysPerSecondPerCore => RaysPerSecond / Threads;
    /// <summary>
    /// Rays per second of processor time: per core, counting only the time the process ran. On a shared machine
    /// whose host takes the cores away now and then, this is the renderer's own speed; wall-clock figures are
    /// lower by the time the host took.
    /// </summary>
    public double RaysPerCpuSecond => CpuTime > TimeSpan.Zero ? Rays / CpuTime.TotalSeconds : double.NaN;
    public double MillisecondsPerFrame => Elapsed.TotalMilliseconds / Frames;
    public double FramesPerSecond => Frames / Elapsed.TotalSeconds;
}

/// <summary>
/// <c>bench</c>: how fast a kernel renders a scene, in the figures the lecture uses (rays per second,
/// also per core, and frames per second): whole frames for a warm-up (the JIT, the caches), then whole
/// frames for the measured time, into one accumulator as the window would.
/// </summary>
internal static class BenchCommand
{
    public static Command Create(CliContext context)
    {
        Option<string?> scene = CliOptions.Scene("cornell");
        Option<string?> kernel = CliOptions.Kernel();
        Option<bool> all = new("--all") { Description = "benchmark every registered kernel, one after another" };
        Option<ImageSize?> size = CliOptions.Size();
        Option<TimeSpan?> seconds = CliOptions.Duration("--seconds", "measured time per kernel (5, 5s, 500ms) [default: 5s]");
        Option<TimeSpan?> warmup = CliOptions.Duration("--warmup", "time rendered before measuring (1s, 200ms) [default: 1s]");
        Option<int?> threads = CliOptions.Threads();
        Option<int?> spf = CliOptions.PositiveCount("--spf", "samples per pixel per frame [default: 1]");
        Option<uint> seed = CliOptions.Seed();
        var command = new Command("bench", "measure samples, rays and frames per second of a kernel on a scene")
        {
            scene, kernel, all, size, seconds, warmup, threads, spf, seed,
        };
        EfficiencyBench.Options efficiency = EfficiencyBench.AddTo(command);
        command.SetAction(result => Cli.Guard(context, () => efficiency.Asked(result)
            ? EfficiencyBench.Execute(context, result, efficiency, result.GetValue(scene) ?? "cornell", result.GetValue(kernel), result.GetValue(all), result.GetValue(size),
                result.GetValue(seconds) ?? TimeSpan.FromSeconds(5), result.GetValue(warmup) ?? TimeSpan.FromSeconds(1), result.GetValue(threads), result.GetValue(spf) ?? 1, result.GetValue(seed))
            : Execute(context,
            result.GetValue(scene) ?? "cornell", result.GetValue(kernel), result.GetValue(all), result.GetValue(size),
            result.GetValue(seconds) ?? TimeSpan.FromSeconds(5), result.GetValue(warmup) ?? TimeSpan.FromSeconds(1),
            result.GetValue(threads), result.GetValue(spf) ?? 1, result.GetValue(seed))));
        return command;
    }

    /// <summary>Resolves the scene and kernel named, then measures them (<see cref="Bench"/>); returns the exit code.</summary>
    public static int Execute(CliContext context, string sceneName, string? kernelName, bool all, ImageSize? requestedSize,
        TimeSpan measured, TimeSpan warmup, int? threads, int samplesPerFrame, uint seed)
    {
        if (all && kernelName is not null) throw new CliException(ExitCodes.Usage, "--all and --kernel: give one or the other");
        RenderJob job = SceneSetup.Resolve(sceneName, kernelName, requestedSize, seed, context.Error);
        return Bench(context, job, all, requestedSize, measured, warmup, threads, samplesPerFrame);
    }

    /// <summary>
    /// Measures the job's kernel, or with <paramref name="all"/> every registered kernel, on the job's scene, size and seed,
    /// and prints the table; <paramref name="requestedSize"/> is the <c>--size</c> given, if any.
    /// </summary>
    public static int Bench(CliContext context, RenderJob job, bool all, ImageSize? requestedSize,
        TimeSpan measured, TimeSpan warmup, int? threads, int samplesPerFrame)
    {
        Scene scene = job.Scene;
        IReadOnlyList<string> kernels = all ? KernelRegistry.All.Select(k => k.Name).ToArray() : [job.Kernel];
        var size = new ImageSize(job.Width, job.Height);
        MemoryCheck.Check(size, requestedSize, job.SceneArgument);
        // More threads than cores still run on the cores there are: "per core" divides by the cores used.
        int threadsUsed = Math.Min(threads ?? Environment.ProcessorCount, Environment.ProcessorCount);
        var settings = new RenderSettings { Seed = job.Seed, SamplesPerFrame = samplesPerFrame, MaxThreads = threads ?? -1 };
        IProgressDisplay display = ProgressDisplay.For(context);

        var results = new List<BenchResult>();
        var firstTenths = new List<FirstTenth>();
        using var ctrlC = new SignalScope(context);
        foreach (string name in kernels)
        {
            if (ctrlC.Token.IsCancellationRequested) break;
            IKernel kernel = SceneSetup.CreateKernel(name, scene);
            try
            {
                results.Add(display.Run($"bench {scene.Name} {name}", report =>
                    Measure(kernel, name, size, settings, warmup, measured, threadsUsed, report, ctrlC.Token, firstTenths.Add)));
            }
            catch (NotImplementedException e) when (all)
            {
                // A student kernel still waiting to be written: --all measures the others.
                context.Error.WriteLine($"{name}: skipped, not written yet ({e.Message})");
            }
        }
        WriteTable(context, scene.Name, size, threadsUsed, samplesPerFrame, warmup, measured, results);
        FirstTenth.WriteLines(context.Out, firstTenths, results);
        return ctrlC.ExitCode(ctrlC.Token.IsCancellationRequested);
    }

    private static BenchResult Measure(IKernel kernel, string name, ImageSize size, RenderSettings settings, TimeSpan warmup,
        TimeSpan measured, int threadsUsed, Action<double, string> report, CancellationToken cancel, Action<FirstTenth> first)
    {
        var accumulator = new Accumulator(size.Width, size.Height);
        // The first tenth of a second, as render --time 0.1s has it (after the same warm-up), before bench's own warm-up.
        first(FirstTenth.Measure(kernel, name, accumulator, settings, threadsUsed));
        TimeSpan total = warmup + measured;
        var clock = Stopwatch.StartNew();
        do
        {
            FrameRenderer.RenderFrame(kernel, kernel.Scene.Camera, accumulator, settings);
            report(clock.Elapsed / total, "warming up");
        }
        while (clock.Elapsed < warmup && !cancel.IsCancellationRequested);

        // The measured frames continue the same accumulation, as in the window; only the clock starts over.
        TimeSpan warmedUp = clock.Elapsed;
        TimeSpan cpuBefore = Process.GetCurrentProcess().TotalProcessorTime;
        var measuring = Stopwatch.StartNew();
        long rays = 0;
        int frames = 0;
        do
        {
            rays += FrameRenderer.RenderFrame(kernel, kernel.Scene.Camera, accumulator, settings);
            frames++;
            report((warmedUp + measuring.Elapsed) / (warmedUp + measured),
                $"{ProgressiveRender.MegaRaysPerSecond(rays, measuring.Elapsed):F1} Mrays/s");
        }
        while (measuring.Elapsed < measured && !cancel.IsCancellationRequested);
        TimeSpan elapsed = measuring.Elapsed, cpu = Process.GetCurrentProcess().TotalProcessorTime - cpuBefore;
        long samples = (long)frames * settings.SamplesPerFrame * size.Width * size.Height;
        return new BenchResult(name, frames, samples, rays, elapsed, threadsUsed, cpu);
    }

    /// <summary>
    /// The console the bench tables are written to: Spectre's own on a terminal; plain text without colours or escape codes,
    /// 160 columns wide, where the output is a file or a pipe (a Markdown table that a script or a README can take).
    /// </summary>
    internal static IAnsiConsole TableConsole(CliContext context)
    {
        if (context.Interactive) return AnsiConsole.Create(new AnsiConsoleSettings { Out = new AnsiConsoleOutput(context.Out) });
        IAnsiConsole console = AnsiConsole.Create(new AnsiConsoleSettings
        {
            Out = new AnsiConsoleOutput(context.Out),
            Ansi = AnsiSupport.No,
            ColorSystem = ColorSystemSupport.NoColors,
            Interactive = InteractionSupport.No,
        });
        console.Profile.Width = 160;
        return console;
    }

    private static void WriteTable(CliContext context, string scene, ImageSize size, int threads, int samplesPerFrame,
        TimeSpan warmup, TimeSpan measured, IReadOnlyList<BenchResult> results)
    {
        IAnsiConsole console = TableConsole(context);
        var table = new Table()
            .Border(context.Interactive ? TableBorder.Rounded : TableBorder.Markdown)
            .Title(Markup.Escape(string.Create(CultureInfo.InvariantCulture,
                $"bench {scene} {size}, {threads} threads, {samplesPerFrame} spp/frame, {measured.TotalSeconds:0.###} s after {warmup.TotalSeconds:0.###} s warm-up")));
        table.AddColumn("kernel");
        foreach (string column in new[] { "frames", "ms/frame", "frames/s", "Msamples/s", "Mrays/s", "Mrays/s/core", "Mrays/CPU-s", "rays/sample" })
            table.AddColumn(new TableColumn(column).RightAligned());
        foreach (BenchResult r in results)
        {
            table.AddRow(Markup.Escape(r.Kernel), Number(r.Frames, "0"), Number(r.MillisecondsPerFrame, "0.0"), Number(r.FramesPerSecond, "0.00"),
                Number(r.SamplesPerSecond / 1e6, "0.00"), Number(r.RaysPerSecond / 1e6, "0.00"), Number(r.RaysPerSecondPerCore / 1e6, "0.00"),
                Number(r.RaysPerCpuSecond / 1e6, "0.00"), Number((double)r.Rays / r.Samples, "0.00"));
        }
        console.Write(table);
        context.Out.Flush();
    }

    private static string Number(double value, string format) => value.ToString(format, CultureInfo.InvariantCulture);
}
