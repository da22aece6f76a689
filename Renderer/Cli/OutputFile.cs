using PathTracing.Imaging;

namespace PathTracing.Rendering.Cli;

/// <summary>The image formats <c>--out</c> can write, chosen by the file's extension.</summary>
internal enum OutputFormat
{
    /// <summary><c>.png</c>: tone mapped 8-bit sRGB, for looking at.</summary>
    Png,
    /// <summary><c>.pfm</c>: linear 32-bit float radiance, for comparing with references.</summary>
    Pfm,
}

/// <summary>
/// The render's output file: its format from the extension (checked before rendering, exit 2), its
/// folder, name and permissions (checked before rendering, exit 4), and the write itself through <see cref="AtomicFile"/>,
/// so the file is complete or absent and no temporary file stays behind.
/// </summary>
internal static class OutputFile
{
    /// <summary>The format <paramref name="path"/>'s extension names; any other extension is a usage error.</summary>
    public static OutputFormat FormatOf(string path) => Path.GetExtension(path).ToLowerInvariant() switch
    {
        ".png" => OutputFormat.Png,
        ".pfm" => OutputFormat.Pfm,
        var other => throw new CliException(ExitCodes.Usage,
            $"--out: '{path}' has {(other.Length == 0 ? "no extension" : $"extension '{other}'")}; write .png (tone mapped) or .pfm (linear float)"),
    };

    /// <summary>
    /// Fails early (before minutes of rendering, exit 4) when <paramref name="path"/> cannot be written:
    /// its folder is missing or is a file, the path is a folder, the name is longer than the file system
    /// allows, or the folder does not let a file be created (a probe file is created and deleted there).
    /// The messages name <paramref name="path"/>, never a temporary file.
    /// </summary>
    public static void CheckWritable(string path)
    {
        string full = Path.GetFullPath(path);
        string folder = Path.GetDirectoryName(full) ?? ".";
        if (!Directory.Exists(folder))
        {
            string? existing = folder;
            while (existing is not null && !Path.Exists(existing)) existing = Path.GetDirectoryName(existing);
            throw new CliException(ExitCodes.Output, existing is not null && File.Exists(existing)
                ? $"cannot write '{path}': '{existing}' is a file, not a folder"
                : $"cannot write '{path}': folder '{folder}' does not exist");
        }
        if (Directory.Exists(full))
            throw new CliException(ExitCodes.Output, $"cannot write '{path}': it is a folder");
        int nameBytes = System.Text.Encoding.UTF8.GetByteCount(Path.GetFileName(full));
        if (nameBytes > AtomicFile.MaxNameBytes)
            throw new CliException(ExitCodes.Output,
                $"cannot write '{path}': its name is {nameBytes} bytes long, file systems allow {AtomicFile.MaxNameBytes}");
        try
        {
            AtomicFile.Probe(full);
        }
        catch (UnauthorizedAccessException e)
        {
            throw new CliException(ExitCodes.Output, $"cannot write '{path}': folder '{folder}' is not writable (permission denied)", e);
        }
        catch (IOException e)
        {
            string message = e.Message.StartsWith("cannot write", StringComparison.Ordinal) ? e.Message : $"cannot write '{path}': {e.Message}";
            throw new CliException(ExitCodes.Output, message, e);
        }
    }

    /// <summary>Writes <paramref name="image"/> to <paramref name="path"/> in its format, completely or not at all.</summary>
    public static void Write(string path, Image image, float exposure)
    {
        OutputFormat format = FormatOf(path);
        try
        {
            AtomicFile.Write(path, file =>
            {
                Stream stream = TestHooks.PausingWrite(file, path);
                if (format == OutputFormat.Png) PngFile.Write(stream, image, exposure);
                else Pfm.Write(stream, image);
            });
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            string message = e.Message.StartsWith("cannot write", StringComparison.Ordinal) ? e.Message : $"cannot write '{path}': {e.Message}";
            throw new CliException(ExitCodes.Output, message, e);
        }
    }
}
