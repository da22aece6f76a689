using System.Numerics;
using PathTracing.Imaging;
using PathTracing.Kernels;
using PathTracing.Rendering;

namespace PathTracing.Tests.Rendering;

/// <summary>A scene with moving shapes as still pictures: each moving shape placed where it is at one instant, not moving.</summary>
internal static class Stills
{
    /// <summary><paramref name="scene"/> at <paramref name="time"/>: every <see cref="Moving"/> shape replaced by its shape moved to where it is then.</summary>
    public static Scene At(Scene scene, float time)
    {
        var still = new Scene($"{scene.Name} at {time}")
        {
            Camera = scene.Camera,
            Environment = scene.Environment,
            MaxDepth = scene.MaxDepth,
            HideEmitters = scene.HideEmitters,
        };
        foreach (SceneObject o in scene.Objects)
            still.Add(o.Shape is Moving m ? Placed(m.Shape, m.Offset(time)) : o.Shape, o.Material, o.Name);
        return still;
    }

    /// <summary>The shape moved by <paramref name="offset"/> (the shape itself for no offset, so that time 0 is the same geometry to the bit).</summary>
    private static Shape Placed(Shape shape, Vector3 offset) => offset == Vector3.Zero ? shape : shape switch
    {
        Sphere s => new Sphere(s.Center + offset, s.Radius, s.Inward),
        Box b => new Box(b.ToWorld * Matrix4x4.CreateTranslation(offset), b.Inward),
        Rectangle r => new Rectangle(r.Corner + offset, r.U, r.V),
        Triangle t => new Triangle(t.V0 + offset, t.V1 + offset, t.V2 + offset),
        Mesh mesh => mesh.Transformed(Matrix4x4.CreateTranslation(offset)),
        _ => throw new ArgumentException($"cannot place {shape}"),
    };

    /// <summary>
    /// The mean of <paramref name="count"/> still pictures of <paramref name="scene"/> at the midpoints (k + 0.5) / count of its
    /// shutter, each rendered by <paramref name="kernel"/> with <paramref name="samplesPerPixel"/> samples, and the variance of
    /// that mean per pixel: the sum of the stills' variances of their means over count^2 (they are independent renders).
    /// </summary>
    public static (Image Mean, Image VarianceOfMean) Average(Scene scene, string kernel, int count, int size, int samplesPerPixel, uint seed)
    {
        var mean = new Image(size, size);
        var variance = new Image(size, size);
        Shutter shutter = scene.Camera.Shutter;
        for (int k = 0; k < count; k++)
        {
            Scene still = At(scene, shutter.Open + shutter.Length * (k + 0.5f) / count);
            Accumulator render = FrameRenderer.Render(KernelRegistry.Create(kernel, still), still.Camera, size, size, samplesPerPixel, seed + (uint)k);
            Image m = render.ToImage(), v = render.VarianceImage();
            for (int i = 0; i < mean.Pixels.Length; i++)
            {
                mean.Pixels[i] += m.Pixels[i] / count;
                variance.Pixels[i] += v.Pixels[i] / ((float)count * count);
            }
        }
        return (mean, variance);
    }
}
