using PathTracing.Imaging;

namespace PathTracing.Rendering.Window;

/// <summary>
/// <see cref="ToneMapper.ToByte"/> without a <c>MathF.Pow</c> per channel: the 255 radiance values at
/// which the 8-bit output steps up are found once, and each pixel's byte is a binary search among them.
/// The bytes are exactly ToneMapper's (the tests compare them); at 640x360 this takes tone mapping from
/// about 10 ms of CPU per frame to a few, which matters when a frame of Method 2 takes 30.
/// </summary>
internal static class DisplayEncoder
{
    /// <summary>Steps[k - 1]: the smallest float v with ToneMapper.ToByte(v, 1) of at least k.</summary>
    private static readonly float[] Steps = FindSteps();

    /// <summary>Equals <c>ToneMapper.ToByte(linear, exposure)</c>.</summary>
    public static byte ToByte(float linear, float exposure)
    {
        float v = linear * exposure;
        if (!(v >= Steps[0])) return 0; // also NaN, as ToneMapper maps it to black
        int low = 1, high = 255;
        while (low < high)
        {
            int middle = (low + high + 1) >> 1;
            if (v >= Steps[middle - 1]) low = middle;
            else high = middle - 1;
        }
        return (byte)low;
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
