namespace PathTracing.Rendering.Window;

/// <summary>What the live window starts with (from the command line's <c>window</c> command, the default).</summary>
/// <param name="Scene">A built-in scene name or a scene file path.</param>
/// <param name="Kernel">A registered kernel name, or null for the scene's default.</param>
/// <param name="Width">Window width in pixels.</param>
/// <param name="Height">Window height in pixels.</param>
/// <param name="Seed">The render seed.</param>
/// <param name="HeadlessFallback">Called, after one clear line saying why, when no window can open: renders headless to a PNG and returns the exit code.</param>
/// <param name="HeadlessOutput">The file the headless fallback writes, named in that line; null leaves it unnamed.</param>
/// <param name="ScreenshotFolder">Where the P key saves its PNG and PFM.</param>
public sealed record WindowOptions(string Scene, string? Kernel, int Width, int Height, uint Seed, Func<int> HeadlessFallback,
    string? HeadlessOutput = null, string ScreenshotFolder = ".");
