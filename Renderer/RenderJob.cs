using PathTracing.Kernels;
using PathTracing.Scenes;

namespace PathTracing.Rendering;

/// <summary>
/// What a run renders, resolved once: the scene, loaded and prepared; the kernel it renders with; the image size;
/// the seed. The command line makes one from its options (<c>Cli/SceneSetup.cs</c>), and <c>render</c>,
/// <c>bench</c> and the window all take it, so none of them loads the scene or picks the kernel again.
/// </summary>
/// <param name="SceneArgument">The scene as it was named: a built-in scene's name or a scene file's path (for file names and messages).</param>
/// <param name="Scene">The scene, prepared.</param>
/// <param name="Kernel">The registered name of the kernel to render with.</param>
/// <param name="Width">The image's width in pixels: the one asked for, else the scene's.</param>
/// <param name="Height">The image's height in pixels.</param>
/// <param name="Seed">The seed of every random stream.</param>
public sealed record RenderJob(string SceneArgument, Scene Scene, string Kernel, int Width, int Height, uint Seed)
{
    /// <summary>
    /// The kernel a scene renders with when none is named: the scene's own (a scene file's integrator), else the registry's
    /// default; the default too when the scene's own is not in this build (the student edition, which has no `pathtracer.nee`
    /// for the `glossy` and `motion` scenes, renders them with the students' path tracer).
    /// </summary>
    public static string DefaultKernel(Scene scene) =>
        scene.DefaultKernel is { } own && KernelRegistry.Contains(own) ? own : KernelRegistry.DefaultName;

    /// <summary>
    /// The registered name of the kernel <paramref name="requested"/>, or with null of the scene's <see cref="DefaultKernel"/>;
    /// <see cref="KeyNotFoundException"/> (naming the kernels there are) for a name that is not registered.
    /// </summary>
    public static string KernelFor(Scene scene, string? requested) => KernelRegistry.Get(requested ?? DefaultKernel(scene)).Name;

    /// <summary>
    /// A job on the scene <paramref name="sceneArgument"/> (a built-in scene's name or a scene file's path), loaded and
    /// prepared here, for callers without a command line (the tests); the loader's and the registry's exceptions come out
    /// as they are. The command line resolves its own, with its messages and exit codes (<c>Cli/SceneSetup.cs</c>).
    /// </summary>
    public static RenderJob Load(string sceneArgument, string? kernel, int width, int height, uint seed)
    {
        Scene scene = SceneLibrary.Load(sceneArgument).Prepare();
        return new RenderJob(sceneArgument, scene, KernelFor(scene, kernel), width, height, seed);
    }
}
