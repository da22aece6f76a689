using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing;

/// <summary>The new rays that leave a hit point by specular reflection and refraction (slides 37 and 38).</summary>
public static class Scattering
{
    /// <summary>The mirror ray from the hit of <paramref name="hit"/> (slide 37: <c>Ray r(I, Reflect(N))</c>).</summary>
    public static Ray Reflected(in Ray hit)
    {
        Vector3 R = Reflect(hit.D, hit.N);
        return new Ray(hit.I + R * EPSILON, R);
    }

    /// <summary>
    /// The ray that leaves a smooth dielectric (slide 38): it reflects with the probability the Fresnel
    /// equations give and refracts otherwise; past the critical angle it always reflects (total internal
    /// reflection). Choosing with the Fresnel probability makes the weight of either choice one.
    /// </summary>
    /// <remarks>
    /// Radiance crossing into a denser medium is also scaled by (n1 / n2)^2; that factor is left out, as
    /// in the lecture, because a path that enters a closed object leaves it again and the factors cancel.
    /// </remarks>
    public static Ray ThroughDielectric(in Ray hit, Material material, ref Rng rng)
    {
        bool entering = !hit.backFacing;
        float n1 = entering ? 1f : material.ior, n2 = entering ? material.ior : 1f;
        float cosI = -Vector3.Dot(hit.D, hit.N);
        float reflectance = Fresnel(cosI, n1, n2);
        Vector3 I = hit.I;
        if (rng.RandomFloat() >= reflectance && Refract(hit.D, hit.N, n1, n2, out Vector3 T))
            return new Ray(I + T * EPSILON, T);
        Vector3 R = Reflect(hit.D, hit.N);
        return new Ray(I + R * EPSILON, R);
    }
}
