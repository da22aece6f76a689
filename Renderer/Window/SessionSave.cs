using System.Diagnostics;

namespace PathTracing.Rendering.Window;

/// <summary>P: the session saves the average as shown (PNG) and linear (PFM).</summary>
public sealed partial class LiveSession
{
    private void Save(bool isSplit, int single, int leftIndex, int rightIndex, float shownExposure)
    {
        string kernel = isSplit ? $"{Kernels[leftIndex].Name}-vs-{Kernels[rightIndex].Name}" : Kernels[single].Name;
        string baseName = ScreenshotWriter.BaseName(Scene.Name, kernel, left.SamplesPerPixel);
        string note;
        IReadOnlyList<string> paths = [];
        try
        {
            paths = ScreenshotWriter.Write(outputFolder, baseName, Average(isSplit), shownExposure);
            note = $"saved {string.Join(" and ", paths.Select(Path.GetFileName))}";
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or ArgumentException)
        {
            note = $"could not save {baseName}: {e.Message}";
        }
        Console.WriteLine(note);
        lock (gate)
        {
            savedPaths = paths;
            message = note;
            messageUntil = Stopwatch.GetTimestamp() + 4 * Stopwatch.Frequency;
        }
    }

    /// <summary>The linear average on screen: the left accumulator's, with the right half's columns in the split screen.</summary>
    private PathTracing.Imaging.Image Average(bool isSplit)
    {
        var image = left.ToImage();
        if (!isSplit) return image;
        for (int y = 0; y < image.Height; y++)
            for (int x = image.Width / 2; x < image.Width; x++)
                image[x, y] = right.Average(x, y);
        return image;
    }
}
