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
}
