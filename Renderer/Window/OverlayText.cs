using System.Diagnostics;
using System.Globalization;

namespace PathTracing.Rendering.Window;

/// <summary>How the overlay lays out its text: short readouts share lines, help and messages take their own.</summary>
internal static class OverlayText
{
    /// <summary>
    /// Lines of at most <paramref name="maxWidth"/> pixels: the readouts in <paramref name="items"/> joined two
    /// spaces apart while they fit, then each of <paramref name="ownLines"/> (one key of the help a line, a
    /// message) on lines of its own, wrapped at spaces with the rest indented.
    /// </summary>
    public static List<string> Layout(IEnumerable<string> items, IEnumerable<string> ownLines, int maxWidth, int scale)
    {
        var lines = new List<string>();
        string current = "";
        foreach (string item in items)
        {
            string joined = current.Length == 0 ? item : current + "  " + item;
            if (current.Length > 0 && BitmapFont.Measure(joined, scale) > maxWidth)
            {
                lines.Add(current);
                current = item;
            }
            else current = joined;
        }
        if (current.Length > 0) lines.Add(current);
        foreach (string line in ownLines) lines.AddRange(Wrap(line, maxWidth, scale));
        return lines;
    }

    /// <summary><paramref name="text"/> broken at spaces into lines of at most <paramref name="maxWidth"/> pixels (a longer word stays whole), continuation lines indented.</summary>
    public static IEnumerable<string> Wrap(string text, int maxWidth, int scale)
    {
        const string indent = "    ";
        string current = "";
        foreach (string word in text.Split(' '))
        {
            string joined = current.Length == 0 ? word : current + " " + word;
            if (current.Trim().Length > 0 && BitmapFont.Measure(joined, scale) > maxWidth)
            {
                yield return current;
                current = indent + word;
            }
            else current = joined;
        }
        if (current.Length > 0) yield return current;
    }
}

/// <summary>The session's texts: the probe, the title bar and the overlay's lines.</summary>
public sealed partial class LiveSession
{
    /// <summary>
    /// What the primary ray through the centre of pixel (<paramref name="x"/>, <paramref name="y"/>) hits:
    /// objIdx, distance t and material (Scene.Intersect, Scene.GetMaterial), or null outside the image.
    /// </summary>
    public string? Probe(int x, int y)
    {
        Camera current;
        int w, h;
        lock (gate) (current, w, h) = (camera, width, height);
        if (x < 0 || y < 0 || x >= w || y >= h) return null;
        Ray ray = current.ForImage(w, h).Generate(x + 0.5f, y + 0.5f);
        ray.Time = current.Shutter.Open; // what moves, where it is as the shutter opens
        Scene.Intersect(ref ray);
        if (!ray.Hit) return string.Create(CultureInfo.InvariantCulture, $"({x},{y}) objIdx -1: no hit");
        Material material = Scene.GetMaterial(ray);
        return string.Create(CultureInfo.InvariantCulture,
            $"({x},{y}) objIdx {ray.objIdx} {Scene.Objects[ray.objIdx].Name}  t {ray.t:0.###}  material {material.Name}");
    }

    /// <summary>The title bar: always the readouts (without a window manager's title bar, the overlay shows them).</summary>
    public string Title() =>
        "PathTracer live: " + Stats + "  " + LensReadout() + (ShowInfo ? "  |  " + (Probe(pointerX, pointerY) ?? "move the mouse over the image") : "");

    /// <summary>Every text of the overlay: the readouts, then the lines that stand alone (the tests check the font has them all).</summary>
    internal IEnumerable<string> OverlayLines() => OverlayItems().Concat(OverlayOwnLines());

    /// <summary>The short readouts, which share lines.</summary>
    private IEnumerable<string> OverlayItems()
    {
        FrameStats current = Stats;
        foreach (string line in current.Items()) yield return line;
        yield return LensReadout();
        if (ShowInfo) yield return Probe(pointerX, pointerY) ?? "move the mouse over the image";
    }

    /// <summary>The noise view's caption, a failed kernel's message, a note, and the help, one key a line: each on lines of its own.</summary>
    private IEnumerable<string> OverlayOwnLines()
    {
        bool noise;
        lock (gate) noise = publishedNoise;
        if (noise) yield return NoiseHeatMap.Caption(Stats.Exposure);
        if (Failure is string failed) yield return failed;
        string? note;
        lock (gate) note = message is not null && Stopwatch.GetTimestamp() < messageUntil ? message : null;
        if (note is not null) yield return note;
        if (ShowHelp)
            foreach ((string keys, string action) in KeyHelp.Keys) yield return $"{keys}: {action}";
    }

    /// <summary>The overlay's text lines as drawn on a frame <paramref name="frameWidth"/> pixels wide at <paramref name="scale"/>.</summary>
    internal List<string> OverlayLayout(int frameWidth, int scale) =>
        OverlayText.Layout(OverlayItems(), OverlayOwnLines(), frameWidth - 2 * 3 * scale, scale);
}
