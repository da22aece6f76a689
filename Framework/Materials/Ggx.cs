using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing;

/// <summary>
/// The GGX (Trowbridge-Reitz) microfacet distribution: a rough surface as countless tiny mirrors whose normals m spread
/// around the surface normal, more widely for a larger <c>alpha</c>. All directions are in the local frame where the surface
/// normal is +z; <c>alpha</c> is Mitsuba's (its <c>roughconductor</c>'s <c>alpha</c>, the GGX width, not squared again).
/// </summary>
/// <remarks>
/// The formulas are Walter et al. 2007 (the distribution and Smith's shadowing) and Heitz 2018 (sampling the normals the
/// viewer sees), as Mitsuba 3's <c>MicrofacetDistribution</c> with <c>sample_visible</c> uses them.
/// </remarks>
public static class Ggx
{
    /// <summary>The smallest alpha, as in Mitsuba: below it the distribution's peak overflows a float.</summary>
    public const float MinAlpha = 1e-4f;

    /// <summary>The density of microfacet normals <paramref name="m"/> per unit solid angle, projected: its integral times cos(theta_m) is one.</summary>
    public static float D(Vector3 m, float alpha)
    {
        if (m.Z <= 0) return 0;
        float a2 = alpha * alpha;
        float t = (m.X * m.X + m.Y * m.Y) / a2 + m.Z * m.Z;
        return 1 / (PI * a2 * t * t);
    }

    /// <summary>
    /// Smith's masking: the share of the microfacets of normal <paramref name="m"/> that direction <paramref name="v"/> sees, not
    /// hidden behind others; 0 when <paramref name="v"/> sees the facet's back.
    /// </summary>
    public static float SmithG1(Vector3 v, Vector3 m, float alpha)
    {
        if (Vector3.Dot(v, m) * v.Z <= 0) return 0;
        float xy = (v.X * v.X + v.Y * v.Y) * alpha * alpha;
        if (xy == 0) return 1;
        // alpha^2 tan^2(theta) of the direction
        float tan2 = xy / (v.Z * v.Z);
        return 2 / (1 + MathF.Sqrt(1 + tan2));
    }

    /// <summary>The density of <see cref="SampleVisibleNormal"/>'s normal <paramref name="m"/> seen from <paramref name="V"/>: G1(V, m) max(0, V.m) D(m) / V.z.</summary>
    public static float VisibleNormalPdf(Vector3 V, Vector3 m, float alpha) =>
        V.Z <= 0 ? 0 : SmithG1(V, m, alpha) * MathF.Max(0, Vector3.Dot(V, m)) * D(m, alpha) / V.Z;

    /// <summary>
    /// A microfacet normal among those direction <paramref name="V"/> (above the surface) sees, with density
    /// <see cref="VisibleNormalPdf"/> (Heitz 2018): stretch the surface so it is the unit hemisphere's, pick a point on the
    /// disk it shows to V, lift it onto the hemisphere, and stretch back.
    /// </summary>
    public static Vector3 SampleVisibleNormal(Vector3 V, float alpha, float u1, float u2)
    {
        Vector3 Vh = Vector3.Normalize(new Vector3(alpha * V.X, alpha * V.Y, V.Z));
        float lengthSquared = Vh.X * Vh.X + Vh.Y * Vh.Y;
        Vector3 T1 = lengthSquared > 0 ? new Vector3(-Vh.Y, Vh.X, 0) / MathF.Sqrt(lengthSquared) : Vector3.UnitX;
        Vector3 T2 = Vector3.Cross(Vh, T1);
        float r = MathF.Sqrt(u1);
        (float sinPhi, float cosPhi) = MathF.SinCos(TWOPI * u2);
        float t1 = r * cosPhi, t2 = r * sinPhi;
        // the half of the disk V sees beyond the hemisphere's rim is squeezed onto its projected outline
        float s = 0.5f * (1 + Vh.Z);
        t2 = (1 - s) * MathF.Sqrt(MathF.Max(0, 1 - t1 * t1)) + s * t2;
        Vector3 Nh = t1 * T1 + t2 * T2 + MathF.Sqrt(MathF.Max(0, 1 - t1 * t1 - t2 * t2)) * Vh;
        return Vector3.Normalize(new Vector3(alpha * Nh.X, alpha * Nh.Y, MathF.Max(0, Nh.Z)));
    }
}
