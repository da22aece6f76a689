namespace PathTracing.Kernels;

/// <summary>
/// Next event estimation's light sample, which <see cref="NextEventNoMisPathTracer"/> and <see cref="NextEventPathTracer"/>
/// share: slide 22's first lines (<see cref="Method2.VisibleLight"/>), and the density per unit solid angle with which the
/// point's direction was picked (<see cref="Scene.LightPdf(float, float, float)"/>), by which the estimate is divided.
/// </summary>
public static class NextEventEstimation
{
    /// <summary>
    /// A random point on a random light that the hit of <paramref name="ray"/> sees (see <see cref="Method2.VisibleLight"/>), and
    /// its density <paramref name="lightPdf"/> per unit solid angle; false when it is not seen, or has no finite estimate.
    /// </summary>
    public static bool VisibleLight(Scene scene, in Ray ray, ref Rng rng, out LightSample light, out float lightPdf)
    {
        lightPdf = 0;
        if (!Method2.VisibleLight(scene, ray, ref rng, out light)) return false;
        lightPdf = scene.LightPdf(light.dist, light.LIGHTAREA, light.cos_o);
        // a light point closer than 1e-19 (its squared distance below float's range) has no finite estimate: none
        return lightPdf > 0;
    }
}
