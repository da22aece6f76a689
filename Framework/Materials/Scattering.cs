using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing;

/// <summary>The new rays that leave a hit point by specular reflection and refraction (slides 37 and 38).</summary>
public static class Scattering
{
    /// <summary>The mirror ray from the hit of <paramref name="hit"/> (slide 37: <c>Ray r(I, Reflect(N))</c>).</summary>
    public static Ray Reflected(in Ray hit)
    {
        Vector3 I = hit.I, R = Reflect(hit.D, hit.N);
        // the bounce happens at the instant the ray arrived (motion blur: a moving shape is where it was then)
        return new Ray(I + R * EpsilonAt(I), R) { Time = hit.Time };
    }

    /// <summary>
    /// The ray that leaves a rough metal (slide 11: a glossy reflection samples directions around the mirror direction): the mirror
    /// ray about a random microfacet normal (<see cref="GlossyReflection.Sample"/>). <paramref name="weight"/> is what the path carries
    /// on besides the tint, 0 when the ray points into the surface; <paramref name="pdf"/> the density of its direction.
    /// </summary>
    public static Ray GlossyReflected(in Ray hit, Material material, ref Rng rng, out float weight, out float pdf)
    {
        Vector3 I = hit.I, R = GlossyReflection.Sample(hit.N, -hit.D, material.Roughness, ref rng, out weight, out pdf, material.Distribution);
        return new Ray(I + R * EpsilonAt(I), R) { Time = hit.Time }; // at the instant the ray arrived (motion blur)
    }

#if !HANDOUT
    /// <summary>
    /// The ray that leaves a smooth dielectric (slide 38): it reflects with the probability the Fresnel
    /// equations give and refracts otherwise; past the critical angle it always reflects (total internal
    /// reflection). Choosing with the Fresnel probability makes the weight of either choice one, but for
    /// the change in radiance across the surface: <paramref name="radianceScale"/> is 1 for the reflected ray and
    /// (n1 / n2)^2 for the refracted one.
    /// </summary>
    /// <remarks>
    /// The (n1 / n2)^2: a refracted beam is squeezed into a narrower cone (n1 sin theta1 = n2 sin theta2), so the
    /// radiance seen along the eye's path is 1 / 2.25 of what is behind the surface where that path enters glass
    /// of ior 1.5, and 2.25 times it where the path leaves. The slide leaves the factor out, because on a closed
    /// object (a sphere, a box, a closed mesh) a path that brings light enters and leaves, and the factors cancel;
    /// on an open one (a single pane, an open mesh) they do not, and Mitsuba 3 (its dielectric's
    /// <c>eta_ti^2</c> in radiance mode) darkens what is seen through it by that factor. So do the kernels here.
    /// </remarks>
    public static Ray ThroughDielectric(in Ray hit, Material material, ref Rng rng, out float radianceScale)
    {
        bool entering = !hit.BackFacing;
        float n1 = entering ? 1f : material.Ior, n2 = entering ? material.Ior : 1f;
        float cosI = -Vector3.Dot(hit.D, hit.N);
        float reflectance = Fresnel(cosI, n1, n2);
        Vector3 I = hit.I;
        if (rng.RandomFloat() >= reflectance && Refract(hit.D, hit.N, n1, n2, out Vector3 T))
        {
            float ratio = n1 / n2;
            radianceScale = ratio * ratio;
            // refracted or reflected, the new ray leaves at the instant the ray arrived (motion blur)
            return new Ray(I + T * EpsilonAt(I), T) { Time = hit.Time };
        }
        radianceScale = 1f;
        Vector3 R = Reflect(hit.D, hit.N);
        return new Ray(I + R * EpsilonAt(I), R) { Time = hit.Time };
    }
#endif
}
