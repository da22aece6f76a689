using System.Numerics;
using PathTracing.Kernels;
using static PathTracing.RTTools;

namespace PathTracing.Assignments;

/// <summary>
/// Exercise 6: the path tracer of slide 38: your Exercise 5 path tracer, and glass. At a dielectric a
/// path either reflects or refracts, choosing with the probability the Fresnel equations give.
/// </summary>
[Kernel("student.glass", "Exercise 6: your path tracer with glass (slide 38)", Order = 15)]
public class StudentGlassPathTracer(Scene scene) : Kernel(scene)
{
    /// <summary>
    /// Slide 38's <c>Sample(ray)</c>. Start from your Exercise 5 code. <c>material.Refractivity</c> is the
    /// probability of a dielectric interaction, <c>material.Ior</c> the glass's index of refraction (outside
    /// is air, 1), <c>ray.BackFacing</c> tells a ray leaving the glass from one entering it.
    /// <see cref="RTTools.Fresnel"/> and <see cref="RTTools.Refract"/> do the optics.
    /// </summary>
    public override Vector3 Sample(Ray ray, ref Rng rng)
    {
        throw new NotImplementedException("Exercise 6: StudentGlassPathTracer.Sample is not written yet");
    }
}
