using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Tests.Grading.Solutions;

/// <summary>Hemisphere samplers students write for Exercise 1: the wrong ones graders must fail and correct alternatives.</summary>
public static class Samplers
{
    /// <summary>Wrong: a uniform direction on the whole sphere, never flipped into the hemisphere.</summary>
    public static Vector3 WholeSphere(Vector3 N, ref Rng rng) => UniformSphere(ref rng);

    /// <summary>Wrong: a random point of the cube [-1, 1]^3, normalised (crowds towards the cube's corners), flipped above the surface.</summary>
    public static Vector3 NormalisedCube(Vector3 N, ref Rng rng)
    {
        var p = new Vector3(2 * rng.RandomFloat() - 1, 2 * rng.RandomFloat() - 1, 2 * rng.RandomFloat() - 1);
        Vector3 d = Vector3.Normalize(p);
        return Vector3.Dot(d, N) < 0 ? -d : d;
    }

    /// <summary>Wrong: a correct uniform hemisphere around +z, never turned towards N.</summary>
    public static Vector3 IgnoresNormal(Vector3 N, ref Rng rng) => DiffuseReflection(Vector3.UnitZ, ref rng);

    /// <summary>Wrong: theta uniform on [0, pi/2] instead of cos(theta) uniform on [0, 1].</summary>
    public static Vector3 UniformTheta(Vector3 N, ref Rng rng)
    {
        float theta = 0.5f * PI * rng.RandomFloat(), phi = TWOPI * rng.RandomFloat();
        return ToWorld(new Vector3(MathF.Sin(theta) * MathF.Cos(phi), MathF.Sin(theta) * MathF.Sin(phi), MathF.Cos(theta)), N);
    }

    /// <summary>Wrong for this exercise: cosine-weighted directions, where uniform ones are asked for.</summary>
    public static Vector3 CosineWeighted(Vector3 N, ref Rng rng) => CosineWeightedDiffuseReflection(N, ref rng);

    /// <summary>Wrong: rejection sampling of the unit ball that forgets to normalise the point it keeps.</summary>
    public static Vector3 RejectionNotNormalised(Vector3 N, ref Rng rng)
    {
        while (true)
        {
            var p = new Vector3(2 * rng.RandomFloat() - 1, 2 * rng.RandomFloat() - 1, 2 * rng.RandomFloat() - 1);
            float l2 = p.LengthSquared();
            if (l2 > 1 || l2 < 1e-8f) continue;
            return Vector3.Dot(p, N) < 0 ? -p : p;
        }
    }

    /// <summary>Correct: rejection sampling of the unit ball, normalised and flipped into the hemisphere of N.</summary>
    public static Vector3 Rejection(Vector3 N, ref Rng rng)
    {
        while (true)
        {
            var p = new Vector3(2 * rng.RandomFloat() - 1, 2 * rng.RandomFloat() - 1, 2 * rng.RandomFloat() - 1);
            float l2 = p.LengthSquared();
            if (l2 > 1 || l2 < 1e-8f) continue;
            Vector3 d = p / MathF.Sqrt(l2);
            return Vector3.Dot(d, N) < 0 ? -d : d;
        }
    }

    /// <summary>Correct: a uniform direction on the whole sphere, flipped when it points below the surface.</summary>
    public static Vector3 FlippedSphere(Vector3 N, ref Rng rng)
    {
        Vector3 d = UniformSphere(ref rng);
        return Vector3.Dot(d, N) < 0 ? -d : d;
    }
}
