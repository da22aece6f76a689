using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing;

/// <summary>
/// Beckmann's microfacet distribution, Mitsuba's default for a <c>roughconductor</c>: microfacet slopes spread as a Gaussian of
/// width alpha, with a shorter tail than <see cref="Ggx"/>'s (less glow around a highlight). Directions in the local frame where
/// the surface normal is +z, as in <see cref="Ggx"/>.
/// </summary>
public static class Beckmann
{
    /// <summary>The density of microfacet normals <paramref name="m"/>: exp(-tan^2 / alpha^2) / (pi alpha^2 cos^4); its integral times cos(theta_m) is one.</summary>
    public static float D(Vector3 m, float alpha)
    {
        if (m.Z <= 0) return 0;
        float cos2 = m.Z * m.Z, a2 = alpha * alpha;
        float tan2 = (m.X * m.X + m.Y * m.Y) / cos2;
        return MathF.Exp(-tan2 / a2) / (PI * a2 * cos2 * cos2);
    }

    /// <summary>
    /// Smith's masking for Beckmann's distribution by the rational fit Mitsuba 3 uses (Walter et al. 2007), with
    /// a = 1 / (alpha tan theta): 1 from a = 1.6 on; 0 when <paramref name="v"/> sees the facet's back.
    /// </summary>
    public static float SmithG1(Vector3 v, Vector3 m, float alpha)
    {
        if (Vector3.Dot(v, m) * v.Z <= 0) return 0;
        float xy = (v.X * v.X + v.Y * v.Y) * alpha * alpha;
        if (xy == 0) return 1;
        float a = MathF.Abs(v.Z) / MathF.Sqrt(xy);
        return a >= 1.6f ? 1 : (3.535f * a + 2.181f * a * a) / (1 + 2.276f * a + 2.577f * a * a);
    }

    /// <summary>A microfacet normal with density <see cref="NormalPdf"/> = D(m) cos(theta_m): tan^2 theta = -alpha^2 ln(1 - u1), phi = 2 pi u2.</summary>
    public static Vector3 SampleNormal(float alpha, float u1, float u2)
    {
        float tan2 = -alpha * alpha * MathF.Log(1 - u1);
        float cos = 1 / MathF.Sqrt(1 + tan2), sin = MathF.Sqrt(MathF.Max(0, 1 - cos * cos));
        (float sinPhi, float cosPhi) = MathF.SinCos(TWOPI * u2);
        return new Vector3(sin * cosPhi, sin * sinPhi, cos);
    }

    /// <summary>The density of <see cref="SampleNormal"/>'s normal <paramref name="m"/>.</summary>
    public static float NormalPdf(Vector3 m, float alpha) => D(m, alpha) * MathF.Max(0, m.Z);
}
