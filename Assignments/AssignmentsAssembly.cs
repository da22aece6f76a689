namespace PathTracing.Assignments; public static class AssignmentsAssembly { }
