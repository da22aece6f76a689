using System.Numerics;
using System.Runtime.CompilerServices;
using PathTracing.Acceleration;

namespace PathTracing;

/// <summary>
/// The slides' <c>RTTools</c>: constants, reflection, refraction and the Fresnel equations, and
/// <see cref="DiffuseReflection"/>, the uniform hemisphere direction of slide 21. Each sampling
/// routine states its probability density beside it.
/// </summary>
public static class RTTools
{
    public const float PI = MathF.PI;
    public const float INVPI = 1f / MathF.PI;
    public const float TWOPI = 2f * MathF.PI;
    /// <summary>How far a new ray starts from the surface it leaves, so it does not hit that surface again.</summary>
    public const float EPSILON = 1e-4f;

    /// <summary>
    /// <see cref="EPSILON"/> where the coordinates are as large as at <paramref name="P"/>: EPSILON times the larger of 1
    /// and P's largest coordinate, so the same as EPSILON within the unit cube.
    /// </summary>
    /// <remarks>
    /// A hit point is computed to within a few float steps of its coordinates, and a float step grows with the
    /// number: at 1000 it is 6e-5, close to EPSILON itself. A fixed offset then lets a ray leaving a surface far
    /// from the origin hit that surface again (shadow acne): a scene built in millimetres, like the original
    /// Cornell box's 555 units, came out with dark bands and half its light. Mitsuba scales its offset likewise
    /// (by 1 + the largest coordinate). The framework's kernels start new rays at <c>I + R * EpsilonAt(I)</c>
    /// where the slides write <c>I + R * EPSILON</c>.
    /// </remarks>
    public static float EpsilonAt(Vector3 P)
    {
        Vector3 a = Vector3.Abs(P);
        return EPSILON * MathF.Max(1f, MathF.Max(a.X, MathF.Max(a.Y, a.Z)));
    }

    /// <summary>A colour with no energy: the slides' <c>BLACK</c>.</summary>
    public static readonly Vector3 BLACK = Vector3.Zero;

#if HANDOUT
    /// <summary>
    /// A direction uniformly distributed over the hemisphere around the unit normal <paramref name="N"/>
    /// (slide 21): in the student edition, the one your Exercise 1 (<c>StudentSampling.DiffuseReflection</c>) draws,
    /// which the Assignments register in <see cref="DiffuseReflectionSampler"/> when they load. Its density must be
    /// <see cref="DiffuseReflectionPdf"/> = 1 / (2 pi) per steradian, which is why Method 1 multiplies by 2 pi.
    /// </summary>
    public static Vector3 DiffuseReflection(Vector3 N, ref Rng rng)
    {
        DirectionSampler sampler = DiffuseReflectionSampler ?? throw new NotImplementedException(
            "RTTools.DiffuseReflection is Exercise 1's StudentSampling.DiffuseReflection, and the Assignments are not loaded");
        return sampler(N, ref rng);
    }

    /// <summary>What <see cref="DiffuseReflection"/> calls: set by the Assignments to Exercise 1's sampler.</summary>
    public static DirectionSampler? DiffuseReflectionSampler { get; set; }
#else
    /// <summary>
    /// A direction uniformly distributed over the hemisphere around the unit normal <paramref name="N"/>
    /// (slide 21). Its density is <see cref="DiffuseReflectionPdf"/> = 1 / (2 pi) per steradian, which is
    /// why Method 1 multiplies by 2 pi.
    /// </summary>
    /// <remarks>The slide's <c>DiffuseReflection(N)</c> with the random stream passed by <c>ref</c>.</remarks>
    public static Vector3 DiffuseReflection(Vector3 N, ref Rng rng)
    {
        float cosTheta = rng.RandomFloat();
        float sinTheta = MathF.Sqrt(1f - cosTheta * cosTheta); // cosTheta < 1, so never negative
        // phi = 2 pi r: MathF.SinCos(2 * PI * r), by a faster polynomial (SPEEDTRIX: docs/PERFORMANCE.md, "Sine and cosine")
        (float sinPhi, float cosPhi) = FastMath.SinCosOfTurns(rng.RandomFloat());
        return ToWorld(new Vector3(sinTheta * cosPhi, sinTheta * sinPhi, cosTheta), N);
    }

#endif

    /// <summary>The density of <see cref="DiffuseReflection"/>: 1 / (2 pi) over the hemisphere.</summary>
    public const float DiffuseReflectionPdf = 1f / TWOPI;

    /// <summary>
    /// A direction over the hemisphere around <paramref name="N"/> with density cos(theta) / pi
    /// (<see cref="CosineWeightedPdf"/>): importance sampling of the cosine in the rendering equation.
    /// </summary>
    public static Vector3 CosineWeightedDiffuseReflection(Vector3 N, ref Rng rng)
    {
        float r = MathF.Sqrt(rng.RandomFloat());
        (float sinPhi, float cosPhi) = FastMath.SinCosOfTurns(rng.RandomFloat()); // phi = 2 pi r, as in DiffuseReflection
        float x = r * cosPhi, y = r * sinPhi;
        return ToWorld(new Vector3(x, y, MathF.Sqrt(MathF.Max(0f, 1f - x * x - y * y))), N);
    }

    /// <summary>The density of <see cref="CosineWeightedDiffuseReflection"/> for a direction at <paramref name="cosTheta"/>.</summary>
    public static float CosineWeightedPdf(float cosTheta) => MathF.Max(0f, cosTheta) * INVPI;

    /// <summary>A direction uniform over the whole sphere, density 1 / (4 pi).</summary>
    public static Vector3 UniformSphere(ref Rng rng)
    {
        float z = 1f - 2f * rng.RandomFloat();
        float r = MathF.Sqrt(MathF.Max(0f, 1f - z * z));
        (float s, float c) = FastMath.SinCosOfTurns(rng.RandomFloat()); // phi = 2 pi r, as in DiffuseReflection
        return new Vector3(r * c, r * s, z);
    }

    /// <summary>The density of <see cref="UniformSphere"/>.</summary>
    public const float UniformSpherePdf = 1f / (4f * PI);

    /// <summary>
    /// A point uniformly distributed over the unit disk, density 1 / pi per unit area (<see cref="RandomPointOnDiskPdf"/>):
    /// the point of the lens a camera ray leaves from (slide 11, depth of field: sample the aperture).
    /// </summary>
    /// <remarks>
    /// Shirley's concentric map, as Mitsuba's <c>warp::square_to_uniform_disk_concentric</c>: each square ring of
    /// [-1, 1]² around the centre becomes the circle of the same half-width, its sides spread evenly over the angle, so
    /// equal areas stay equal (a radius of sqrt(u) and an angle of 2 pi v would be as uniform, but distort more).
    /// </remarks>
    public static Vector2 RandomPointOnDisk(ref Rng rng)
    {
        float a = 2 * rng.RandomFloat() - 1, b = 2 * rng.RandomFloat() - 1;
        if (a == 0 && b == 0) return Vector2.Zero;
        float r, phi;
        if (MathF.Abs(a) > MathF.Abs(b))
            (r, phi) = (a, PI / 4 * (b / a));
        else
            (r, phi) = (b, PI / 2 - PI / 4 * (a / b));
        (float sin, float cos) = MathF.SinCos(phi);
        return new Vector2(r * cos, r * sin);
    }

    /// <summary>The density of <see cref="RandomPointOnDisk"/>: 1 / pi over the unit disk.</summary>
    public const float RandomPointOnDiskPdf = INVPI;

    /// <summary>The mirror direction of <paramref name="D"/> about the unit normal <paramref name="N"/>: D - 2 (D.N) N.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector3 Reflect(Vector3 D, Vector3 N) => D - 2f * Vector3.Dot(D, N) * N;

    /// <summary>
    /// Snell's law: the direction of <paramref name="D"/> after it crosses from index <paramref name="n1"/> into
    /// <paramref name="n2"/> through a surface with unit normal <paramref name="N"/> facing the incoming side.
    /// Returns false on total internal reflection (no transmitted direction).
    /// </summary>
    public static bool Refract(Vector3 D, Vector3 N, float n1, float n2, out Vector3 T)
    {
        float eta = n1 / n2;
        float cosI = -Vector3.Dot(D, N);
        float k = 1f - eta * eta * (1f - cosI * cosI);
        if (k < 0f)
        {
            T = default;
            return false;
        }
        T = Vector3.Normalize(eta * D + (eta * cosI - MathF.Sqrt(k)) * N);
        return true;
    }

    /// <summary>
    /// The fraction of unpolarised light reflected at a smooth interface from index <paramref name="n1"/>
    /// into <paramref name="n2"/>, for the cosine <paramref name="cosI"/> of the angle of incidence
    /// (the Fresnel equations; slide 38). 1 past the critical angle (total internal reflection).
    /// </summary>
    public static float Fresnel(float cosI, float n1, float n2)
    {
        if (!Transmission(cosI, n1, n2, out float cosT))
            return 1f;
        float rs = (n1 * cosI - n2 * cosT) / (n1 * cosI + n2 * cosT);
        float rp = (n2 * cosI - n1 * cosT) / (n2 * cosI + n1 * cosT);
        return 0.5f * (rs * rs + rp * rp);
    }

    /// <summary>
    /// The fraction of unpolarised power transmitted, from the Fresnel transmission amplitudes
    /// (independent of <see cref="Fresnel"/>, so the two can be checked to add up to one).
    /// </summary>
    public static float FresnelTransmittance(float cosI, float n1, float n2)
    {
        if (cosI <= 0f || !Transmission(cosI, n1, n2, out float cosT))
            return 0f; // grazing incidence transmits nothing
        float ts = 2f * n1 * cosI / (n1 * cosI + n2 * cosT);
        float tp = 2f * n1 * cosI / (n2 * cosI + n1 * cosT);
        return (n2 * cosT) / (n1 * cosI) * 0.5f * (ts * ts + tp * tp);
    }

    private static bool Transmission(float cosI, float n1, float n2, out float cosT)
    {
        cosI = Math.Clamp(cosI, 0f, 1f);
        float sinT = n1 / n2 * MathF.Sqrt(MathF.Max(0f, 1f - cosI * cosI));
        if (sinT >= 1f)
        {
            cosT = 0f;
            return false;
        }
        cosT = MathF.Sqrt(1f - sinT * sinT);
        return true;
    }

    /// <summary>Two unit vectors that with <paramref name="N"/> form an orthonormal basis (Duff et al. 2017).</summary>
    public static void Basis(Vector3 N, out Vector3 T, out Vector3 B)
    {
        float sign = MathF.CopySign(1f, N.Z);
        float a = -1f / (sign + N.Z);
        float b = N.X * N.Y * a;
        T = new Vector3(1f + sign * N.X * N.X * a, sign * b, -sign * N.X);
        B = new Vector3(b, sign + N.Y * N.Y * a, -N.Y);
    }

    /// <summary>Turns a direction given around +z into the same direction around <paramref name="N"/>.</summary>
    public static Vector3 ToWorld(Vector3 local, Vector3 N)
    {
        Basis(N, out Vector3 T, out Vector3 B);
        return local.X * T + local.Y * B + local.Z * N;
    }

    /// <summary>The largest of a colour's three channels.</summary>
    public static float MaxComponent(Vector3 c) => MathF.Max(c.X, MathF.Max(c.Y, c.Z));

    /// <summary>The luminance of a linear sRGB colour (Rec. 709 weights).</summary>
    public static float Luminance(Vector3 c) => 0.2126f * c.X + 0.7152f * c.Y + 0.0722f * c.Z;

    /// <summary>The luminance of a linear sRGB colour given by its channels, in double precision (for sums over an image).</summary>
    public static double Luminance(double r, double g, double b) => 0.2126 * r + 0.7152 * g + 0.0722 * b;
}
#if HANDOUT

/// <summary>A sampler of directions around a normal, with <see cref="RTTools.DiffuseReflection"/>'s signature.</summary>
public delegate Vector3 DirectionSampler(Vector3 N, ref Rng rng);
#endif
