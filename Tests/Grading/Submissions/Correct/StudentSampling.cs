using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Assignments;

/// <summary>Exercise 1 as a student solves it: cos(theta) uniform, phi uniform, in a frame of N.</summary>
public static class StudentSampling
{
    public static Vector3 DiffuseReflection(Vector3 N, ref Rng rng)
    {
        float cosTheta = rng.RandomFloat(), phi = TWOPI * rng.RandomFloat();
        float sinTheta = MathF.Sqrt(MathF.Max(0, 1 - cosTheta * cosTheta));
        return ToWorld(new Vector3(sinTheta * MathF.Cos(phi), sinTheta * MathF.Sin(phi), cosTheta), N);
    }
}
