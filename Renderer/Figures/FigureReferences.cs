using System.Globalization;
using System.Security.Cryptography;
using PathTracing.Imaging;
using PathTracing.Rendering.Cli;
using PathTracing.Rendering.Window;

namespace PathTracing.Rendering.Figures;

/// <summary>
/// The converged image each kernel's error is measured against: Mitsuba 3's render of what the kernel estimates (direct
/// light for Method 1 and Method 2, all light for the path tracers) where the scene has one at the render's size, found as
/// the window finds it (<see cref="ReferenceImages"/>); else a long render of this framework's best kernel for that light
/// (<c>pathtracer.nee</c> for all light, <c>method2</c> for direct light), made before the figures and kept in the output
/// folder, so the next run on the same scene, size and seed uses it again. It has a seed of its own, so its noise is
/// independent of the renders it measures, and about 16 times the samples of the largest sample budget, or 4 times the
/// longest time budget; its noise then adds at most a few percent to the measured error (<c>sqrt(1 + n / n_reference)</c>
/// for the same kernel at n samples). A kernel that estimates something else has no reference and no error.
/// </summary>
internal static class FigureReferences
{
    /// <summary>Samples of a made reference per sample of the largest sample budget; time likewise for a time budget.</summary>
    public const int SampleFactor = 16, TimeFactor = 4;

    /// <summary>At least this many samples per pixel in a made reference.</summary>
    public const int MinSamples = 256;

    /// <summary>The kernel that renders the reference of <paramref name="estimate"/>.</summary>
    public static string KernelFor(LightEstimate estimate) => estimate == LightEstimate.DirectLight ? "method2" : "pathtracer.nee";

    /// <summary>The seed of a made reference: not the figures' own, so that the render and its reference do not share random numbers.</summary>
    public static uint SeedFor(uint seed) => unchecked(seed + 1_000_003u);

    /// <summary>Mitsuba's reference for <paramref name="kernel"/> at <paramref name="size"/>, or null.</summary>
    public static FigureReference? Mitsuba(Scene scene, string kernel, ImageSize size)
    {
        string? file = ReferenceImages.FileFor(scene, kernel);
        Image? image = file is null ? null : ReferenceImages.Find(scene, kernel, size.Width, size.Height);
        return image is null ? null : new FigureReference(image, $"Mitsuba 3's {Path.GetFileName(file)}");
    }

    /// <summary>
    /// The made reference for <paramref name="estimate"/>: read from <paramref name="folder"/> when a run before made one that
    /// is long enough, else rendered now (<paramref name="display"/> shows it) and written there. Null when interrupted.
    /// </summary>
    public static FigureReference? Made(RenderJob job, string folder, LightEstimate estimate, IReadOnlyList<Budget> budgets, int? threads,
        IProgressDisplay display, TextWriter log, CancellationToken cancel)
    {
        string kernel = KernelFor(estimate);
        string stem = Stem(job, kernel);
        Budget last = budgets[^1];
        string? cached = Cached(folder, stem, last);
        if (cached is not null)
        {
            try
            {
                Image read = Pfm.Read(cached);
                if (read.Width == job.Width && read.Height == job.Height)
                {
                    log.WriteLine($"reference for {Describe(estimate)}: {Path.GetFileName(cached)} (made by an earlier run)");
                    return new FigureReference(read, Description(kernel, cached, job.Seed));
                }
            }
            catch (InvalidDataException e)
            {
                log.WriteLine($"reference {Path.GetFileName(cached)} not read ({e.Message}): making it again");
            }
        }
        RenderPlan plan = last.Time is TimeSpan time
            ? new RenderPlan(null, TimeFactor * time, 1, SeedFor(job.Seed), threads)
            : new RenderPlan(Math.Max(MinSamples, SampleFactor * last.SamplesPerPixel!.Value), null, 1, SeedFor(job.Seed), threads);
        var size = new ImageSize(job.Width, job.Height);
        RenderOutcome outcome = ProgressiveRender.Run(SceneSetup.CreateKernel(kernel, job.Scene), size, plan, display,
            $"reference {SceneSetup.SceneLabel(job.SceneArgument)} {kernel} {size}", cancel);
        if (outcome.Interrupted) return null;
        int spp = outcome.Accumulator.SamplesPerPixel;
        string name = last.Time is TimeSpan t
            ? string.Create(CultureInfo.InvariantCulture, $"{stem}-{(TimeFactor * t).TotalSeconds:0.###}s-{spp}spp.pfm")
            : string.Create(CultureInfo.InvariantCulture, $"{stem}-{spp}spp.pfm");
        string path = Path.Combine(folder, name);
        Image image = outcome.Accumulator.ToImage();
        Pfm.Write(path, image);
        log.WriteLine($"reference for {Describe(estimate)}: {name} ({outcome.Elapsed.TotalSeconds:0.0} s, made now and kept for the next run)");
        return new FigureReference(image, Description(kernel, path, job.Seed));
    }

    private static string Describe(LightEstimate estimate) => estimate == LightEstimate.DirectLight ? "direct light" : "all light";

    /// <summary>For the captions and the CSV: short enough for a caption line; the file's name is in the command's output.</summary>
    private static string Description(string kernel, string file, uint seed) => string.Create(CultureInfo.InvariantCulture,
        $"{SppOf(file):N0} spp of {kernel}, seed {SeedFor(seed)}, made by figures");

    /// <summary>
    /// The name a made reference starts with: scene, a hash of a scene file's bytes (an edited file gets a new reference),
    /// size, kernel and seed.
    /// </summary>
    private static string Stem(RenderJob job, string kernel)
    {
        string label = SceneSetup.SceneLabel(job.SceneArgument);
        string hash = SceneSetup.IsBuiltIn(job.SceneArgument) ? ""
            : "-" + Convert.ToHexStringLower(SHA256.HashData(File.ReadAllBytes(job.SceneArgument)))[..8];
        return string.Create(CultureInfo.InvariantCulture, $"{label}{hash}-reference-{kernel}-{job.Width}x{job.Height}-seed{SeedFor(job.Seed)}");
    }

    /// <summary>The longest made reference in <paramref name="folder"/> that is long enough for <paramref name="last"/>, or null.</summary>
    private static string? Cached(string folder, string stem, Budget last)
    {
        if (!Directory.Exists(folder)) return null;
        string timePart = last.Time is TimeSpan t ? string.Create(CultureInfo.InvariantCulture, $"-{(TimeFactor * t).TotalSeconds:0.###}s") : "";
        int needed = last.Time is null ? Math.Max(MinSamples, SampleFactor * last.SamplesPerPixel!.Value) : 1;
        return Directory.EnumerateFiles(folder, $"{stem}{timePart}-*spp.pfm")
            .Select(file => (File: file, Spp: SppOf(file)))
            .Where(c => c.Spp >= needed && Path.GetFileName(c.File)[stem.Length..].Count(ch => ch == '-') == (timePart.Length > 0 ? 2 : 1))
            .OrderByDescending(c => c.Spp)
            .Select(c => c.File)
            .FirstOrDefault();
    }

    private static int SppOf(string file)
    {
        string name = Path.GetFileNameWithoutExtension(file);
        string last = name[(name.LastIndexOf('-') + 1)..];
        return last.EndsWith("spp", StringComparison.Ordinal)
            && int.TryParse(last[..^3], NumberStyles.None, CultureInfo.InvariantCulture, out int spp) ? spp : 0;
    }
}
