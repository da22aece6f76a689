using System.Xml.Linq;

namespace PathTracing.Scenes.Mitsuba;

public static partial class MitsubaLoader
{
    private sealed partial class Builder
    {
        private void Sampler(XElement element, Scene scene)
        {
            var plugin = new MitsubaPlugin(context, element);
            plugin.CheckChildren();
            int count = plugin.Integer("sample_count", 4, 1, MaxSampleCount);
            // Mitsuba's other samplers stratify, and round the count up to fill their grids (each set_sample_count).
            int rounded = plugin.Type switch
            {
                "independent" => count,
                "stratified" => Square(SmallestWithSquareAtLeast(count, 1, r => r + 1)),
                "multijitter" => Multijittered(count),
                "orthogonal" => Square(SmallestWithSquareAtLeast(count, 2, NextPrime)),
                "ldsampler" => Square(SmallestWithSquareAtLeast(count, 2, r => 2 * r)),
                _ => throw UnsupportedType(context, plugin, "independent", "stratified", "multijitter", "orthogonal", "ldsampler"),
            };
            if (plugin.Type != "independent")
                context.Warn(element, $"sampler \"{plugin.Type}\" is not supported; samples are independent" +
                    (rounded != count ? $", {rounded} a pixel (its sample_count {count} rounded up as Mitsuba rounds it)" : ""));
            if (rounded > MaxSampleCount) throw context.Error(plugin.At("sample_count"), $"sample_count {count} rounds up to {rounded}, more than {MaxSampleCount}");
            scene.DefaultSamplesPerPixel = rounded;
            plugin.WarnUnused();
        }

        private static int Square(int n) => n * n;

        /// <summary>
        /// A stratifying sampler's grid side, as Mitsuba's set_sample_count loops find it: from <paramref name="start"/>, the
        /// first side in the sequence <paramref name="next"/> makes (stratified: every number; orthogonal: the primes; ldsampler:
        /// the powers of two) whose square holds <paramref name="count"/>.
        /// </summary>
        private static int SmallestWithSquareAtLeast(int count, int start, Func<int, int> next)
        {
            int side = start;
            while (side * side < count) side = next(side);
            return side;
        }

        private static int NextPrime(int n)
        {
            do n++;
            while (!IsPrime(n));
            return n;
        }

        private static bool IsPrime(int n)
        {
            for (int d = 2; d * d <= n; d++)
                if (n % d == 0) return false;
            return true;
        }

        /// <summary>Mitsuba's multijitter grid: rows the square root of <paramref name="count"/> rounded down, and as many columns as fill it.</summary>
        private static int Multijittered(int count)
        {
            int rows = (int)MathF.Sqrt(count);
            return rows * ((count + rows - 1) / rows);
        }
    }
}
