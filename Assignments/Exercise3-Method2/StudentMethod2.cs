using System.Numerics;
using PathTracing.Kernels;
using static PathTracing.RTTools;

namespace PathTracing.Assignments;

/// <summary>
/// Exercise 3: Method 2 (slides 17-20, listing on slide 22), direct light by sampling the area of the
/// lights. The framework's <see cref="Method2"/> does the rest (the first hit, mirrors, glass, and the
/// uniform sky, which has no area to sample); you write the light sampling.
/// </summary>
[Kernel("student.method2", "Exercise 3: your Method 2 (slide 22)", Order = 12)]
public class StudentMethod2(Scene scene) : Method2(scene)
{
    /// <summary>
    /// One estimate of the light reflected towards the eye at the diffuse hit of <paramref name="ray"/>
    /// from a random point on a random light: slide 22's listing. <c>Scene.RandomPointOnLight(ref rng)</c>
    /// gives the point <c>P</c>, its <c>lightNormal</c>, <c>LIGHTAREA</c> and <c>lightColor</c>;
    /// <c>Scene.lightCount</c> is the number of lights; <c>Scene.IsOccluded(r)</c> traces a shadow ray.
    /// </summary>
    protected override Vector3 AreaLight(in Ray ray, Material material, ref Rng rng)
    {
        throw new NotImplementedException("Exercise 3: StudentMethod2.AreaLight is not written yet");
    }
}
