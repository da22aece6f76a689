// handout: framework
using System.Numerics;

namespace PathTracing.Kernels;

/// <summary>
/// A rendering kernel: what one sample of one pixel does. It has one method, shaped like the slides'
/// <c>Color Sample(Ray ray)</c>: given a primary ray, return an estimate of the radiance arriving
/// along it. Averaging many samples converges to the pixel's value.
/// </summary>
/// <remarks>
/// The slides' signature plus the pixel's random stream, passed by <c>ref</c> so that a render is
/// deterministic whatever the number of threads.
/// </remarks>
public interface IKernel
{
    /// <summary>The scene this kernel renders.</summary>
    Scene Scene { get; }

    /// <summary>One estimate of the radiance arriving along <paramref name="ray"/> (the slides' <c>Sample(ray)</c>).</summary>
    Vector3 Sample(Ray ray, ref Rng rng);
}

/// <summary>
/// A convenient base for kernels: it holds the scene, prepared for tracing, as <see cref="Scene"/>,
/// so kernel code says <c>Scene.Intersect(ref ray)</c> as the slides do.
/// </summary>
public abstract class Kernel : IKernel
{
    protected Kernel(Scene scene) => Scene = scene.Prepare();

    public Scene Scene { get; }

    public abstract Vector3 Sample(Ray ray, ref Rng rng);
}

/// <summary>Names a kernel for the registry: the window, the command line, the tests and the graders find it by this name.</summary>
[AttributeUsage(AttributeTargets.Class, Inherited = false)]
public sealed class KernelAttribute(string name, string description) : Attribute
{
    public string Name { get; } = name;
    public string Description { get; } = description;
    /// <summary>Order in the window's number keys and in listings; lower first.</summary>
    public int Order { get; init; } = 100;
}
