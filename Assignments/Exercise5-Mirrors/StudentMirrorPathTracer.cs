using System.Numerics;
using PathTracing.Kernels;
using static PathTracing.RTTools;

namespace PathTracing.Assignments;

/// <summary>
/// Exercise 5: the path tracer of slide 37: your Exercise 4 path tracer, and mirrors. A red mirror
/// reflects only red light; a surface that is only half reflective is a mirror for half of the paths.
/// </summary>
[Kernel("student.mirrors", "Exercise 5: your path tracer with mirrors (slide 37)", Order = 14)]
public class StudentMirrorPathTracer(Scene scene) : Kernel(scene)
{
    /// <summary>
    /// Slide 37's <c>Sample(ray)</c>. Start from your Exercise 4 code. <c>material.Reflectivity</c> is
    /// the probability that a hit reflects as a mirror (1 for <c>material.isMirror</c>; a rough metal's <c>Lobe.Glossy</c> is not this exercise's), <c>material.albedo</c>
    /// the mirror's tint, <see cref="RTTools.Reflect"/> the mirror direction.
    /// </summary>
    public override Vector3 Sample(Ray ray, ref Rng rng)
    {
        throw new NotImplementedException("Exercise 5: StudentMirrorPathTracer.Sample is not written yet");
    }
}
