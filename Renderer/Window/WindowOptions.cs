namespace PathTracing.Rendering.Window;

/// <summary>What the live window starts with (from the command line's <c>window</c> command, the default).</summary>
/// <param name="Job">The scene, already loaded, the kernel to start with, the render size and the seed: the window loads nothing itself.</param>
/// <param name="HeadlessFallback">Called, after one clear line saying why, when no window can open: renders headless to a PNG and returns the exit code.</param>
/// <param name="HeadlessOutput">The file the headless fallback writes, named in that line; null leaves it unnamed.</param>
/// <param name="ScreenshotFolder">Where the P key saves its PNG and PFM.</param>
public sealed record WindowOptions(RenderJob Job, Func<int> HeadlessFallback, string? HeadlessOutput = null, string ScreenshotFolder = ".")
{
    /// <summary>
    /// A window on <paramref name="scene"/> (a built-in scene's name or a scene file's path), loaded here once (see
    /// <see cref="RenderJob.Load"/>), starting with <paramref name="kernel"/> (null: the scene's default), for callers
    /// without a command line, such as the tests.
    /// </summary>
    public WindowOptions(string scene, string? kernel, int width, int height, uint seed, Func<int> headlessFallback,
        string? headlessOutput = null, string screenshotFolder = ".")
        : this(RenderJob.Load(scene, kernel, width, height, seed), headlessFallback, headlessOutput, screenshotFolder)
    {
    }
}
