using System.Collections.Concurrent;
using BenchmarkDotNet.Columns;
using BenchmarkDotNet.Configs;
using BenchmarkDotNet.Reports;
using BenchmarkDotNet.Running;

namespace PathTracing.Benchmarks;

/// <summary>Adds the <see cref="RaysPerSecondColumn"/> to a benchmark class's table.</summary>
public sealed class RaysPerSecondConfig : ManualConfig
{
    public RaysPerSecondConfig() => AddColumn(new RaysPerSecondColumn());
}

/// <summary>
/// Millions of rays per second, the figure: for <see cref="SceneIntersectBenchmarks"/> one ray per
/// operation; for <see cref="FrameBenchmarks"/> the frame's rays as <see cref="FrameRenderer"/> counts them.
/// </summary>
public sealed class RaysPerSecondColumn : IColumn
{
    private readonly ConcurrentDictionary<(string, string), double> raysPerFrame = new();

    public string Id => nameof(RaysPerSecondColumn);
    public string ColumnName => "MRays/s";
    public bool AlwaysShow => true;
    public ColumnCategory Category => ColumnCategory.Custom;
    public int PriorityInCategory => 0;
    public bool IsNumeric => true;
    public UnitType UnitType => UnitType.Dimensionless;
    public string Legend => "Millions of rays (Scene.Intersect + Scene.IsOccluded) per second of wall-clock time, all threads together";

    public bool IsAvailable(Summary summary) => true;
    public bool IsDefault(Summary summary, BenchmarkCase benchmarkCase) => false;
    public string GetValue(Summary summary, BenchmarkCase benchmarkCase) => GetValue(summary, benchmarkCase, summary.Style);

    public string GetValue(Summary summary, BenchmarkCase benchmarkCase, SummaryStyle style)
    {
        double? meanNs = summary[benchmarkCase]?.ResultStatistics?.Mean;
        if (meanNs is not > 0) return "-";
        double rays = 1;
        if (benchmarkCase.Descriptor.Type == typeof(FrameBenchmarks))
        {
            string kernel = (string)benchmarkCase.Parameters[nameof(FrameBenchmarks.Kernel)];
            string scene = (string)benchmarkCase.Parameters[nameof(FrameBenchmarks.SceneName)];
            rays = raysPerFrame.GetOrAdd((kernel, scene), key => FrameBenchmarks.RaysPerFrame(key.Item1, key.Item2));
        }
        return (rays / meanNs.Value * 1000).ToString("F2");
    }
}
