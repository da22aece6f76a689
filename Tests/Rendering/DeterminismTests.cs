using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Scenes;

namespace PathTracing.Tests.Rendering;

/// <summary>The same scene, kernel, seed and sample count give the same bytes, whatever the number of threads.</summary>
public class DeterminismTests
{
    /// <remarks>Every kernel of the ladder on <c>lecture</c>, and next event estimation on a scene file with a sphere light, which it samples by its cone.</remarks>
    [Theory]
    [InlineData("lecture", "pathtracer")]
    [InlineData("cornell", "method1")]
    [InlineData("cornell", "method2")]
    [InlineData("lecture", "pathtracer.cosine")]
    [InlineData("lecture", "pathtracer.roulette")]
    [InlineData("lecture", "pathtracer.nee-nomis")]
    [InlineData("lecture", "pathtracer.nee")]
    [InlineData("checks/check-path.xml", "pathtracer.nee-nomis")]
    [InlineData("checks/check-path.xml", "pathtracer.nee")]
    public void One_thread_and_all_threads_render_the_same_bytes(string sceneName, string kernelName)
    {
        string file = Path.Combine(SceneLibrary.DataFolder, "mitsuba", sceneName);
        Scene scene = SceneLibrary.Load(File.Exists(file) ? file : sceneName);
        IKernel kernel = KernelRegistry.Create(kernelName, scene);
        float[] one = FrameRenderer.Render(kernel, scene.Camera, 48, 32, 8, seed: 9, maxThreads: 1).ToImage().Pixels;
        float[] all = FrameRenderer.Render(kernel, scene.Camera, 48, 32, 8, seed: 9, maxThreads: -1).ToImage().Pixels;
        float[] three = FrameRenderer.Render(kernel, scene.Camera, 48, 32, 8, seed: 9, maxThreads: 3).ToImage().Pixels;
        Assert.Equal(one, all);
        Assert.Equal(one, three);
    }

    [Fact]
    public void A_different_seed_gives_a_different_image()
    {
        Scene scene = SceneLibrary.Load("cornell");
        var kernel = new PathTracer(scene);
        float[] a = FrameRenderer.Render(kernel, scene.Camera, 16, 16, 4, seed: 1).ToImage().Pixels;
        float[] b = FrameRenderer.Render(kernel, scene.Camera, 16, 16, 4, seed: 2).ToImage().Pixels;
        Assert.NotEqual(a, b);
    }
}
