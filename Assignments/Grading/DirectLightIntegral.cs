using System.Numerics;

namespace PathTracing.Assignments.Grading;

/// <summary>A rectangular light of a grading scene: corner, edges (it emits towards Cross(U, V)) and radiance.</summary>
public readonly record struct QuadLight(Vector3 Corner, Vector3 U, Vector3 V, Vector3 Emittance)
{
    public Vector3 Normal => Vector3.Normalize(Vector3.Cross(U, V));
    public float Area => Vector3.Cross(U, V).Length();
    public Rectangle Shape => new(Corner, U, V);
}

/// <summary>
/// The light a diffuse point reflects straight from rectangular lights, computed exactly (to 1e-4) by
/// quadrature of the area form of slide 19, albedo / pi * L * V cos(theta_i) cos(theta_o) / dist^2 dA,
/// with the visibility V traced in the scene. Beside the correct value it gives what the usual mistakes
/// converge to: each cosine left out, the 1 / dist^2 left out or made 1 / dist, the shadow ray left out.
/// </summary>
public static class DirectLightIntegral
{
    /// <summary>
    /// The correct value and the values of the mistakes, all including albedo / pi, and the fraction of the
    /// lights' area the point sees (between 0 and 1 in a penumbra, where the quadrature is less exact).
    /// </summary>
    public readonly record struct Terms(Vector3 Correct, Vector3 NoCosI, Vector3 NoCosO, Vector3 NoDistanceSquared, Vector3 DistanceNotSquared,
        Vector3 NoShadowRay, double VisibleFraction);

    /// <summary>Midpoints per edge of each light: the integrand is smooth where no shadow edge crosses the light.</summary>
    public const int Resolution = 40;

    /// <summary>The terms at point <paramref name="P"/> with unit normal <paramref name="N"/> and albedo <paramref name="albedo"/>.</summary>
    public static Terms At(Scene scene, Vector3 P, Vector3 N, Vector3 albedo, IReadOnlyList<QuadLight> lights)
    {
        Vector3 correct = default, noCosI = default, noCosO = default, noD2 = default, overD = default, noShadow = default;
        long facing = 0, visible = 0;
        foreach (QuadLight light in lights)
        {
            Vector3 m = light.Normal;
            float dA = light.Area / (Resolution * Resolution);
            double c = 0, ci = 0, co = 0, cd = 0, c1 = 0, cs = 0;
            for (int a = 0; a < Resolution; a++)
            {
                for (int b = 0; b < Resolution; b++)
                {
                    Vector3 q = light.Corner + (a + 0.5f) / Resolution * light.U + (b + 0.5f) / Resolution * light.V;
                    Vector3 L = q - P;
                    float dist = L.Length();
                    L /= dist;
                    float cos_i = Vector3.Dot(L, N), cos_o = -Vector3.Dot(L, m);
                    if (cos_i <= 0 || cos_o <= 0) continue;
                    double d2 = (double)dist * dist;
                    cs += cos_i * cos_o / d2;
                    facing++;
                    const float offset = 1e-3f;
                    if (scene.IsOccluded(new Ray(P + offset * L, L, dist - 2 * offset))) continue;
                    visible++;
                    c += cos_i * cos_o / d2;
                    ci += cos_o / d2;
                    co += cos_i / d2;
                    cd += cos_i * cos_o;
                    c1 += cos_i * cos_o / dist;
                }
            }
            Vector3 w = albedo * RTTools.INVPI * light.Emittance * dA;
            correct += w * (float)c;
            noCosI += w * (float)ci;
            noCosO += w * (float)co;
            noD2 += w * (float)cd;
            overD += w * (float)c1;
            noShadow += w * (float)cs;
        }
        return new Terms(correct, noCosI, noCosO, noD2, overD, noShadow, facing > 0 ? (double)visible / facing : 1);
    }
}
