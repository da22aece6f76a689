using PathTracing.Imaging;
using SixLabors.ImageSharp;
using SixLabors.ImageSharp.PixelFormats;

namespace PathTracing.Rendering.Window;

/// <summary>
/// <c>PATHTRACER_WINDOW_CAPTURE=file.png</c>: the window writes what it drew (the back buffer, read before
/// each swap) to that file about twice a second, each time complete or not at all. It is how a test sees a
/// window it cannot read from outside: a Windows build under Wine draws OpenTK's GL child window off screen,
/// so an X screenshot of it is black (docs/WINDOW.md).
/// </summary>
internal sealed class WindowCapture(string path)
{
    public const string Variable = "PATHTRACER_WINDOW_CAPTURE";

    private long next;

    /// <summary>The capture the environment asks for, or null.</summary>
    public static WindowCapture? FromEnvironment() =>
        Environment.GetEnvironmentVariable(Variable) is { Length: > 0 } path ? new WindowCapture(Path.GetFullPath(path)) : null;

    /// <summary>True when it is time for another capture.</summary>
    public bool Due => System.Diagnostics.Stopwatch.GetTimestamp() >= next;

    /// <summary>Writes <paramref name="rgba"/> (rows from the top) as the capture file.</summary>
    public void Write(byte[] rgba, int width, int height)
    {
        next = System.Diagnostics.Stopwatch.GetTimestamp() + System.Diagnostics.Stopwatch.Frequency / 2;
        using var image = SixLabors.ImageSharp.Image.LoadPixelData<Rgba32>(rgba, width, height);
        AtomicFile.Write(path, stream => image.SaveAsPng(stream));
    }
}
