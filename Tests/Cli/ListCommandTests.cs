using Xunit;
namespace PathTracing.Tests.Cli;

public sealed class ListCommandTests
{
    [Fact]
    public void List_names_every_built_in_scene_and_kernel_with_its_description()
    {
        CliRun run = CliRun.Of("list");
        Assert.Equal(0, run.ExitCode);
        foreach (string name in new[] { "method1", "method2", "pathtracer", "cornell", "furnace", "lecture" })
            Assert.Contains(name, run.Out);
        Assert.Contains("slide 22", run.Out);
        Assert.Contains("Cornell box", run.Out);
    }
}
