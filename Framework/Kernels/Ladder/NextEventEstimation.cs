namespace PathTracing.Kernels;

/// <summary>
/// Next event estimation's light sample, which <see cref="NextEventNoMisPathTracer"/> and <see cref="NextEventPathTracer"/>
/// share: a point picked for the surface point it lights (<see cref="Scene.RandomPointOnLight(System.Numerics.Vector3, ref Rng)"/>:
/// on a sphere light by the cone the sphere subtends, on any other by area), slide 22's lines up to the shadow ray
/// (<see cref="Method2.VisibleLight(Scene, in Ray, in LightPoint, out LightSample)"/>), and the density per unit solid angle with
/// which the point's direction was picked (<see cref="Scene.LightPdf(System.Numerics.Vector3, in LightPoint, float, float)"/>), by
/// which the estimate is divided.
/// </summary>
public static class NextEventEstimation
{
    /// <summary>
    /// A random point on a random light that the hit of <paramref name="ray"/> sees, and its density <paramref name="lightPdf"/>
    /// per unit solid angle; false when it is not seen, or has no finite estimate.
    /// </summary>
    public static bool VisibleLight(Scene scene, in Ray ray, ref Rng rng, out LightSample light, out float lightPdf)
    {
        lightPdf = 0;
        LightPoint point = scene.RandomPointOnLight(ray.I, ref rng);
        if (!Method2.VisibleLight(scene, ray, point, out light)) return false;
        lightPdf = scene.LightPdf(ray.I, point, light.dist, light.cos_o);
        // a light point closer than 1e-19 (its squared distance below float's range) has no finite estimate: none
        return lightPdf > 0;
    }
}
