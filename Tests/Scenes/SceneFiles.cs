using PathTracing.Imaging;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Scenes;

namespace PathTracing.Tests.Scenes;

/// <summary>The shared Mitsuba scene files and references, and a one-call render for the tests.</summary>
internal static class SceneFiles
{
    public static string Folder => Path.Combine(SceneLibrary.DataFolder, "mitsuba");

    public static string PathOf(string file) => Path.Combine(Folder, file);

    public static Scene Load(string file) => SceneLibrary.Load(PathOf(file));

    public static Image Reference(string file) => Pfm.Read(PathOf(file));

    /// <summary>Renders <paramref name="scene"/> at its own film size with the named kernel.</summary>
    public static Accumulator Render(Scene scene, string kernel, int samplesPerPixel, uint seed = 1) =>
        FrameRenderer.Render(KernelRegistry.Create(kernel, scene), scene.Camera, scene.DefaultWidth, scene.DefaultHeight, samplesPerPixel, seed);

    /// <summary>A scratch folder for files a test writes, removed when disposed.</summary>
    public sealed class TempFolder : IDisposable
    {
        public TempFolder()
        {
            Path = System.IO.Path.Combine(System.IO.Path.GetTempPath(), "pathtracer-scenes-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(Path);
        }

        public string Path { get; }

        /// <summary>Writes <paramref name="text"/> to a file of that name in the folder and returns its path.</summary>
        public string Write(string name, string text)
        {
            string file = System.IO.Path.Combine(Path, name);
            File.WriteAllText(file, text);
            return file;
        }

        public void Dispose()
        {
            try
            {
                Directory.Delete(Path, recursive: true);
            }
            catch (IOException)
            {
            }
        }
    }
}
