using System.CommandLine;
using System.Globalization;
using PathTracing.Scenes;

namespace PathTracing.Rendering.Cli;

/// <summary>
/// How a headless render of a <see cref="RenderJob"/> runs and where it writes, the lens it looks through (the camera's
/// aperture radius and focus distance) and when its shutter is open; null means "the scene's default".
/// </summary>
internal sealed record RenderRequest(int? SamplesPerPixel, TimeSpan? Time, int SamplesPerFrame, int? Threads, float Exposure, string? Out,
    float? ApertureRadius = null, float? FocusDistance = null, Shutter? Shutter = null);

/// <summary>
/// <c>render</c>: renders a scene headless, progressively, and writes the average as a PNG (tone mapped)
/// or a PFM (linear), then prints one summary line: scene, kernel, size, spp, seconds, Mrays/s, the
/// image's energy and the file.
/// </summary>
internal static class RenderCommand
{
    public static Command Create(CliContext context)
    {
        Option<string?> scene = CliOptions.Scene(SceneLibrary.DefaultName);
        Option<string?> kernel = CliOptions.Kernel();
        Option<int?> spp = CliOptions.PositiveCount("--spp", "samples per pixel [default: the scene's; with --time: no limit]");
        Option<TimeSpan?> time = CliOptions.Duration("--time",
            "render whole frames until this much time has passed (100ms, 0.5s, 2s, 1m), at least one; with --spp, whichever comes first");
        Option<ImageSize?> size = CliOptions.Size();
        Option<uint> seed = CliOptions.Seed();
        Option<int?> threads = CliOptions.Threads();
        Option<int?> spf = CliOptions.PositiveCount("--spf", "samples per pixel per frame [default: 1]");
        Option<float> exposure = new("--exposure", "-e")
        {
            Description = "multiplies the radiance before tone mapping (PNG only)",
            DefaultValueFactory = _ => 1f,
            CustomParser = result => CliOptions.Parse<float>(result, "--exposure", text =>
                float.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out float value) && value > 0 && float.IsFinite(value)
                    ? (value, null) : (0f, $"'{text}' is not a positive number")),
        };
        Option<float?> aperture = CliOptions.Distance("--aperture",
            "the lens's radius in scene units, for depth of field (0: a pinhole, everything sharp) [default: the scene's]", zeroAllowed: true);
        Option<float?> focus = CliOptions.Distance("--focus-distance",
            "how far in front of the lens, along the view, the picture is sharp [default: the scene's, else the distance to the camera's target]", zeroAllowed: false);
        Option<string?> output = new("--out", "-o")
        {
            Description = "the image to write: .png (tone mapped 8-bit sRGB) or .pfm (linear float) [default: <scene>-<kernel>.png]",
            HelpName = "file",
        };
        Option<Shutter?> shutter = CliOptions.Shutter();
        var command = new Command("render", "render a scene headless and write a PNG or PFM")
        {
            scene, kernel, spp, time, size, seed, threads, spf, exposure, aperture, focus, shutter, output,
        };
        command.SetAction(result => Cli.Guard(context, () => Execute(context,
            result.GetValue(scene) ?? SceneLibrary.DefaultName, result.GetValue(kernel), result.GetValue(size), result.GetValue(seed),
            new RenderRequest(result.GetValue(spp), result.GetValue(time), result.GetValue(spf) ?? 1, result.GetValue(threads),
                result.GetValue(exposure), result.GetValue(output), result.GetValue(aperture), result.GetValue(focus), result.GetValue(shutter)))));
        return command;
    }

    /// <summary>Resolves the scene and kernel named, then renders them as <paramref name="request"/> says (<see cref="Render"/>); returns the exit code.</summary>
    public static int Execute(CliContext context, string sceneName, string? kernelName, ImageSize? requestedSize, uint seed, RenderRequest request)
    {
        if (request.Out is not null) OutputFile.FormatOf(request.Out);
        RenderJob job = SceneSetup.Resolve(sceneName, kernelName, requestedSize, seed, context.Error);
        SceneSetup.SetLens(job.Scene, request.ApertureRadius, request.FocusDistance, context.Error);
        return Render(context, job, requestedSize, request);
    }

    /// <summary>
    /// Renders <paramref name="job"/> as <paramref name="request"/> says and writes the file; returns the exit code. The
    /// window's headless fallback comes here with the job it already has. <paramref name="requestedSize"/> is the
    /// <c>--size</c> given, if any, which a size too large for the memory is then blamed on.
    /// </summary>
    public static int Render(CliContext context, RenderJob job, ImageSize? requestedSize, RenderRequest request)
    {
        Scene scene = job.Scene;
        if (request.Shutter is Shutter shutter) scene.Camera = scene.Camera.WithShutter(shutter);
        string kernelName = job.Kernel;
        string path = request.Out ?? $"{SceneSetup.SceneLabel(job.SceneArgument)}-{kernelName}.png";
        OutputFile.FormatOf(path);
        // From the probe of the output's folder to the end of the write, the signals are handled: one
        // stops the render after its frame and lets the write finish, a second deletes the temporary file
        // before the process ends.
        using var signals = new SignalScope(context);
        OutputFile.CheckWritable(path);
        var size = new ImageSize(job.Width, job.Height);
        MemoryCheck.Check(size, requestedSize, job.SceneArgument);
        var kernel = SceneSetup.CreateKernel(kernelName, scene);
        int? samples = request.SamplesPerPixel ?? (request.Time is null ? scene.DefaultSamplesPerPixel : null);
        var plan = new RenderPlan(samples, request.Time, request.SamplesPerFrame, job.Seed, request.Threads);

        // A render against the clock starts it warm (Warmup.cs), so its first tenth of a second shows the algorithm, not the JIT.
        TimeSpan? warmup = request.Time is null ? null
            : Warmup.Run(kernelName, scene, size, new RenderSettings { Seed = job.Seed, MaxThreads = request.Threads ?? -1 },
                accumulator => ProgressiveRender.Status(accumulator.SamplesPerPixel, accumulator.Width, TimeSpan.FromSeconds(1)));
        RenderOutcome outcome = ProgressiveRender.Run(kernel, size, plan, ProgressDisplay.For(context), $"{scene.Name} {kernelName} {size}", signals.Token);
        Accumulator accumulator = outcome.Accumulator;
        if (outcome.Interrupted)
            context.Error.WriteLine($"interrupted: writing the {accumulator.SamplesPerPixel} spp accumulated so far");
        if (accumulator.InvalidSamples > 0)
            context.Error.WriteLine($"warning: {accumulator.InvalidSamples} samples were NaN or infinite and counted as black (a kernel that divides by zero, or a scene whose values overflow a float)");
        OutputFile.Write(path, accumulator.ToImage(), request.Exposure);
        context.Out.WriteLine(string.Create(CultureInfo.InvariantCulture,
            $"{scene.Name}  {kernelName}  {size}  {accumulator.SamplesPerPixel} spp  {outcome.Elapsed.TotalSeconds:F2} s  " +
            $"{(warmup is TimeSpan w ? $"(after a {w.TotalSeconds:F2} s warm-up)  " : "")}" +
            $"{ProgressiveRender.MegaRaysPerSecond(outcome.Rays, outcome.Elapsed):F2} Mrays/s  " +
            $"energy {accumulator.MeanRadiance():G6}  -> {path}"));
        return signals.ExitCode(outcome.Interrupted);
    }
}
