using PathTracing.Imaging;
using PathTracing.Rendering.Cli;

namespace PathTracing.Rendering.Figures;

/// <summary>
/// The files <c>figures</c> writes into its folder, named after the scene, so that the figures of several scenes can
/// share one folder: <c>scene-strip.png</c>, <c>scene-error-time.png</c> and <c>.svg</c>, <c>scene-error-spp.png</c> and
/// <c>.svg</c>, <c>scene-points.csv</c>. The folder is made if it is missing and checked, with every file, before anything
/// is rendered (exit 4); each file is written completely or not at all (<see cref="AtomicFile"/>).
/// </summary>
internal sealed class FigureFiles(string folder, string scene)
{
    public string Folder { get; } = folder;
    public string Strip => Path.Combine(Folder, $"{scene}-strip.png");
    public string TimePng => Path.Combine(Folder, $"{scene}-error-time.png");
    public string TimeSvg => Path.Combine(Folder, $"{scene}-error-time.svg");
    public string SamplesPng => Path.Combine(Folder, $"{scene}-error-spp.png");
    public string SamplesSvg => Path.Combine(Folder, $"{scene}-error-spp.svg");
    public string Csv => Path.Combine(Folder, $"{scene}-points.csv");

    public IEnumerable<string> All => [Strip, TimePng, TimeSvg, SamplesPng, SamplesSvg, Csv];

    /// <summary>Makes the folder if it is missing and checks that every file can be written there; exit 4 naming <c>--out</c> when not.</summary>
    public void CheckWritable()
    {
        if (File.Exists(Folder)) throw new CliException(ExitCodes.Output, $"--out: '{Folder}' is a file, not a folder");
        try
        {
            Directory.CreateDirectory(Folder);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or NotSupportedException or ArgumentException)
        {
            throw new CliException(ExitCodes.Output, $"--out: cannot make the folder '{Folder}': {e.Message}", e);
        }
        foreach (string file in All)
        {
            try
            {
                OutputFile.CheckWritable(file);
            }
            catch (CliException e)
            {
                throw new CliException(ExitCodes.Output, $"--out: {e.Message}", e);
            }
        }
    }

    /// <summary>Writes <paramref name="path"/> by <paramref name="write"/>, completely or not at all; exit 4 when it cannot.</summary>
    public static void Write(string path, Action<Stream> write)
    {
        try
        {
            AtomicFile.Write(path, write);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            string message = e.Message.StartsWith("cannot write", StringComparison.Ordinal) ? e.Message : $"cannot write '{path}': {e.Message}";
            throw new CliException(ExitCodes.Output, message, e);
        }
    }

    /// <summary>Writes <paramref name="text"/> as UTF-8, completely or not at all.</summary>
    public static void Write(string path, string text) => Write(path, stream => stream.Write(System.Text.Encoding.UTF8.GetBytes(text)));
}
