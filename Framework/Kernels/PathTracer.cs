using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Kernels;

/// <summary>
/// The path tracer of slides 31, 37 and 38, recursive as on the slides: a ray that leaves the scene
/// brings back the environment (black on the slides), a ray that hits a light its emittance; otherwise
/// the path goes on, as a mirror, through glass, or in a random diffuse direction.
/// </summary>
/// <remarks>
/// Unbiased at any depth: instead of a depth cap, each hit absorbs the path with probability
/// 1 - albedo (slide 36's particle view; Russian roulette) and a surviving path's weight is divided
/// by its survival probability. <see cref="MaxDepth"/> only guards against paths trapped for ever
/// between perfect mirrors or inside glass. A scene may set a shorter <see cref="Scene.MaxDepth"/>
/// (a Mitsuba file's <c>max_depth</c>); then the image leaves out the longer paths, as Mitsuba's does.
/// </remarks>
[Kernel("pathtracer", "Path tracer (slides 31, 37, 38): diffuse, mirrors, glass; recursive", Order = 3)]
public class PathTracer(Scene scene) : Kernel(scene)
{
    /// <summary>A safety limit far beyond any path the Russian roulette lets live in a normal scene.</summary>
    public const int MaxDepth = 128;

    /// <remarks>A scene's <see cref="Scene.MaxDepth"/> of 0 allows no path at all, and the image is black, as in Mitsuba.</remarks>
    public override Vector3 Sample(Ray ray, ref Rng rng) => Scene.MaxDepth == 0 ? BLACK : Sample(ref ray, ref rng, 0);

    /// <summary>True when a path that has bounced <paramref name="depth"/> times may bounce once more under <see cref="Scene.MaxDepth"/>.</summary>
    /// <remarks>A path with d bounces has d + 1 segments; its next light is found at d + 2.</remarks>
    protected bool Continues(int depth) => Scene.MaxDepth < 0 || depth + 2 <= Scene.MaxDepth;

    /// <summary>The slides' <c>Sample(ray)</c> at a given depth of the path.</summary>
    /// <remarks>
    /// The slides' <c>Ray</c> is a class, passed by reference; this one is a 64-byte struct, passed by
    /// <c>ref</c> for the same reason. A copy (by value) is made with 16-byte moves that each read several
    /// of the smaller writes that built the ray; a processor cannot hand such writes straight on to the read,
    /// which waits until they reach the cache, once per bounce: 12% of the path tracer's time on cornell.
    /// </remarks>
    [System.Runtime.CompilerServices.MethodImpl(System.Runtime.CompilerServices.MethodImplOptions.AggressiveInlining)]
    protected Vector3 Sample(ref Ray ray, ref Rng rng, int depth)
    {
        // trace ray
        Scene.Intersect(ref ray);
        // terminate if ray left the scene
        if (!ray.Hit) return Scene.Environment;
        Material material = Scene.GetMaterial(ray);
        // terminate if we hit a light source
        if (material.isLight)
        {
            if (!material.Reflects) return Scene.Emittance(ray);
            // a light that also reflects (a scene file's light with a bsdf, as Mitsuba has them) adds what it emits
            return Scene.Emittance(ray) + Scatter(ref ray, material, ref rng, depth);
        }
        return Scatter(ref ray, material, ref rng, depth);
    }

    /// <summary>
    /// The rest of the slides' <c>Sample</c>: what the surface the ray hit sends back along it, by Russian roulette
    /// and one bounce. (Its calls of <c>Sample</c> are inlined: one call per bounce, as in one method.)
    /// </summary>
    private Vector3 Scatter(ref Ray ray, Material material, ref Rng rng, int depth)
    {
        // a path may go on only while the next vertex keeps it within the scene's depth (Mitsuba's max_depth)
        if (depth >= MaxDepth || !Continues(depth)) return BLACK;
        // absorb the particle with probability 1 - albedo (slide 36); survivors carry 1 / survival more
        float survival = MathF.Min(1f, MaxComponent(material.albedo));
        if (rng.RandomFloat() >= survival) return BLACK;
        // surface interaction
        switch (material.ChooseLobe(rng.RandomFloat()))
        {
            case Lobe.Mirror:
                if (ray.BackFacing && !material.TwoSided) return BLACK;
                // continue in fixed direction
                Ray reflected = Scattering.Reflected(ray);
                return material.albedo / survival * Sample(ref reflected, ref rng, depth + 1);
            case Lobe.Dielectric:
                Ray through = Scattering.ThroughDielectric(ray, material, ref rng, out float crossing);
                return material.albedo * (crossing / survival) * Sample(ref through, ref rng, depth + 1);
        }
        if (ray.BackFacing && !material.TwoSided) return BLACK;
        // continue in random direction
        Vector3 I = ray.I;
        Vector3 R = DiffuseReflection(ray.N, ref rng);
        Ray newRay = new Ray(I + R * EpsilonAt(I), R);
        // update throughput
        Vector3 BRDF = material.albedo / PI;
        // The slide's Ei = Sample(newRay) * dot(N, R) and PI * 2 * BRDF * Ei, with every factor but the
        // recursive Sample multiplied before the call: on the way back up the recursion each level then
        // waits for one product, not for a dot product, two products and a division.
        Vector3 weight = PI * 2.0f * BRDF * Vector3.Dot(ray.N, R) / survival;
        return weight * Sample(ref newRay, ref rng, depth + 1); // weight * radiance along R: the irradiance term
    }
}
