using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// The exact radiance along a ray in a scene of glass, mirrors and lights only: every path's branches followed at once, each
/// with its weight (reflection R, refraction 1 - R by the Fresnel equations, a mirror its tint), to the lights, the sky or
/// black. That is what slide 38's estimator, which picks one branch at random with those probabilities, converges to.
/// The weight of a refracted path is 1, as on the slide: through a closed glass object the (n1 / n2)^2 of entering and of
/// leaving cancel.
/// </summary>
public static class SpecularPaths
{
    /// <summary>
    /// How glass weighs its two branches, for (cos(theta_i), n1, n2): what the estimator converges to when it picks reflection
    /// with some probability and weights the pick somehow; and whether a path past the critical angle reflects, or is lost.
    /// </summary>
    public sealed record Optics(Func<float, float, float, (float Reflected, float Refracted)> Branches, bool ReflectsTotally = true)
    {
        /// <summary>The Fresnel equations, and total internal reflection: the slide's (reflected R, refracted 1 - R).</summary>
        public static Optics Fresnel { get; } = new((c, n1, n2) => (RTTools.Fresnel(c, n1, n2), 1 - RTTools.Fresnel(c, n1, n2)));

        /// <summary>The Fresnel equations, but a path that meets the critical angle is lost (its direction NaN, or zero).</summary>
        public static Optics WithoutTotalInternalReflection { get; } = Fresnel with { ReflectsTotally = false };

        /// <summary>Always refracted, where a refracted ray exists.</summary>
        public static Optics AlwaysRefracts { get; } = new((_, _, _) => (0, 1));

        /// <summary>Chosen with the Fresnel probability and weighted by it again: R^2 and (1 - R)^2.</summary>
        public static Optics WeightedTwice { get; } = new((c, n1, n2) => (MathF.Pow(RTTools.Fresnel(c, n1, n2), 2), MathF.Pow(1 - RTTools.Fresnel(c, n1, n2), 2)));

        /// <summary>Chosen 50/50 and weighted as if chosen by Fresnel (not at all): 1/2 and 1/2.</summary>
        public static Optics HalfHalf { get; } = new((_, _, _) => (0.5f, 0.5f));
    }

    /// <summary>Paths whose weight falls below this are left out: an error of 1e-7 of the light, far below the graders' tolerance.</summary>
    public const double SmallestWeight = 1e-7;

    public static Vector3 Radiance(Scene scene, Ray ray, Optics optics) => Trace(scene.Prepare(), ray, optics, 1, 0);

    /// <summary>True when the path of <paramref name="ray"/> with the largest weight meets glass past the critical angle.</summary>
    public static bool MainPathReflectsTotally(Scene scene, Ray ray)
    {
        scene = scene.Prepare();
        for (int depth = 0; depth < 32; depth++)
        {
            scene.Intersect(ref ray);
            if (!ray.Hit) return false;
            Material material = scene.GetMaterial(ray);
            if (material.isLight || material.Refractivity < 1) return false;
            (float n1, float n2) = Indices(ray, material);
            if (!Refract(ray.D, ray.N, n1, n2, out Vector3 T)) return true;
            float R = RTTools.Fresnel(-Vector3.Dot(ray.D, ray.N), n1, n2);
            ray = R > 0.5f ? Scattering.Reflected(ray) : new Ray(ray.I + T * EpsilonAt(ray.I), T);
        }
        return false;
    }

    private static (float N1, float N2) Indices(in Ray hit, Material material) => hit.BackFacing ? (material.Ior, 1f) : (1f, material.Ior);

    private static Vector3 Trace(Scene scene, Ray ray, Optics optics, double weight, int depth)
    {
        if (weight < SmallestWeight || depth > 200) return Vector3.Zero;
        scene.Intersect(ref ray);
        if (!ray.Hit) return scene.Environment;
        Material material = scene.GetMaterial(ray);
        if (material.isLight) return scene.Emittance(ray);
        Ray reflected = Scattering.Reflected(ray);
        if (material.isMirror) return material.albedo * Trace(scene, reflected, optics, weight * MaxComponent(material.albedo), depth + 1);
        if (material.Refractivity < 1)
            throw new InvalidOperationException($"{scene.Name}: {material.Name} is neither glass, a mirror nor a light: no exact value by {nameof(SpecularPaths)}");
        (float n1, float n2) = Indices(ray, material);
        if (!Refract(ray.D, ray.N, n1, n2, out Vector3 T))
            return optics.ReflectsTotally ? material.albedo * Trace(scene, reflected, optics, weight, depth + 1) : Vector3.Zero;
        (float wR, float wT) = optics.Branches(-Vector3.Dot(ray.D, ray.N), n1, n2);
        var refracted = new Ray(ray.I + T * EpsilonAt(ray.I), T);
        return material.albedo * (wR * Trace(scene, reflected, optics, weight * wR, depth + 1) +
            wT * Trace(scene, refracted, optics, weight * wT, depth + 1));
    }
}
