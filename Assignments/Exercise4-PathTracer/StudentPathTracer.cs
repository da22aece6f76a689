using System.Numerics;
using PathTracing.Kernels;
using static PathTracing.RTTools;

namespace PathTracing.Assignments;

/// <summary>
/// Exercise 4: the path tracer of slide 31, for diffuse surfaces: a ray that leaves the scene brings back
/// <c>Scene.Environment</c>, a ray that hits a light its emittance, and a ray that hits a diffuse surface
/// goes on in a random direction, recursively.
/// </summary>
[Kernel("student.pathtracer", "Exercise 4: your path tracer (slide 31)", Order = 13)]
public class StudentPathTracer(Scene scene) : Kernel(scene)
{
    /// <summary>
    /// Slide 31's <c>Sample(ray)</c>. <c>Scene.Intersect(ref ray)</c> finds the hit (<c>ray.Hit</c>,
    /// <c>ray.I</c>, <c>ray.N</c>), <c>Scene.GetMaterial(ray)</c> its material, <c>Scene.Emittance(ray)</c>
    /// a light's radiance. Start new rays at <c>I + R * EpsilonAt(I)</c> (the slide's EPSILON, grown with the
    /// coordinates, as the framework's kernels do; with <c>{ Time = ray.Time }</c> for a scene that moves). Recursion ends when a ray escapes or
    /// finds a light; add a depth limit (say 64) as a safety net, or Russian roulette (slide 36).
    /// </summary>
    public override Vector3 Sample(Ray ray, ref Rng rng)
    {
        throw new NotImplementedException("Exercise 4: StudentPathTracer.Sample is not written yet");
    }
}
