using System.Numerics;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Scenes.BuiltIn;

namespace PathTracing.Tests.Kernels;

/// <summary>
/// The white furnace (furnace.xml, rebuilt as the built-in <c>furnace</c>): a convex diffuse sphere of
/// albedo 0.5 under uniform light 1 reflects exactly 0.5 everywhere, and every ray that misses it sees
/// exactly 1. Any kernel that creates or loses energy fails here.
/// </summary>
public class FurnaceTests
{
    private const int Size = 48;

    [Theory]
    [InlineData("pathtracer", 128)]
    [InlineData("pathtracer.iterative", 128)]
    [InlineData("pathtracer.nee", 128)]
    [InlineData("method1", 128)]
    [InlineData("method2", 128)]
    public void Kernel_gives_half_on_the_sphere_and_one_elsewhere(string kernelName, int spp)
    {
        Scene scene = Furnace.Create();
        IKernel kernel = KernelRegistry.Create(kernelName, scene);
        Accumulator image = FrameRenderer.Render(kernel, scene.Camera, Size, Size, spp, seed: 7);
        bool[,] inside = Coverage(scene, out bool[,] outside);

        double sum = 0, variance = 0;
        int count = 0;
        double worst = 0;
        for (int y = 0; y < Size; y++)
        {
            for (int x = 0; x < Size; x++)
            {
                Vector3 mean = image.Average(x, y);
                if (outside[x, y])
                {
                    // A ray that misses sees the environment: exactly 1, no noise.
                    Assert.Equal(Vector3.One, mean);
                }
                else if (inside[x, y])
                {
                    Vector3 v = image.VarianceOfMean(x, y);
                    double z = (mean.X - Furnace.Albedo) / Math.Sqrt(v.X + 1e-12);
                    worst = Math.Max(worst, Math.Abs(z));
                    sum += mean.X;
                    variance += v.X;
                    count++;
                }
            }
        }
        Assert.True(count > Size * Size / 4, "the sphere covers a good part of the image");
        // Pooled over the sphere: the mean of all sphere pixels is 0.5 within 4 standard errors.
        double pooled = sum / count, pooledZ = (pooled - Furnace.Albedo) / Math.Sqrt(variance / ((double)count * count) + 1e-14);
        Assert.True(Math.Abs(pooledZ) < 4, $"{kernelName}: sphere mean {pooled:F5} is {pooledZ:F1} standard errors from 0.5");
        // Each pixel: with about 600 pixels, |z| >= 5 happens by chance with probability 600 * 6e-7.
        Assert.True(worst < 5, $"{kernelName}: a sphere pixel is {worst:F1} standard errors from 0.5");
    }

    [Fact]
    public void A_kernel_that_forgets_the_cosine_fails_the_furnace()
    {
        Scene scene = Furnace.Create();
        Accumulator image = FrameRenderer.Render(new Method1WithoutCosine(scene), scene.Camera, Size, Size, 64, seed: 7);
        Vector3 center = image.Average(Size / 2, Size / 2);
        // Without cos(theta_i) the hemisphere estimator returns 2 * 0.5 = 1 instead of 0.5.
        Assert.True(Math.Abs(center.X - 1.0) < 0.05, $"expected about 1, got {center.X}");
    }

    /// <summary>Marks the pixels whose whole area sees the sphere and those whose whole area misses it.</summary>
    private static bool[,] Coverage(Scene scene, out bool[,] outside)
    {
        scene.Prepare();
        CameraView view = scene.Camera.ForImage(Size, Size);
        var inside = new bool[Size, Size];
        outside = new bool[Size, Size];
        for (int y = 0; y < Size; y++)
        {
            for (int x = 0; x < Size; x++)
            {
                int hits = 0;
                for (int c = 0; c < 4; c++)
                {
                    Ray ray = view.Generate(x + (c & 1), y + (c >> 1));
                    scene.Intersect(ref ray);
                    if (ray.Hit) hits++;
                }
                // A convex outline: all four corners on the sphere put the whole pixel on it (one pixel of margin for the outline's curvature).
                inside[x, y] = hits == 4;
                outside[x, y] = hits == 0;
            }
        }
        var shrunk = new bool[Size, Size];
        var grown = new bool[Size, Size];
        for (int y = 1; y < Size - 1; y++)
            for (int x = 1; x < Size - 1; x++)
            {
                shrunk[x, y] = inside[x, y] && inside[x - 1, y] && inside[x + 1, y] && inside[x, y - 1] && inside[x, y + 1];
                grown[x, y] = outside[x, y] && outside[x - 1, y] && outside[x + 1, y] && outside[x, y - 1] && outside[x, y + 1];
            }
        outside = grown;
        return shrunk;
    }
}
