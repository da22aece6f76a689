using Xunit;
using PathTracing.Imaging;

namespace PathTracing.Tests.Cli;

/// <summary>The command line's promise "written completely or not at all" rests on <see cref="AtomicFile"/>.</summary>
public sealed class AtomicFileTests
{
    [Fact]
    public void A_writer_that_fails_midway_leaves_the_old_file_intact_and_no_temporary_file()
    {
        using var folder = new TemporaryFolder();
        string path = folder.File("image.pfm");
        byte[] old = [1, 2, 3, 4, 5];
        File.WriteAllBytes(path, old);

        var failure = Assert.Throws<InvalidOperationException>(() => AtomicFile.Write(path, stream =>
        {
            stream.Write(new byte[1000]);
            stream.Flush();
            throw new InvalidOperationException("disk pretended full");
        }));

        Assert.Equal("disk pretended full", failure.Message);
        Assert.Equal(old, File.ReadAllBytes(path));
        Assert.Equal(["image.pfm"], folder.Entries());
    }

    [Fact]
    public void A_writer_that_succeeds_replaces_the_file_and_leaves_no_temporary_file()
    {
        using var folder = new TemporaryFolder();
        string path = folder.File("image.pfm");
        File.WriteAllBytes(path, [1, 2, 3]);

        AtomicFile.Write(path, stream => stream.Write([9, 8]));

        Assert.Equal([9, 8], File.ReadAllBytes(path));
        Assert.Equal(["image.pfm"], folder.Entries());
    }

    [Theory]
    [InlineData(255, "a")]
    [InlineData(85, "\u3042")] // 85 three-byte characters: 255 bytes
    [InlineData(63, "\U0001F600")] // 63 four-byte characters: 252 bytes
    public void The_longest_names_are_written_their_temporary_name_shortened_to_fit(int count, string character)
    {
        using var folder = new TemporaryFolder();
        string name = string.Concat(Enumerable.Repeat(character, count));
        AtomicFile.Write(folder.File(name), stream => stream.Write([1, 2, 3]));
        Assert.Equal([name], folder.Entries());
        string temporary = AtomicFile.TemporaryName(name, int.MaxValue, "0123abcd");
        Assert.True(System.Text.Encoding.UTF8.GetByteCount(temporary) <= AtomicFile.MaxNameBytes, temporary);
        Assert.True(temporary.IsNormalized(), temporary);
    }

    [Fact]
    public void A_temporary_file_of_a_killed_process_is_removed_by_the_next_write_and_one_of_a_running_process_kept()
    {
        using var folder = new TemporaryFolder();
        int dead = DeadProcessId();
        string stale = $".image.pfm.{dead}.0123abcd.tmp";
        string running = $".image.pfm.1.4567cdef.tmp"; // pid 1 is always running
        File.WriteAllBytes(folder.File(stale), new byte[100]);
        File.WriteAllBytes(folder.File(running), new byte[100]);

        AtomicFile.Write(folder.File("image.pfm"), stream => stream.Write([7]));

        Assert.Equal([running, "image.pfm"], folder.Entries());
    }

    /// <summary>The id of a process that has just ended (the kernel does not hand it out again at once).</summary>
    private static int DeadProcessId()
    {
        using var process = System.Diagnostics.Process.Start(new System.Diagnostics.ProcessStartInfo("dotnet", "--version")
        {
            RedirectStandardOutput = true,
            UseShellExecute = false,
        })!;
        process.StandardOutput.ReadToEnd();
        process.WaitForExit();
        return process.Id;
    }
}
