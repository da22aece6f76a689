using System.Collections.Concurrent;
using PathTracing.Imaging;
using PathTracing.Scenes;

namespace PathTracing.Rendering.Window;

/// <summary>What a kernel's average converges to: direct light only (Method 1, Method 2) or all light (the path tracers).</summary>
public enum LightEstimate { Unknown, DirectLight, FullLight }

/// <summary>
/// The converged references the window measures its error against, found as the tests find them: for the
/// built-in <c>cornell</c> scene Mitsuba's renders of <c>cbox-boxes.xml</c> (<c>cbox-boxes.direct.pfm</c> for
/// direct light, <c>cbox-boxes.path.pfm</c> for all of it); for a Mitsuba scene file <c>name.xml</c> the
/// <c>name.direct.pfm</c> and <c>name.path.pfm</c> beside it, or <c>name.pfm</c>, the render with the file's own
/// integrator (so only for kernels that estimate what its default kernel does). A kernel is compared only with
/// a reference of what it estimates, and only at the reference's size; otherwise there is none.
/// </summary>
public static class ReferenceImages
{
    private static readonly ConcurrentDictionary<string, Image?> Cache = new(StringComparer.Ordinal);

    /// <summary>What <paramref name="kernelName"/> estimates, from its name (a student's <c>student.method2</c> as <c>method2</c>).</summary>
    public static LightEstimate EstimateOf(string? kernelName)
    {
        if (kernelName is null) return LightEstimate.Unknown;
        string name = kernelName.StartsWith("student.", StringComparison.OrdinalIgnoreCase) ? kernelName["student.".Length..] : kernelName;
        if (name.StartsWith("method", StringComparison.OrdinalIgnoreCase)) return LightEstimate.DirectLight;
        if (name.StartsWith("pathtracer", StringComparison.OrdinalIgnoreCase)
            || name.Equals("mirrors", StringComparison.OrdinalIgnoreCase) || name.Equals("glass", StringComparison.OrdinalIgnoreCase))
            return LightEstimate.FullLight;
        return LightEstimate.Unknown;
    }

    /// <summary>The reference file for <paramref name="kernelName"/> on <paramref name="scene"/>, or null (it need not be of the render's size).</summary>
    public static string? FileFor(Scene scene, string kernelName)
    {
        LightEstimate estimate = EstimateOf(kernelName);
        if (estimate == LightEstimate.Unknown) return null;
        string folder, stem;
        bool builtIn = scene.Source == "built in"; // Scene.Source's value for a scene made in C#
        if (builtIn)
        {
            // The built-in Cornell box is cbox-boxes.xml object for object (Tests/Scenes/CornellSceneFileTests.cs), at no depth limit.
            if (!string.Equals(scene.Name, "cornell", StringComparison.OrdinalIgnoreCase) || scene.MaxDepth != -1) return null;
            (folder, stem) = (Path.Combine(SceneLibrary.DataFolder, "mitsuba"), "cbox-boxes");
        }
        else
        {
            (folder, stem) = (Path.GetDirectoryName(Path.GetFullPath(scene.Source)) ?? ".", Path.GetFileNameWithoutExtension(scene.Source));
        }
        string named = Path.Combine(folder, stem + (estimate == LightEstimate.DirectLight ? ".direct.pfm" : ".path.pfm"));
        if (File.Exists(named)) return named;
        string own = Path.Combine(folder, stem + ".pfm");
        return !builtIn && File.Exists(own) && EstimateOf(scene.DefaultKernel) == estimate ? own : null;
    }

    /// <summary>The reference image for <paramref name="kernelName"/> on <paramref name="scene"/> rendered at <paramref name="width"/> x <paramref name="height"/>, or null.</summary>
    public static Image? Find(Scene scene, string kernelName, int width, int height)
    {
        string? file = FileFor(scene, kernelName);
        if (file is null) return null;
        Image? image = Cache.GetOrAdd(file, Load);
        return image is not null && image.Width == width && image.Height == height ? image : null;
    }

    private static Image? Load(string file)
    {
        try
        {
            return Pfm.Read(file);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or FormatException or InvalidDataException)
        {
            Console.Error.WriteLine($"reference {file} not read: {e.Message}");
            return null;
        }
    }

    /// <summary>
    /// The relative error of <paramref name="render"/>'s average against <paramref name="reference"/>: the root mean
    /// square difference over all pixels and channels, divided by the reference's root mean square. It falls as
    /// 1/sqrt(samples) for an unbiased kernel, down to the reference's own noise. Null before the first sample.
    /// </summary>
    public static double? RelativeError(Accumulator render, Image reference)
    {
        if (render.SamplesPerPixel == 0 || render.Width != reference.Width || render.Height != reference.Height) return null;
        double difference = 0, magnitude = 0;
        for (int y = 0; y < render.Height; y++)
            for (int x = 0; x < render.Width; x++)
            {
                System.Numerics.Vector3 a = render.Average(x, y), r = reference[x, y], d = a - r;
                difference += (double)d.X * d.X + (double)d.Y * d.Y + (double)d.Z * d.Z;
                magnitude += (double)r.X * r.X + (double)r.Y * r.Y + (double)r.Z * r.Z;
            }
        return magnitude > 0 ? Math.Sqrt(difference / magnitude) : null;
    }
}

/// <summary>
/// The error against the reference over rendering time since the last restart, per kernel on screen (one, or two
/// in the split screen): a few dozen points, spaced evenly in log time, for the overlay's log-log plot.
/// Written by the worker only; <see cref="Snapshot"/> gives the window a copy.
/// </summary>
public sealed class ErrorHistory
{
    /// <summary>Each point is this factor later than the one before: about 10 a decade.</summary>
    public const double Spacing = 1.25;
    /// <summary>At most this many points per curve: older ones are thinned to every other.</summary>
    public const int MaxPoints = 48;

    private readonly List<(double Seconds, double Error)>[] curves = [new(), new()];

    /// <summary>Starts over, as the average does.</summary>
    public void Clear()
    {
        foreach (var curve in curves) curve.Clear();
    }

    /// <summary>Adds curve <paramref name="curve"/>'s error at <paramref name="seconds"/> if it is far enough from the last point (the first always is).</summary>
    public void Add(int curve, double seconds, double error)
    {
        List<(double Seconds, double Error)> points = curves[curve];
        if (!(seconds > 0) || !double.IsFinite(error) || error <= 0) return;
        if (points.Count > 0 && seconds < points[^1].Seconds * Spacing) return;
        points.Add((seconds, error));
        if (points.Count > MaxPoints)
            for (int i = points.Count - 2; i > 0; i -= 2) points.RemoveAt(i); // keeps the first and the newest
    }

    /// <summary>Copies of the curves (the second empty outside the split screen).</summary>
    public (double Seconds, double Error)[][] Snapshot() => [curves[0].ToArray(), curves[1].ToArray()];
}
