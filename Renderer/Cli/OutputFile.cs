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
/// folder (checked before rendering, exit 4), and the write itself through <see cref="AtomicFile"/>,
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

    /// <summary>Fails early (before minutes of rendering) when the output's folder does not exist.</summary>
    public static void CheckFolder(string path)
    {
        string folder = Path.GetDirectoryName(Path.GetFullPath(path)) ?? ".";
        if (!Directory.Exists(folder))
            throw new CliException(ExitCodes.Output, $"cannot write '{path}': folder '{folder}' does not exist");
    }

    /// <summary>Writes <paramref name="image"/> to <paramref name="path"/> in its format, completely or not at all.</summary>
    public static void Write(string path, Image image, float exposure)
    {
        OutputFormat format = FormatOf(path);
        try
        {
            AtomicFile.Write(path, stream =>
            {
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
