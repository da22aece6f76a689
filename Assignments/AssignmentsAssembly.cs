using System.Numerics;
using PathTracing.Kernels;

namespace PathTracing.Assignments;

/// <summary>
/// Names this assembly, so the program can register the students' kernels with
/// <c>KernelRegistry.AddAssembly(typeof(AssignmentsAssembly).Assembly)</c> before the first kernel lookup.
/// </summary>
public static class AssignmentsAssembly;

/// <summary>
/// What the graders call in the six exercise files, written out here so that a submission that renamed a class or changed
/// a signature fails to compile with a message that says so, instead of failing every check at run time. (Not a file to edit.)
/// </summary>
internal static class GradedSignatures
{
    internal delegate Vector3 HemisphereSampler(Vector3 N, ref Rng rng);

    internal static readonly HemisphereSampler DiffuseReflection = StudentSampling.DiffuseReflection;

    internal static readonly Func<Scene, IKernel>[] Kernels =
    [
        scene => new StudentMethod1(scene),
        scene => new StudentMethod2(scene),
        scene => new StudentPathTracer(scene),
        scene => new StudentMirrorPathTracer(scene),
        scene => new StudentGlassPathTracer(scene),
    ];
}
#if HANDOUT

/// <summary>
/// In the student edition the framework's <see cref="RTTools.DiffuseReflection"/> is your Exercise 1: every kernel that
/// draws a diffuse direction (yours in Exercises 2-6 too) draws it with <see cref="StudentSampling.DiffuseReflection"/>.
/// </summary>
internal static class DiffuseReflectionRegistration
{
#pragma warning disable CA2255 // a module initializer is the point: the sampler is in place before any kernel of this assembly runs
    [System.Runtime.CompilerServices.ModuleInitializer]
    internal static void Register() => RTTools.DiffuseReflectionSampler = StudentSampling.DiffuseReflection;
#pragma warning restore CA2255
}
#endif
