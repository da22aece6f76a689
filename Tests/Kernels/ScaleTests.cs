using System.Numerics;
using PathTracing.Kernels;
using PathTracing.Rendering;

namespace PathTracing.Tests.Kernels;

/// <summary>
/// Radiance does not depend on the units a scene is built in: a floor under a light, built in metres or 3000 times
/// larger (the original Cornell box is 555 units across, in millimetres), is the same picture. A ray offset that does
/// not grow with the coordinates (<see cref="RTTools.EpsilonAt"/>) lets rays leaving the floor far from the origin hit
/// it again, and the large scene came out with dark bands and half its light.
/// </summary>
public class ScaleTests
{
    private const int Width = 32, Height = 24, Spp = 16;

    [Theory]
    [InlineData("method1")]
    [InlineData("method2")]
    [InlineData("pathtracer")]
    [InlineData("pathtracer.iterative")]
    [InlineData("pathtracer.nee")]
    public void A_scene_built_thousands_of_times_larger_renders_the_same(string kernelName)
    {
        Accumulator small = Render(kernelName, 1), large = Render(kernelName, 3000);
        // The same seed draws the same points in both scenes, so the two images differ only by rounding, far less
        // than their noise; the test is that their means agree within 4 standard errors of their difference.
        double difference = 0, variance = 0;
        for (int y = 0; y < Height; y++)
        {
            for (int x = 0; x < Width; x++)
            {
                difference += large.Average(x, y).X - small.Average(x, y).X;
                variance += small.VarianceOfMean(x, y).X + large.VarianceOfMean(x, y).X;
            }
        }
        double z = difference / Math.Sqrt(variance);
        Assert.True(Math.Abs(z) < 4, $"{kernelName}: the scene at 3000 times the size differs from it at size 1 by {z:F1} standard errors (mean difference {difference / (Width * Height):F4} a pixel)");
    }

    /// <summary>
    /// A diffuse floor 4 wide with a light 1.6 wide above it, seen from 3 away, turned about an oblique axis (so that no
    /// surface lies in a plane of constant coordinate, where hit points come out exact) and moved away from the origin by
    /// (2, 1, -3): every length times <paramref name="scale"/>.
    /// </summary>
    private static Accumulator Render(string kernelName, float scale)
    {
        var turn = Matrix4x4.CreateFromAxisAngle(Vector3.Normalize(new Vector3(1, 2, 3)), 0.7f);
        Vector3 At(float x, float y, float z) => (Vector3.Transform(new Vector3(x, y, z), turn) + new Vector3(2, 1, -3)) * scale;
        Vector3 Edge(float x, float y, float z) => Vector3.TransformNormal(new Vector3(x, y, z), turn) * scale;
        var scene = new Scene($"floor under a light at scale {scale}")
        {
            Camera = new Camera(At(0, 1.2f, 3), At(0, 0, -0.5f), Vector3.TransformNormal(Vector3.UnitY, turn), 60, FovAxis.X),
        };
        scene.Add(new Rectangle(At(-2, 0, -2), Edge(0, 0, 4), Edge(4, 0, 0)), Material.Diffuse(new Vector3(0.7f)), "floor");
        scene.Add(new Rectangle(At(-0.8f, 1.5f, -1.3f), Edge(1.6f, 0, 0), Edge(0, 0, 1.6f)), Material.Light(new Vector3(4)), "light");
        return FrameRenderer.Render(KernelRegistry.Create(kernelName, scene), scene.Camera, Width, Height, Spp, seed: 11);
    }
}
