namespace PathTracing.Rendering.Window;

/// <summary>The RGBA bytes the window uploads as one texture per frame, rows from the top.</summary>
public sealed class DisplayFrame
{
    public int Width { get; private set; }
    public int Height { get; private set; }
    public byte[] Rgba { get; private set; } = [];

    /// <summary>Makes room for <paramref name="width"/> by <paramref name="height"/> pixels (contents undefined after a size change).</summary>
    public void Resize(int width, int height)
    {
        if (width == Width && height == Height) return;
        Width = width;
        Height = height;
        Rgba = new byte[4 * width * height];
    }
}
