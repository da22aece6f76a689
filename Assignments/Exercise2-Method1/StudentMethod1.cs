using System.Numerics;
using PathTracing.Kernels;
using static PathTracing.RTTools;

namespace PathTracing.Assignments;

/// <summary>
/// Exercise 2: Method 1 (slides 13-16, listing on slide 21), direct light by sampling the hemisphere
/// uniformly. The base class traces the primary ray, returns the light's emittance when it sees a light
/// and handles mirrors and glass; you write what happens at a diffuse hit.
/// </summary>
[Kernel("student.method1", "Exercise 2: your Method 1 (slide 21)", Order = 11)]
public class StudentMethod1(Scene scene) : DirectLightKernel(scene)
{
    /// <summary>
    /// One estimate of the light arriving at the diffuse hit of <paramref name="ray"/> straight from a
    /// light, reflected towards the eye: slide 21's listing. <c>ray.I</c> is the hit point, <c>ray.N</c>
    /// its normal, <c>material.diffuse</c> its albedo. Use <see cref="RTTools.DiffuseReflection"/> (or
    /// your own from Exercise 1) for the direction, <c>Scene.Intersect(ref r)</c> to trace it, and
    /// <c>Scene.Emittance(r)</c> for what it found (a light's colour, the sky, or black).
    /// </summary>
    protected override Vector3 DirectLight(in Ray ray, Material material, ref Rng rng)
    {
        throw new NotImplementedException("Exercise 2: StudentMethod1.DirectLight is not written yet");
    }
}
