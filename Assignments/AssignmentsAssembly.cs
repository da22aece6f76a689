namespace PathTracing.Assignments;

/// <summary>
/// Names this assembly, so the program can register the students' kernels with
/// <c>KernelRegistry.AddAssembly(typeof(AssignmentsAssembly).Assembly)</c> before the first kernel lookup.
/// </summary>
public static class AssignmentsAssembly;
