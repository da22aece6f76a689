using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing;

/// <summary>Which microfacet distribution a rough metal's normals follow (Mitsuba's <c>roughconductor</c> <c>distribution</c>).</summary>
public enum MicrofacetDistribution
{
    /// <summary>GGX (Trowbridge-Reitz, <see cref="PathTracing.Ggx"/>): a long tail, a glow around the highlight; drawn by the normals the eye sees.</summary>
    Ggx,
    /// <summary>Beckmann's (<see cref="PathTracing.Beckmann"/>), Mitsuba's default: Gaussian slopes; drawn by all the normals, D(m) cos(theta_m).</summary>
    Beckmann,
}

/// <summary>
/// Glossy reflection (slide 11: "glossy reflections: sample directions in a cone"): a rough metal, Mitsuba's
/// <c>roughconductor</c> with a microfacet distribution (<see cref="Ggx"/> unless told <see cref="Beckmann"/>) and a tint for
/// its Fresnel term. The light leaving towards the eye <c>V</c> comes from directions <c>L</c> around V's mirror direction, the
/// more spread the rougher the metal. <see cref="Brdf"/>, <see cref="Pdf"/> and <see cref="Sample"/> sit side by side; for a
/// sampled L, Brdf * cos_L / Pdf is G1(L) with GGX, the share of the light the other microfacets let through.
/// </summary>
/// <remarks><c>N</c> is the surface normal on the eye's side; <c>V</c> and <c>L</c> are unit vectors pointing away from the surface.</remarks>
public static class GlossyReflection
{
    /// <summary>The BRDF without its tint: D(m) G1(V) G1(L) / (4 cos_V cos_L) with m the half vector, 0 below the surface.</summary>
    public static float Brdf(Vector3 N, Vector3 V, Vector3 L, float alpha, MicrofacetDistribution distribution = MicrofacetDistribution.Ggx)
    {
        Vector3 v = ToLocal(V, N), l = ToLocal(L, N);
        if (v.Z <= 0 || l.Z <= 0) return 0;
        Vector3 m = Vector3.Normalize(v + l);
        if (distribution == MicrofacetDistribution.Beckmann)
            return Beckmann.D(m, alpha) * Beckmann.SmithG1(v, m, alpha) * Beckmann.SmithG1(l, m, alpha) / (4 * v.Z * l.Z);
        return Ggx.D(m, alpha) * Ggx.SmithG1(v, m, alpha) * Ggx.SmithG1(l, m, alpha) / (4 * v.Z * l.Z);
    }

    /// <summary>
    /// The density per unit solid angle with which <see cref="Sample"/> picks <paramref name="L"/>: the microfacet normal's
    /// density over 4 (V.m), the mirror direction's change of solid angle; with GGX's visible normals G1(V) D(m) / (4 cos_V).
    /// </summary>
    public static float Pdf(Vector3 N, Vector3 V, Vector3 L, float alpha, MicrofacetDistribution distribution = MicrofacetDistribution.Ggx)
    {
        Vector3 v = ToLocal(V, N), l = ToLocal(L, N);
        if (v.Z <= 0 || l.Z <= 0) return 0;
        return LocalPdf(v, Vector3.Normalize(v + l), alpha, distribution);
    }

    private static float LocalPdf(Vector3 v, Vector3 m, float alpha, MicrofacetDistribution distribution)
    {
        float vm = Vector3.Dot(v, m);
        if (!(vm > 0)) return 0;
        float normalPdf = distribution == MicrofacetDistribution.Beckmann ? Beckmann.NormalPdf(m, alpha) : Ggx.VisibleNormalPdf(v, m, alpha);
        return normalPdf / (4 * vm);
    }

    /// <summary>
    /// A direction L for the light that reaches the eye along <paramref name="V"/>: the mirror direction of V about a microfacet
    /// normal (with GGX one that V sees). <paramref name="weight"/> is Brdf * cos_L / Pdf (with GGX, G1(L)), and 0 when L points
    /// into the surface (the path then ends); <paramref name="pdf"/> is <see cref="Pdf"/>.
    /// </summary>
    public static Vector3 Sample(Vector3 N, Vector3 V, float alpha, ref Rng rng, out float weight, out float pdf,
        MicrofacetDistribution distribution = MicrofacetDistribution.Ggx)
    {
        Basis(N, out Vector3 T, out Vector3 B);
        Vector3 v = new(Vector3.Dot(V, T), Vector3.Dot(V, B), Vector3.Dot(V, N));
        weight = pdf = 0;
        float u1 = rng.RandomFloat(), u2 = rng.RandomFloat();
        if (v.Z <= 0) return N;
        bool beckmann = distribution == MicrofacetDistribution.Beckmann;
        Vector3 m = beckmann ? Beckmann.SampleNormal(alpha, u1, u2) : Ggx.SampleVisibleNormal(v, alpha, u1, u2);
        // the mirror direction of V about the microfacet normal (slide 37's Reflect, with V pointing away)
        float vm = Vector3.Dot(v, m);
        Vector3 l = 2 * vm * m - v;
        if (l.Z > 0 && vm > 0)
        {
            // D cancels: G1(V) G1(L) (V.m) / (cos_V cos_m) for all normals, G1(L) for the visible ones
            weight = beckmann ? Beckmann.SmithG1(v, m, alpha) * Beckmann.SmithG1(l, m, alpha) * vm / (v.Z * m.Z) : Ggx.SmithG1(l, m, alpha);
            pdf = LocalPdf(v, m, alpha, distribution);
        }
        return Vector3.Normalize(l.X * T + l.Y * B + l.Z * N);
    }

    private static Vector3 ToLocal(Vector3 w, Vector3 N)
    {
        Basis(N, out Vector3 T, out Vector3 B);
        return new Vector3(Vector3.Dot(w, T), Vector3.Dot(w, B), Vector3.Dot(w, N));
    }
}
