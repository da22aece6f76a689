using System.Numerics;
using PathTracing.Kernels;

namespace PathTracing.Assignments.Grading;

/// <summary>A hemisphere sampler with the signature of <see cref="RTTools.DiffuseReflection"/> (Exercise 1).</summary>
public delegate Vector3 HemisphereSampler(Vector3 N, ref Rng rng);

/// <summary>
/// What is graded: one implementation per exercise. <see cref="Reference"/> is the framework's own code,
/// which must earn full marks (that is what proves the graders right); <see cref="Student"/> is the code
/// in Assignments/Exercise*; the test project builds wrong and alternative ones with <c>with { ... }</c>.
/// </summary>
public sealed record Submission(
    string Name,
    HemisphereSampler DiffuseReflection,
    Func<Scene, IKernel> Method1,
    Func<Scene, IKernel> Method2,
    Func<Scene, IKernel> PathTracer,
    Func<Scene, IKernel> Mirrors,
    Func<Scene, IKernel> Glass)
{
    /// <summary>The environment variable that picks what the xunit graders grade: unset or <c>reference</c>, or <c>student</c>.</summary>
    public const string EnvironmentVariable = "PATHTRACER_GRADE";

#if !HANDOUT
    /// <summary>The framework's reference implementations.</summary>
    public static Submission Reference { get; } = new("reference",
        RTTools.DiffuseReflection,
        scene => new Method1(scene),
        scene => new Method2(scene),
        scene => new PathTracer(scene),
        scene => new PathTracer(scene),
        scene => new PathTracer(scene));
#endif

    /// <summary>The student's code in Assignments/Exercise1..6.</summary>
    public static Submission Student { get; } = new("student",
        StudentSampling.DiffuseReflection,
        scene => new StudentMethod1(scene),
        scene => new StudentMethod2(scene),
        scene => new StudentPathTracer(scene),
        scene => new StudentMirrorPathTracer(scene),
        scene => new StudentGlassPathTracer(scene));

    /// <summary>
    /// <see cref="Student"/> when <c>PATHTRACER_GRADE=student</c>, <see cref="Reference"/> when it is unset
    /// or <c>reference</c>; any other value is an error that names the accepted ones.
    /// </summary>
    public static Submission FromEnvironment() => FromSetting(Environment.GetEnvironmentVariable(EnvironmentVariable));

    /// <summary>The submission a value of <see cref="EnvironmentVariable"/> names.</summary>
    public static Submission FromSetting(string? value)
    {
        return value?.Trim().ToLowerInvariant() switch
        {
#if HANDOUT
            null or "" or "student" => Student,
            "reference" => throw new ArgumentException($"{EnvironmentVariable}={value}: the student edition has no reference code; grade 'student' (or leave it unset)"),
#else
            null or "" or "reference" => Reference,
            "student" => Student,
#endif
            _ => throw new ArgumentException($"{EnvironmentVariable}={value}: expected 'student' or 'reference' (or unset)"),
        };
    }
}
