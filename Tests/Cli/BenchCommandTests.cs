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

    [Fact]
    public void Bench_rejects_all_together_with_a_kernel()
    {
        CliRun run = CliRun.Of("bench", "--scene", "furnace", "--all", "--kernel", "method1", "--seconds", "10ms");
        Assert.Equal(2, run.ExitCode);
        Assert.Contains("--all", run.Error);
    }
}
