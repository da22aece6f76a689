using Xunit;
namespace PathTracing.Tests.Cli;

public sealed class BenchCommandTests
{
    [Fact]
    public void Bench_prints_one_table_row_per_kernel_with_the_speed_columns()
    {
        CliRun run = CliRun.Of("bench", "--scene", "furnace", "--size", "8x8", "--seconds", "50ms", "--warmup", "10ms", "--all");
        Assert.True(run.ExitCode == 0, run.ToString());
        foreach (string column in new[] { "ms/frame", "frames/s", "Msamples/s", "Mrays/s", "Mrays/s/core", "Mrays/CPU-s" })
            Assert.Contains(column, run.Out);
        foreach (string kernel in new[] { "method1", "method2", "pathtracer" })
            Assert.Contains($"| {kernel} ", run.Out);
    }

    /// <summary>On cornell at its size the reference is Mitsuba's; the slides' path tracer comes first, as the yardstick.</summary>
    [Fact]
    public void Bench_efficiency_measures_each_kernel_against_the_slides_path_tracer()
    {
        CliRun run = CliRun.Of("bench", "--efficiency", "--scene", "cornell", "--kernel", "pathtracer.nee", "--seconds", "50ms", "--warmup", "10ms");
        Assert.True(run.ExitCode == 0, run.ToString());
        Assert.Contains("cbox-boxes.path.pfm", run.Out);
        foreach (string column in new[] { "Msamples/s", "Msamples/CPU-s", "rays/sample", "variance", "variance x lower", "efficiency x" })
            Assert.Contains(column, run.Out);
        string[] rows = run.Out.Split('\n').Where(line => line.StartsWith("| pathtracer", StringComparison.Ordinal)).ToArray();
        Assert.Equal(2, rows.Length);
        Assert.StartsWith("| pathtracer ", rows[0]);
        Assert.EndsWith("1.00 |         1.00 |", rows[0].TrimEnd());
        Assert.StartsWith("| pathtracer.nee ", rows[1]);
    }

    /// <summary>Where the scene has no reference of Mitsuba's, one is rendered by pathtracer.nee and saved, with its variance; the next run reads it.</summary>
    [Fact]
    public void Bench_efficiency_renders_a_missing_reference_once()
    {
        using var folder = new TemporaryFolder();
        string reference = folder.File("furnace.pfm");
        string[] args = ["bench", "--efficiency", "--scene", "furnace", "--size", "16x16", "--kernel", "pathtracer.cosine",
            "--seconds", "20ms", "--warmup", "10ms", "--reference", reference, "--reference-spp", "16"];
        CliRun first = CliRun.Of(args);
        Assert.True(first.ExitCode == 0, first.ToString());
        Assert.Contains("saved as", first.Error);
        Assert.Equal(["furnace.pfm", "furnace.variance.pfm"], folder.Entries());
        CliRun second = CliRun.Of(args);
        Assert.True(second.ExitCode == 0, second.ToString());
        Assert.DoesNotContain("saved as", second.Error);
        Assert.Contains("| pathtracer.cosine ", second.Out);
    }

    [Fact]
    public void Bench_rejects_all_together_with_a_kernel()
    {
        CliRun run = CliRun.Of("bench", "--scene", "furnace", "--all", "--kernel", "method1", "--seconds", "10ms");
        Assert.Equal(2, run.ExitCode);
        Assert.Contains("--all", run.Error);
    }
}
