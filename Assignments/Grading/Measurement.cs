using PathTracing.Kernels;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// A kernel's estimates along each probe ray: per probe and channel the mean of a fixed number of
/// samples and the variance of that mean, plus counts of samples no radiance can be (NaN, infinite,
/// negative), and the rays each sample traced. Sample s of probe i draws from the stream (seed, s, i), so a
/// measurement is the same on any number of threads.
/// </summary>
public sealed class Measurement
{
    private Measurement(int probes, int samples)
    {
        Mean = new double[3 * probes];
        VarianceOfMean = new double[3 * probes];
        RaysPerSample = new double[probes];
        LuminanceVarianceOfMean = new double[probes];
        SamplesPerProbe = samples;
    }

    /// <summary>Mean of probe i, channel c, at index 3 i + c.</summary>
    public double[] Mean { get; }
    public double[] VarianceOfMean { get; }
    /// <summary>Per probe, the variance of the mean of the samples' luminance (the channels' variances and their covariances together).</summary>
    public double[] LuminanceVarianceOfMean { get; }
    /// <summary>Per probe, the mean number of rays (<see cref="Scene.Intersect"/> and <see cref="Scene.IsOccluded"/> calls) a sample traced.</summary>
    public double[] RaysPerSample { get; }
    public int SamplesPerProbe { get; }
    public long InvalidSamples { get; private set; }
    public long NegativeSamples { get; private set; }
    public long TotalSamples => (long)SamplesPerProbe * (Mean.Length / 3);

    /// <summary>Runs <paramref name="kernel"/> <paramref name="samples"/> times along each ray of <paramref name="rays"/>.</summary>
    /// <remarks>
    /// NaN and infinite samples count as black in the mean (as the accumulator does) and are counted. Inside a check
    /// (<see cref="CheckContext.Current"/>) each sample counts as progress, and the loop stops once the check ran out of time.
    /// </remarks>
    public static Measurement Of(IKernel kernel, IReadOnlyList<Ray> rays, int samples, uint seed)
    {
        var m = new Measurement(rays.Count, samples);
        var invalid = new long[rays.Count];
        var negative = new long[rays.Count];
        CheckContext? context = CheckContext.Current;
        context?.Plan((long)samples * rays.Count);
        Workers.For(rays.Count, i =>
        {
            Span<double> sum = stackalloc double[3], squares = stackalloc double[3];
            double luminance = 0, luminanceSquares = 0;
            sum.Clear();
            squares.Clear();
            long raysBefore = RayCounter.OnThisThread;
            for (int s = 0; s < samples; s++)
            {
                context?.ThrowIfCancelled();
                var rng = new Rng(seed, (uint)s, (uint)i);
                System.Numerics.Vector3 L = kernel.Sample(rays[i], ref rng);
                context?.Done(1);
                if (!float.IsFinite(L.X) || !float.IsFinite(L.Y) || !float.IsFinite(L.Z))
                {
                    invalid[i]++;
                    continue;
                }
                if (L.X < 0 || L.Y < 0 || L.Z < 0) negative[i]++;
                sum[0] += L.X;
                sum[1] += L.Y;
                sum[2] += L.Z;
                squares[0] += (double)L.X * L.X;
                squares[1] += (double)L.Y * L.Y;
                squares[2] += (double)L.Z * L.Z;
                double y = RTTools.Luminance(L.X, L.Y, L.Z);
                luminance += y;
                luminanceSquares += y * y;
            }
            m.RaysPerSample[i] = (double)(RayCounter.OnThisThread - raysBefore) / samples;
            double meanLuminance = luminance / samples;
            m.LuminanceVarianceOfMean[i] = samples > 1 ? Math.Max(0, (luminanceSquares - samples * meanLuminance * meanLuminance) / (samples - 1)) / samples : 0;
            for (int c = 0; c < 3; c++)
            {
                double mean = sum[c] / samples;
                m.Mean[3 * i + c] = mean;
                m.VarianceOfMean[3 * i + c] = samples > 1 ? Math.Max(0, (squares[c] - samples * mean * mean) / (samples - 1)) / samples : 0;
            }
        });
        m.InvalidSamples = invalid.Sum();
        m.NegativeSamples = negative.Sum();
        return m;
    }

    /// <summary>
    /// Writes the measurement as text (invariant, round-trip doubles): the student edition ships the reference kernel's
    /// measurements this way, since it has no reference kernel to measure (<see cref="StoredReferences"/>).
    /// </summary>
    public void Write(TextWriter writer)
    {
        var c = System.Globalization.CultureInfo.InvariantCulture;
        int probes = Mean.Length / 3;
        writer.WriteLine(string.Join(' ', probes.ToString(c), SamplesPerProbe.ToString(c), InvalidSamples.ToString(c), NegativeSamples.ToString(c)));
        for (int i = 0; i < probes; i++)
        {
            IEnumerable<double> row = Mean.Skip(3 * i).Take(3).Concat(VarianceOfMean.Skip(3 * i).Take(3))
                .Append(LuminanceVarianceOfMean[i]).Append(RaysPerSample[i]);
            writer.WriteLine(string.Join(' ', row.Select(v => v.ToString("R", c))));
        }
    }

    /// <summary>Reads what <see cref="Write"/> wrote.</summary>
    public static Measurement Read(TextReader reader)
    {
        var c = System.Globalization.CultureInfo.InvariantCulture;
        string[] NextLine() => (reader.ReadLine() ?? throw new InvalidDataException("a stored measurement ends early")).Split(' ');
        string[] head = NextLine();
        var m = new Measurement(int.Parse(head[0], c), int.Parse(head[1], c))
        {
            InvalidSamples = long.Parse(head[2], c),
            NegativeSamples = long.Parse(head[3], c),
        };
        for (int i = 0; i < m.RaysPerSample.Length; i++)
        {
            double[] row = NextLine().Select(v => double.Parse(v, c)).ToArray();
            for (int k = 0; k < 3; k++) (m.Mean[3 * i + k], m.VarianceOfMean[3 * i + k]) = (row[k], row[3 + k]);
            (m.LuminanceVarianceOfMean[i], m.RaysPerSample[i]) = (row[6], row[7]);
        }
        return m;
    }
}
