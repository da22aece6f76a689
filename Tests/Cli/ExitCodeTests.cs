using Xunit;
using PathTracing.Rendering.Cli;

namespace PathTracing.Tests.Cli;

/// <summary>Each kind of mistake has its exit code and a message that says what was wrong; none prints a stack trace.</summary>
public sealed class ExitCodeTests
{
    [Theory]
    [InlineData("--size", "0x5")]
    [InlineData("--size", "abc")]
    [InlineData("--size", "-4x4")]
    [InlineData("--spp", "-3")]
    [InlineData("--spp", "0")]
    [InlineData("--spp", "many")]
    [InlineData("--time", "soon")]
    [InlineData("--time", "0s")]
    [InlineData("--time", "-2s")]
    [InlineData("--threads", "0")]
    [InlineData("--spf", "1.5")]
    [InlineData("--exposure", "-1")]
    [InlineData("--seed", "-1")]
    [InlineData("--aperture", "-0.1")]
    [InlineData("--aperture", "NaN")]
    [InlineData("--focus-distance", "0")]
    [InlineData("--focus-distance", "far")]
    [InlineData("--focus-distance", "Infinity")]
    public void A_bad_value_exits_2_and_names_the_option_and_the_value(string option, string value)
    {
        using var folder = new TemporaryFolder();
        var args = new List<string> { "render", "--scene", "cornell", "--out", folder.File("x.png"), option, value };
        if (option != "--size") args.AddRange(["--size", "8x8"]);
        if (option != "--spp") args.AddRange(["--spp", "1"]);
        CliRun run = CliRun.Of([.. args]);
        Assert.Equal(ExitCodes.Usage, run.ExitCode);
        Assert.Contains(option, run.Error);
        Assert.Contains(value, run.Error);
        AssertNoStackTrace(run);
        Assert.Empty(folder.Entries());
    }

    [Theory]
    [InlineData("render", "--frobnicate")]
    [InlineData("render", "stray")]
    [InlineData("bench", "--nope")]
    [InlineData("paint")]
    public void An_unknown_option_or_command_exits_2_and_is_named(params string[] args)
    {
        CliRun run = CliRun.Of(args);
        Assert.Equal(ExitCodes.Usage, run.ExitCode);
        Assert.Contains(args[^1], run.Error);
        AssertNoStackTrace(run);
    }

    [Fact]
    public void An_output_extension_other_than_png_or_pfm_exits_2()
    {
        using var folder = new TemporaryFolder();
        CliRun run = CliRun.Of("render", "--scene", "cornell", "--size", "8x8", "--spp", "1", "--out", folder.File("x.jpg"));
        Assert.Equal(ExitCodes.Usage, run.ExitCode);
        Assert.Contains("x.jpg", run.Error);
        Assert.Empty(folder.Entries());
    }

    [Theory]
    [InlineData("render")]
    [InlineData("bench")]
    [InlineData("window")]
    public void An_unknown_kernel_exits_2_and_lists_the_known_kernels(string command)
    {
        CliRun run = CliRun.Of(command, "--scene", "cornell", "--kernel", "method3", "--size", "8x8");
        Assert.Equal(ExitCodes.Usage, run.ExitCode);
        Assert.Contains("method3", run.Error);
        Assert.Contains("method2", run.Error);
        Assert.Contains("pathtracer", run.Error);
        AssertNoStackTrace(run);
    }

    [Theory]
    [InlineData("render")]
    [InlineData("bench")]
    [InlineData("window")]
    public void An_unknown_scene_name_exits_2_and_lists_the_scenes(string command)
    {
        CliRun run = CliRun.Of(command, "--scene", "no-such-scene", "--size", "8x8");
        Assert.Equal(ExitCodes.Usage, run.ExitCode);
        Assert.Contains("--scene", run.Error);
        Assert.Contains("no-such-scene", run.Error);
        foreach (string scene in new[] { "lecture", "cornell", "furnace" }) Assert.Contains(scene, run.Error);
        AssertNoStackTrace(run);
    }

    [Fact]
    public void An_output_in_a_missing_folder_exits_4_and_leaves_nothing_behind()
    {
        using var folder = new TemporaryFolder();
        string missing = folder.File("missing");
        CliRun run = CliRun.Of("render", "--scene", "cornell", "--size", "8x8", "--spp", "1", "--out", Path.Combine(missing, "out.png"));
        Assert.Equal(ExitCodes.Output, run.ExitCode);
        Assert.Contains("missing", run.Error);
        Assert.False(Directory.Exists(missing));
        Assert.Empty(folder.Entries());
    }

    [Fact]
    public void An_output_that_is_a_folder_exits_4_before_rendering()
    {
        using var folder = new TemporaryFolder();
        string blocked = folder.File("out.pfm");
        Directory.CreateDirectory(blocked);
        CliRun run = RenderTo(blocked);
        Assert.Equal(ExitCodes.Output, run.ExitCode);
        Assert.Contains($"'{blocked}': it is a folder", run.Error);
        AssertBeforeRendering(run);
        Assert.Equal(["out.pfm"], folder.Entries());
        Assert.Empty(Directory.EnumerateFileSystemEntries(blocked));
    }

    [Fact]
    public void An_output_under_a_regular_file_exits_4_before_rendering_and_says_it_is_a_file()
    {
        using var folder = new TemporaryFolder();
        File.WriteAllText(folder.File("notes.txt"), "a file, not a folder");
        string path = Path.Combine(folder.File("notes.txt"), "out.png");
        CliRun run = RenderTo(path);
        Assert.Equal(ExitCodes.Output, run.ExitCode);
        Assert.Contains($"'{folder.File("notes.txt")}' is a file, not a folder", run.Error);
        Assert.Contains(path, run.Error);
        AssertBeforeRendering(run);
        Assert.Equal(["notes.txt"], folder.Entries());
    }

    [Fact]
    public void An_output_in_a_folder_that_takes_no_files_exits_4_before_rendering_naming_the_users_path()
    {
        // /proc takes no new files, even for root (a chmod-ed folder would not stop root).
        if (!OperatingSystem.IsLinux() || !Directory.Exists("/proc/self")) Assert.Skip("needs Linux's /proc");
        CliRun run = RenderTo("/proc/out.pfm");
        Assert.Equal(ExitCodes.Output, run.ExitCode);
        Assert.Contains("'/proc/out.pfm'", run.Error);
        AssertBeforeRendering(run);
        Assert.False(File.Exists("/proc/out.pfm"));
    }

    [Fact]
    [System.Runtime.Versioning.UnsupportedOSPlatform("windows")]
    public void An_output_in_a_read_only_folder_exits_4_before_rendering()
    {
        if (OperatingSystem.IsWindows()) Assert.Skip("Unix permissions");
        if (Environment.UserName == "root" || Environment.GetEnvironmentVariable("USER") == "root")
            Assert.Skip("running as root, which may write into a read-only folder (the /proc test covers the probe)");
        using var folder = new TemporaryFolder();
        string locked = folder.File("locked");
        Directory.CreateDirectory(locked);
        File.SetUnixFileMode(locked, UnixFileMode.UserRead | UnixFileMode.UserExecute);
        try
        {
            CliRun run = RenderTo(Path.Combine(locked, "out.pfm"));
            Assert.Equal(ExitCodes.Output, run.ExitCode);
            Assert.Contains("not writable", run.Error);
            AssertBeforeRendering(run);
            Assert.Empty(Directory.EnumerateFileSystemEntries(locked));
        }
        finally
        {
            File.SetUnixFileMode(locked, UnixFileMode.UserRead | UnixFileMode.UserWrite | UnixFileMode.UserExecute);
        }
    }

    [Fact]
    public void A_234_character_file_name_is_written_and_leaves_no_temporary_file()
    {
        using var folder = new TemporaryFolder();
        string name = new string('n', 230) + ".pfm";
        CliRun run = RenderTo(folder.File(name));
        Assert.True(run.ExitCode == ExitCodes.Ok, run.ToString());
        Assert.Equal([name], folder.Entries());
    }

    [Fact]
    public void A_file_name_longer_than_255_bytes_exits_4_before_rendering()
    {
        using var folder = new TemporaryFolder();
        string name = new string('n', 252) + ".pfm";
        CliRun run = RenderTo(folder.File(name));
        Assert.Equal(ExitCodes.Output, run.ExitCode);
        Assert.Contains("256 bytes", run.Error);
        AssertBeforeRendering(run);
        Assert.Empty(folder.Entries());
    }

    [Fact]
    public void Out_of_memory_exits_1_saying_so_with_a_suggestion()
    {
        var error = new StringWriter();
        int code = global::PathTracing.Rendering.Cli.Cli.Guard(new CliContext(new StringWriter(), error),
            () => throw new OutOfMemoryException("Array dimensions exceeded supported range."));
        Assert.Equal(ExitCodes.Unexpected, code);
        Assert.StartsWith("error: out of memory: ", error.ToString());
        Assert.Contains("--size", error.ToString());
        Assert.DoesNotContain("unexpected", error.ToString());
    }

    [Fact]
    public void A_scene_file_that_cannot_be_loaded_exits_3_and_names_the_file()
    {
        using var folder = new TemporaryFolder();
        string file = folder.File("broken.xml");
        File.WriteAllText(file, "<scene version=\"3.0.0\"><shape type=\"nonsense\"");
        CliRun run = CliRun.Of("render", "--scene", file, "--size", "8x8", "--spp", "1", "--out", folder.File("x.png"));
        Assert.Equal(ExitCodes.Scene, run.ExitCode);
        Assert.Contains("broken.xml", run.Error);
        AssertNoStackTrace(run);
        Assert.Equal(["broken.xml"], folder.Entries());
    }

    [Fact]
    public void An_unexpected_exception_exits_1_with_its_message_and_no_stack_trace()
    {
        var error = new StringWriter();
        int code = global::PathTracing.Rendering.Cli.Cli.Guard(new CliContext(new StringWriter(), error),
            () => throw new NullReferenceException("a kernel bug"));
        Assert.Equal(ExitCodes.Unexpected, code);
        Assert.Contains("a kernel bug", error.ToString());
        Assert.DoesNotContain("   at ", error.ToString());
    }

    [Theory]
    [InlineData("--help")]
    [InlineData("render", "--help")]
    [InlineData("bench", "-h")]
    public void Help_is_printed_on_stdout_and_exits_0(params string[] args)
    {
        CliRun run = CliRun.Of(args);
        Assert.Equal(ExitCodes.Ok, run.ExitCode);
        Assert.Contains("Usage:", run.Out);
        Assert.Contains("--scene", run.Out);
    }

    private static CliRun RenderTo(string path) =>
        CliRun.Of("render", "--scene", "furnace", "--size", "8x8", "--spp", "1", "--out", path);

    /// <summary>No progress line: the check came before the render, not after it.</summary>
    private static void AssertBeforeRendering(CliRun run)
    {
        Assert.DoesNotContain("100%", run.Error);
        Assert.DoesNotContain(".tmp", run.Error);
        AssertNoStackTrace(run);
    }

    private static void AssertNoStackTrace(CliRun run)
    {
        Assert.DoesNotContain("   at ", run.Error);
        Assert.DoesNotContain("Exception", run.Error);
    }
}
