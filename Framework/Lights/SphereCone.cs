using System.Numerics;
using PathTracing.Acceleration;
using static PathTracing.RTTools;

namespace PathTracing;

/// <summary>
/// The cone of directions in which a sphere is seen from a point outside it: its axis points at the centre, its half-angle
/// theta_max has sin(theta_max) = radius / distance, its solid angle is 2 pi (1 - cos theta_max). Next event estimation picks
/// a point of a sphere light along a direction uniform in this cone, as pbrt and Mitsuba do: density
/// 1 / (2 pi (1 - cos theta_max)) per unit solid angle, so that every direction to the sphere is as likely as any other.
/// Picked uniformly by area instead, half the points lie on the far side, hidden, and the rest crowd towards the rim,
/// where cos_o / dist^2 is small: a large sphere close by gets a noisy estimate.
/// </summary>
internal readonly struct SphereCone
{
    private readonly Vector3 from, centre, axis;
    private readonly float distance, oneMinusCosThetaMax;

    private SphereCone(Vector3 from, Vector3 centre, float distance, float sin2ThetaMax)
    {
        this.from = from;
        this.centre = centre;
        this.distance = distance;
        axis = (centre - from) / distance;
        // 1 - cos written as sin^2 / (1 + cos), which loses nothing for a small, distant sphere where cos is nearly 1
        oneMinusCosThetaMax = sin2ThetaMax / (1 + MathF.Sqrt(MathF.Max(0, 1 - sin2ThetaMax)));
    }

    /// <summary>
    /// The cone in which the sphere of <paramref name="centre"/> and squared radius <paramref name="radiusSquared"/> is seen from
    /// <paramref name="from"/>; false where that point is inside the sphere or on it (no cone: the whole sphere around it).
    /// </summary>
    public static bool From(Vector3 from, Vector3 centre, float radiusSquared, out SphereCone cone)
    {
        float distanceSquared = (centre - from).LengthSquared();
        if (!(distanceSquared > radiusSquared))
        {
            cone = default;
            return false;
        }
        cone = new SphereCone(from, centre, MathF.Sqrt(distanceSquared), radiusSquared / distanceSquared);
        return true;
    }

    /// <summary>The density per unit solid angle of <see cref="Sample"/>'s directions: 1 / (2 pi (1 - cos theta_max)).</summary>
    public float Pdf => 1 / (TWOPI * oneMinusCosThetaMax);

    /// <summary>
    /// The point of the sphere seen along a direction uniform in the cone, for two uniform numbers in [0, 1), and the sphere's
    /// outward unit normal there: cos(theta) uniform in [cos theta_max, 1], phi = 2 pi u2, and the point where that direction
    /// first meets the sphere.
    /// </summary>
    /// <remarks>
    /// The point is found along the direction, so that the direction to it is the one drawn, rather than by the angle at the
    /// centre as in pbrt-v4: seen from just outside a sphere, that angle is nearly 0 for every direction, and float rounding in it
    /// moved the directions by tenths of a radian. The distance is t = d cos(theta) - sqrt(r^2 - d^2 sin^2(theta)), the root's
    /// argument d^2 (cos theta - cos theta_max)(cos theta + cos theta_max) in a form that keeps its digits at the rim.
    /// </remarks>
    public Vector3 Sample(float u1, float u2, out Vector3 normal)
    {
        float oneMinusCosTheta = u1 * oneMinusCosThetaMax;
        float cosTheta = 1 - oneMinusCosTheta, sinTheta = MathF.Sqrt(oneMinusCosTheta * (2 - oneMinusCosTheta));
        (float sinPhi, float cosPhi) = FastMath.SinCosOfTurns(u2); // phi = 2 pi u2, as in DiffuseReflection
        Vector3 direction = ToWorld(new Vector3(sinTheta * cosPhi, sinTheta * sinPhi, cosTheta), axis);
        float rim = oneMinusCosThetaMax * (1 - u1) * (2 - oneMinusCosThetaMax - oneMinusCosTheta);
        float t = distance * (cosTheta - MathF.Sqrt(MathF.Max(0, rim)));
        Vector3 point = from + t * direction;
        normal = Vector3.Normalize(point - centre);
        return point;
    }
}
