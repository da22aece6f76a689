using PathTracing.Imaging;
using PathTracing.Rendering.Window;
using Xunit;

namespace PathTracing.Tests.Window;

/// <summary>The window's table-driven sRGB encoding gives exactly ToneMapper's bytes.</summary>
[Trait("Category", "Window")]
public sealed class DisplayEncoderTests
{
    [Fact]
    public void Encodes_exactly_as_the_tone_mapper_does()
    {
        // Every 10007th float bit pattern from 0 to 2 (about 100,000 values, every byte value many times),
        // then the few patterns either side of each step up, where an off-by-one would show.
        int two = BitConverter.SingleToInt32Bits(2f);
        for (int bits = 0; bits <= two; bits += 10007)
        {
            float v = BitConverter.Int32BitsToSingle(bits);
            Assert.Equal(ToneMapper.ToByte(v, 1), DisplayEncoder.ToByte(v, 1));
        }
        for (int bits = 0, previous = 0; bits <= BitConverter.SingleToInt32Bits(1f); bits += 1 << 12)
        {
            byte now = ToneMapper.ToByte(BitConverter.Int32BitsToSingle(bits), 1);
            if (now != previous)
            {
                int low = bits - (1 << 12), high = bits;
                while (low < high)
                {
                    int middle = low + (high - low) / 2;
                    if (ToneMapper.ToByte(BitConverter.Int32BitsToSingle(middle), 1) == now) high = middle;
                    else low = middle + 1;
                }
                for (int near = low - 3; near <= low + 3; near++)
                {
                    float v = BitConverter.Int32BitsToSingle(near);
                    Assert.Equal(ToneMapper.ToByte(v, 1), DisplayEncoder.ToByte(v, 1));
                }
            }
            previous = now;
        }
        foreach (float v in new[] { 0f, -0f, -1f, float.NaN, float.PositiveInfinity, float.NegativeInfinity, float.Epsilon, 1f, 1e30f })
            Assert.Equal(ToneMapper.ToByte(v, 1), DisplayEncoder.ToByte(v, 1));
        var random = new Random(5);
        foreach (float exposure in new[] { 0.25f, 1 / MathF.Sqrt(2), MathF.Sqrt(2), 8f })
            for (int i = 0; i < 25_000; i++)
            {
                float v = random.NextSingle() * 1.5f;
                Assert.Equal(ToneMapper.ToByte(v, exposure), DisplayEncoder.ToByte(v, exposure));
            }
    }
}
