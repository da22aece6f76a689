using PathTracing.Imaging;

namespace PathTracing.Rendering.Window;

/// <summary>
/// <see cref="ToneMapper.ToByte"/> without a <c>MathF.Pow</c> per channel. A table indexed by the
/// float's top bits gives the byte at the start of that small interval of radiance; one comparison
/// with the next step up finishes it (an interval is under 0.1% wide, far narrower than a step of the
/// 8-bit sRGB output, so it holds at most one step). The bytes are exactly ToneMapper's (the tests
/// compare them); at 640x360 tone mapping then costs a few milliseconds of CPU per frame instead of about ten.
/// </summary>
internal static class DisplayEncoder
{
    private const int Shift = 13;
    /// <summary>Steps[k - 1]: the smallest float v with ToneMapper.ToByte(v, 1) of at least k.</summary>
    private static readonly float[] Steps = FindSteps();
    /// <summary>Start[i]: the byte of the float whose bits are i &lt;&lt; Shift, for every i below 1f's.</summary>
    private static readonly byte[] Start = StartBytes();

    /// <summary>Equals <c>ToneMapper.ToByte(linear, exposure)</c>.</summary>
    public static byte ToByte(float linear, float exposure)
    {
        float v = linear * exposure;
        if (!(v > 0)) return 0; // also NaN, as ToneMapper maps it to black
        if (v >= 1) return 255;
        int b = Start[BitConverter.SingleToInt32Bits(v) >> Shift];
        if (b < 255 && v >= Steps[b]) b++;
        return (byte)b;
    }

    private static byte[] StartBytes()
    {
        var start = new byte[BitConverter.SingleToInt32Bits(1f) >> Shift];
        for (int i = 0; i < start.Length; i++) start[i] = ToneMapper.ToByte(BitConverter.Int32BitsToSingle(i << Shift), 1);
        return start;
    }

    private static float[] FindSteps()
    {
        // Positive floats are ordered as their bit patterns, and ToByte rises with its argument,
        // so each step is found by bisection over the bits between 0 and 1.
        var steps = new float[255];
        int one = BitConverter.SingleToInt32Bits(1f);
        for (int k = 1; k <= 255; k++)
        {
            int low = 0, high = one;
            while (low < high)
            {
                int middle = low + (high - low) / 2;
                if (ToneMapper.ToByte(BitConverter.Int32BitsToSingle(middle), 1) >= k) high = middle;
                else low = middle + 1;
            }
            steps[k - 1] = BitConverter.Int32BitsToSingle(low);
        }
        return steps;
    }
}
