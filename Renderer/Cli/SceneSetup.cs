using PathTracing.Kernels;
using PathTracing.Scenes;

namespace PathTracing.Rendering.Cli;

/// <summary>
/// From the command line's names to a scene and a kernel: <see cref="Resolve"/> loads the scene (a built-in name or
/// a file) and picks the kernel (the one named, else the scene's, else the registry's default) once, into the
/// <see cref="RenderJob"/> every command takes; <see cref="CreateKernel"/> makes the kernel. Failures become
/// <see cref="CliException"/>s with the exit code that tells them apart.
/// </summary>
internal static class SceneSetup
{
    /// <summary>
    /// The job the command line asks for: the scene <paramref name="nameOrPath"/> loaded and prepared (see
    /// <see cref="LoadScene"/>), the kernel <paramref name="kernel"/> or the scene's (exit 2 for a name not
    /// registered), the <paramref name="size"/> asked for or the scene's, and the seed.
    /// </summary>
    public static RenderJob Resolve(string nameOrPath, string? kernel, ImageSize? size, uint seed, TextWriter warnings)
    {
        Scene scene = LoadScene(nameOrPath, warnings);
        string kernelName = KernelName(scene, kernel);
        ImageSize chosen = size ?? new ImageSize(scene.DefaultWidth, scene.DefaultHeight);
        return new RenderJob(nameOrPath, scene, kernelName, chosen.Width, chosen.Height, seed);
    }

    /// <summary>
    /// The scene of that name or file; a name that is neither is a usage error (exit 2), an error in a
    /// scene file (exit 3) prints as "file:line: problem". The loader's warnings (harmless attributes it
    /// ignores) go to <paramref name="warnings"/>, one line each.
    /// </summary>
    internal static Scene LoadScene(string nameOrPath, TextWriter warnings)
    {
        if (!IsBuiltIn(nameOrPath) && !File.Exists(nameOrPath))
            throw new CliException(ExitCodes.Usage,
                $"--scene: '{nameOrPath}' is neither a built-in scene nor a file; built-in scenes: {string.Join(", ", SceneLibrary.BuiltIn.Select(s => s.Name))}" +
                " (see 'PathTracing.Renderer list'), or the path of a Mitsuba 3 scene file (.xml)");
        Scene scene;
        try
        {
            scene = SceneLibrary.Load(nameOrPath);
        }
        catch (SceneLoadException e)
        {
            throw new CliException(ExitCodes.Scene, e.Message, e);
        }
        try
        {
            foreach (string warning in scene.Warnings) warnings.WriteLine($"warning: {warning}");
            // Building the BVH and the light list is where a scene that loaded can still be wrong (an infinite light).
            return scene.Prepare();
        }
        catch (Exception e) when (e is InvalidOperationException or ArgumentException)
        {
            throw new CliException(ExitCodes.Scene, $"{SceneLabel(nameOrPath)}: {e.Message}", e);
        }
    }

    /// <summary>
    /// Gives the scene's camera the lens asked for (<c>--aperture</c>, <c>--focus-distance</c>), keeping what is not given;
    /// a focus distance for a pinhole, which nothing would show, gets a warning.
    /// </summary>
    public static void SetLens(Scene scene, float? apertureRadius, float? focusDistance, TextWriter warnings)
    {
        if (apertureRadius is null && focusDistance is null) return;
        Camera camera = scene.Camera;
        // a lens opened on a pinhole without a distance focuses on what the middle of the picture shows
        float focus = focusDistance ?? (camera.ApertureRadius == 0 && apertureRadius > 0 ? Autofocus.AtCentre(scene, camera) : null) ?? camera.FocusDistance;
        scene.Camera = camera.WithLens(apertureRadius ?? camera.ApertureRadius, focus);
        if (scene.Camera.ApertureRadius == 0 && focusDistance is not null)
            warnings.WriteLine("warning: --focus-distance does nothing through a pinhole: give --aperture too for depth of field");
    }

    /// <summary>The registered name of the kernel to use: <paramref name="requested"/>, else the scene's (<see cref="RenderJob.KernelFor"/>).</summary>
    private static string KernelName(Scene scene, string? requested)
    {
        try
        {
            return RenderJob.KernelFor(scene, requested);
        }
        catch (KeyNotFoundException e)
        {
            throw new CliException(ExitCodes.Usage, $"--kernel: {e.Message}", e);
        }
    }

    /// <summary>Makes the kernel named <paramref name="name"/> (a job's, already checked by <see cref="Resolve"/>) for <paramref name="scene"/>.</summary>
    public static IKernel CreateKernel(string name, Scene scene)
    {
        try
        {
            return KernelRegistry.Create(name, scene);
        }
        catch (Exception e) when (e is not OutOfMemoryException)
        {
            throw new CliException(ExitCodes.Unexpected, $"kernel '{name}' could not be made for scene '{scene.Name}': {e.GetType().Name}: {e.Message}", e);
        }
    }

    /// <summary>Whether <paramref name="nameOrPath"/> names a built-in scene (not a file).</summary>
    public static bool IsBuiltIn(string nameOrPath) =>
        SceneLibrary.BuiltIn.Any(s => string.Equals(s.Name, nameOrPath, StringComparison.OrdinalIgnoreCase));

    /// <summary>A short name for a scene argument, for file names and messages: the built-in name, or a file's name without folder and extension.</summary>
    public static string SceneLabel(string nameOrPath)
    {
        if (IsBuiltIn(nameOrPath))
            return nameOrPath.ToLowerInvariant();
        string name = Path.GetFileNameWithoutExtension(nameOrPath);
        return name.Length > 0 ? name : "scene";
    }
}
