using System.Globalization;

namespace PathTracing.Rendering.Cli;

/// <summary>
/// Refuses, before anything is allocated, an image the machine cannot hold: a render needs per pixel the
/// accumulator's sum and sum of squares (3 + 3 doubles, 48 bytes), the image written (3 floats, 12 bytes)
/// and, for a PNG, the tone-mapped bytes and ImageSharp's copy (4 + 4 bytes). The limit is
/// <see cref="Share"/> of what the runtime may use (<see cref="GC.GetGCMemoryInfo()"/>'s
/// <c>TotalAvailableMemoryBytes</c>: the machine's memory, or a container's or <c>DOTNET_GCHeapHardLimit</c>'s
/// limit), leaving the rest for the runtime, the scene and the system.
/// </summary>
internal static class MemoryCheck
{
    /// <summary>Bytes per pixel: accumulator 48, image 12, PNG 8.</summary>
    public const long BytesPerPixel = 48 + 12 + 8;

    /// <summary>The share of the available memory one image may take.</summary>
    public const double Share = 0.8;

    /// <summary>About how many bytes rendering and writing an image of <paramref name="size"/> takes.</summary>
    public static long Estimate(ImageSize size) => (long)size.Width * size.Height * BytesPerPixel;

    /// <summary>
    /// Throws when <paramref name="size"/>, the <paramref name="requested"/> <c>--size</c> or else the scene's own,
    /// does not fit: exit 2 naming <c>--size</c> when it came from the command line, exit 3 naming the scene file
    /// <paramref name="sceneNameOrPath"/> when its film asked for it (a built-in scene's size is the command line's to change).
    /// </summary>
    public static void Check(ImageSize size, ImageSize? requested, string sceneNameOrPath) =>
        Check(size, requested is null && !SceneSetup.IsBuiltIn(sceneNameOrPath) ? sceneNameOrPath : null, GC.GetGCMemoryInfo().TotalAvailableMemoryBytes);

    public static void Check(ImageSize size, string? sceneFile, long availableBytes)
    {
        if (availableBytes <= 0) return;
        long needed = Estimate(size);
        long limit = (long)(availableBytes * Share);
        if (needed <= limit) return;
        string amounts = string.Create(CultureInfo.InvariantCulture,
            $"needs about {Gigabytes(needed)} ({BytesPerPixel} bytes a pixel: accumulator, image, PNG) but at most {Gigabytes(limit)} " +
            $"may be used ({Share * 100:0}% of the {Gigabytes(availableBytes)} available)");
        throw sceneFile is null
            ? new CliException(ExitCodes.Usage, $"--size {size}: an image of this size {amounts}; choose a smaller --size")
            : new CliException(ExitCodes.Scene, $"{sceneFile}: the film's size {size} {amounts}; render it smaller with --size");
    }

    private static string Gigabytes(long bytes) => string.Create(CultureInfo.InvariantCulture, $"{bytes / 1e9:0.##} GB");
}
