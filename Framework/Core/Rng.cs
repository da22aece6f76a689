using System.Runtime.CompilerServices;

namespace PathTracing;

/// <summary>
/// The random number generator every kernel draws from: a PCG32 stream whose start is derived
/// from (seed, sample index, pixel) alone, so a pixel's samples do not depend on which thread
/// renders it, and a render is the same bytes on one core or many.
/// </summary>
/// <remarks>
/// The lecturer's template passes a <c>uint seed</c> by reference to <c>RandomFloat(seed)</c>;
/// this struct is that seed with a better generator behind it. Pass it by <c>ref</c>.
/// </remarks>
public struct Rng
{
    private const ulong Multiplier = 6364136223846793005UL;
    private const ulong Increment = 1442695040888963407UL;
    private ulong state;

    /// <summary>A stream for one sample: <paramref name="sampleIndex"/> counts samples of this pixel over all frames.</summary>
    public Rng(uint seed, uint sampleIndex, uint pixel)
        : this(SampleKey(seed, sampleIndex), pixel)
    {
    }

    /// <summary>
    /// The part of a sample's stream start that every pixel shares: a frame renderer computes it once per
    /// frame instead of once per pixel (<see cref="ForPixel"/>).
    /// </summary>
    internal static ulong SampleKey(uint seed, uint sampleIndex) => SplitMix64(((ulong)seed << 32) | sampleIndex);

    /// <summary>The same stream as <c>new Rng(seed, sampleIndex, pixel)</c>, from <see cref="SampleKey"/>(seed, sampleIndex).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static Rng ForPixel(ulong sampleKey, uint pixel) => new(sampleKey, pixel);

    private Rng(ulong sampleKey, uint pixel)
    {
        state = SplitMix64(sampleKey ^ (pixel * 0x9E3779B97F4A7C15UL));
        NextUInt();
    }

    /// <summary>A stream from a single 64-bit seed (tests, scene generation).</summary>
    public Rng(ulong seed)
    {
        state = SplitMix64(seed);
        NextUInt();
    }

    /// <summary>A uniformly distributed 32-bit integer.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public uint NextUInt()
    {
        ulong old = state;
        state = old * Multiplier + Increment;
        uint xorShifted = (uint)(((old >> 18) ^ old) >> 27);
        int rot = (int)(old >> 59);
        return (xorShifted >> rot) | (xorShifted << (-rot & 31));
    }

    /// <summary>A float uniform in [0, 1): the template's <c>RandomFloat()</c>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public float RandomFloat() => (NextUInt() >> 8) * (1f / 16777216f);

    /// <summary>An integer uniform in [0, n).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public int NextInt(int n) => (int)(((ulong)NextUInt() * (ulong)n) >> 32);

    private static ulong SplitMix64(ulong z)
    {
        z += 0x9E3779B97F4A7C15UL;
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9UL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBUL;
        return z ^ (z >> 31);
    }
}
