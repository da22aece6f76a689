using System.Numerics;

namespace PathTracing.Assignments;

/// <summary>
/// Exercise 1: the sampling routine every later exercise needs. Write <see cref="DiffuseReflection"/>
/// and grade it with <c>dotnet run --project Assignments/Grade -- --student</c>.
/// </summary>
public static class StudentSampling
{
    /// <summary>
    /// A random direction, uniformly distributed over the hemisphere around the unit normal
    /// <paramref name="N"/> (slides 15-16 and 21): every solid angle of the hemisphere equally likely,
    /// density 1 / (2 pi) per steradian. The result must be a unit vector with Dot(result, N) &gt;= 0.
    /// </summary>
    /// <remarks>
    /// Draw random numbers with <c>rng.RandomFloat()</c> (uniform in [0, 1)). The framework's answer is
    /// <see cref="RTTools.DiffuseReflection"/>; write your own here without calling it.
    /// </remarks>
    public static Vector3 DiffuseReflection(Vector3 N, ref Rng rng)
    {
        throw new NotImplementedException("Exercise 1: StudentSampling.DiffuseReflection is not written yet");
    }
}
