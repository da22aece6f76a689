using System.Text.RegularExpressions;
using PathTracing.Rendering.Cli;

namespace PathTracing.Tests.Cli;

/// <summary>
/// The first tenth of a second of a timed render: warmed up before the clock, and shown by <c>bench</c>. Speed itself is
/// never asserted (docs/PERFORMANCE.md); these check that the measurement is there and says what it did.
/// </summary>
public sealed partial class FirstTenthTests
{
    [Fact]
    public void Bench_prints_each_kernels_first_tenth_of_a_second_beside_its_steady_state()
    {
        CliRun run = CliRun.Of("bench", "--scene", "furnace", "--size", "8x8", "--seconds", "50ms", "--warmup", "10ms", "--kernel", "method2");
        Assert.True(run.ExitCode == 0, run.ToString());
        Match line = FirstTenthLine().Match(run.Out);
        Assert.True(line.Success, run.Out);
        Assert.Equal("method2", line.Groups["kernel"].Value);
    }

    [Fact]
    public void The_renderer_starts_tiering_up_at_once_so_its_warm_up_can_wait_for_the_jit()
    {
        // The test host keeps the runtime's default (tiering starts after 100 ms without new methods); the program does not.
        Assert.False(Warmup.TiersUpAtOnce);
        string config = File.ReadAllText(Path.Combine(AppContext.BaseDirectory, "PathTracing.Renderer.runtimeconfig.json"));
        Assert.Matches("\"System.Runtime.TieredCompilation.CallCountingDelayMs\": 0", config);
        Assert.Matches("\"System.Runtime.TieredPGO\": true", config);
    }

    [Fact]
    public void A_timed_render_says_how_long_it_warmed_up_before_the_clock()
    {
        using var folder = new TemporaryFolder();
        using var program = new RendererProcess(["render", "--scene", "furnace", "--size", "16x16", "--time", "50ms", "--out", folder.File("r.png")]);
        Assert.Equal(0, program.WaitForExit(TimeSpan.FromSeconds(60)));
        // Its stdout is read to the end asynchronously, which may finish a moment after the process.
        Assert.True(SpinWait.SpinUntil(() => program.Output.Length > 0, TimeSpan.FromSeconds(10)), program.ToString());
        Assert.Matches(@"\(after a \d+\.\d\d s warm-up\)", program.Output);
    }

    [GeneratedRegex(@"first 0\.1 s  (?<kernel>\S+): \d+ frames in \d\.\d+ s, \d+\.\d\d Mrays/s = \d+% of the steady state's .* after a \d\.\d+ s warm-up before the clock")]
    private static partial Regex FirstTenthLine();
}
