namespace PathTracing.Tests.Cli;

/// <summary>The students' kernels are on the command line too; one still to be written says so instead of crashing.</summary>
public sealed class StudentKernelCommandTests
{
    [Fact]
    public void List_shows_the_student_kernels()
    {
        CliRun run = CliRun.Of("list");
        Assert.Equal(0, run.ExitCode);
        Assert.Contains("student.method1", run.Out);
    }

    [Fact]
    public void Rendering_an_unwritten_student_kernel_says_it_is_not_written_yet()
    {
        if (Environment.GetEnvironmentVariable("PATHTRACER_GRADE") == "student") Assert.Skip("the student's kernels may be written");
        using var folder = new TemporaryFolder();
        CliRun run = CliRun.Of("render", "--scene", "furnace", "--kernel", "student.method1", "--spp", "1", "--size", "8x8",
            "--out", folder.File("out.png"));
        Assert.Equal(1, run.ExitCode);
        Assert.Contains("not written yet", run.Error);
        Assert.DoesNotContain("AggregateException", run.Error);
        Assert.Empty(folder.Entries());
    }
}
