using System.Runtime.CompilerServices;

namespace PathTracing.Acceleration;

/// <summary>The engine's fast stand-ins for the slides' maths, each equal to it within a stated error (docs/PERFORMANCE.md).</summary>
internal static class FastMath
{
    /// <summary>
    /// <c>MathF.SinCos(2 * PI * turns)</c> to within 3e-8: a polynomial on an eighth of a turn, turned into place by the
    /// quadrant, with no branch and no call (docs/PERFORMANCE.md, "Sine and cosine").
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static (float Sin, float Cos) SinCosOfTurns(float turns)
    {
        float quadrants = MathF.Round(4f * turns);
        int q = (int)quadrants;
        float a = RTTools.TWOPI * (turns - 0.25f * quadrants); // in [-pi/4, pi/4]
        float a2 = a * a;
        // Taylor series to a^9 and a^10: the first term left out is below 3e-8 on [-pi/4, pi/4].
        float sin = a * (1f + a2 * (-1f / 6 + a2 * (1f / 120 + a2 * (-1f / 5040 + a2 * (1f / 362880)))));
        float cos = 1f + a2 * (-0.5f + a2 * (1f / 24 + a2 * (-1f / 720 + a2 * (1f / 40320 + a2 * (-1f / 3628800)))));
        // A quarter turn maps (sin, cos) to (cos, -sin): swap on odd quadrants, then set the signs.
        float swap = q & 1;
        float s = swap * cos + (1 - swap) * sin, c = swap * sin + (1 - swap) * cos;
        s = BitConverter.Int32BitsToSingle(BitConverter.SingleToInt32Bits(s) ^ ((q & 2) << 30));
        c = BitConverter.Int32BitsToSingle(BitConverter.SingleToInt32Bits(c) ^ (((q + 1) & 2) << 30));
        return (s, c);
    }

    /// <summary>The largest of three channels by the processor's max instruction, which does not order NaNs (colours here are finite).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static float MaxComponent(System.Numerics.Vector3 c) => float.MaxNative(c.X, float.MaxNative(c.Y, c.Z));
}
