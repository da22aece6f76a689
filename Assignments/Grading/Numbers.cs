using System.Globalization;
using System.Numerics;

namespace PathTracing.Assignments.Grading;

/// <summary>Numbers and vectors as the graders' messages print them: invariant culture, no "-0", few digits.</summary>
internal static class Numbers
{
    /// <summary><paramref name="v"/> with at most <paramref name="digits"/> decimals.</summary>
    public static string F(double v, int digits = 4)
    {
        double rounded = Math.Round(v, digits);
        return (rounded == 0 ? 0 : rounded).ToString("0." + new string('#', digits), CultureInfo.InvariantCulture);
    }

    /// <summary>A direction or colour as "(x, y, z)".</summary>
    public static string V(Vector3 v, int digits = 3) => $"({F(v.X, digits)}, {F(v.Y, digits)}, {F(v.Z, digits)})";
}
