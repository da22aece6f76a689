using System.Runtime.InteropServices;

namespace PathTracing.Rendering.Window;

/// <summary>
/// Projector mode: where the rendered picture (a fixed size, the scene's or <c>--size</c>) sits in a window of
/// any size. It is scaled by the largest factor that fits, keeping its aspect ratio, and centred, with black
/// bars on the other sides (a letterbox). The window's pixels map back to image pixels through the same
/// arithmetic the picture is drawn with, so the I probe names the pixel under the mouse.
/// </summary>
public readonly record struct Letterbox
{
    public Letterbox(int imageWidth, int imageHeight, int windowWidth, int windowHeight)
    {
        if (imageWidth <= 0 || imageHeight <= 0 || windowWidth <= 0 || windowHeight <= 0)
            throw new ArgumentException($"image {imageWidth}x{imageHeight} and window {windowWidth}x{windowHeight} must be positive");
        (ImageWidth, ImageHeight, WindowWidth, WindowHeight) = (imageWidth, imageHeight, windowWidth, windowHeight);
        // Width-limited when the window is relatively narrower than the image, else height-limited.
        if ((long)windowWidth * imageHeight <= (long)windowHeight * imageWidth)
            (PictureWidth, PictureHeight) = (windowWidth, Math.Max(1, (int)(((long)imageHeight * windowWidth + imageWidth / 2) / imageWidth)));
        else
            (PictureWidth, PictureHeight) = (Math.Max(1, (int)(((long)imageWidth * windowHeight + imageHeight / 2) / imageHeight)), windowHeight);
        Left = (windowWidth - PictureWidth) / 2;
        Top = (windowHeight - PictureHeight) / 2;
    }

    public int ImageWidth { get; }
    public int ImageHeight { get; }
    public int WindowWidth { get; }
    public int WindowHeight { get; }
    /// <summary>The picture's size in the window.</summary>
    public int PictureWidth { get; }
    public int PictureHeight { get; }
    /// <summary>The picture's top-left corner in the window.</summary>
    public int Left { get; }
    public int Top { get; }

    /// <summary>True when the window shows the image pixel for pixel.</summary>
    public bool IsIdentity => ImageWidth == WindowWidth && ImageHeight == WindowHeight;

    /// <summary>
    /// The overlay's font scale: the whole number of times the picture is enlarged (3 for 640x360 shown at
    /// 1920x1080), at least 2 in a window 1200 or more wide, and at most one per 640 pixels of window width.
    /// </summary>
    public int FontScale
    {
        get
        {
            int enlarged = Math.Min(WindowWidth / ImageWidth, WindowHeight / ImageHeight);
            return Math.Clamp(Math.Max(enlarged, WindowWidth >= 1200 ? 2 : 1), 1, Math.Max(1, WindowWidth / 640));
        }
    }

    /// <summary>The image column shown at window column <paramref name="x"/>, or -1 in a bar.</summary>
    public int ImageX(int x) => x < Left || x >= Left + PictureWidth ? -1 : (int)((long)(x - Left) * ImageWidth / PictureWidth);

    /// <summary>The image row shown at window row <paramref name="y"/>, or -1 in a bar.</summary>
    public int ImageY(int y) => y < Top || y >= Top + PictureHeight ? -1 : (int)((long)(y - Top) * ImageHeight / PictureHeight);

    /// <summary>The image pixel under window pixel (<paramref name="x"/>, <paramref name="y"/>), or (-1, -1) outside the picture.</summary>
    public (int X, int Y) ToImage(int x, int y) => ImageX(x) is int ix and >= 0 && ImageY(y) is int iy and >= 0 ? (ix, iy) : (-1, -1);

    /// <summary>
    /// Draws the RGBA image <paramref name="image"/> (rows from the top) into the window-sized <paramref name="window"/>:
    /// each window pixel takes the image pixel <see cref="ToImage"/> names (nearest, so the image's own pixels
    /// show unblurred), the bars black.
    /// </summary>
    public void Draw(ReadOnlySpan<byte> image, Span<byte> window)
    {
        if (IsIdentity)
        {
            image[..(4 * ImageWidth * ImageHeight)].CopyTo(window);
            return;
        }
        ReadOnlySpan<uint> source = MemoryMarshal.Cast<byte, uint>(image);
        Span<uint> target = MemoryMarshal.Cast<byte, uint>(window);
        uint black = BitConverter.IsLittleEndian ? 0xFF000000u : 0x000000FFu;
        var columns = new int[PictureWidth];
        for (int x = 0; x < PictureWidth; x++) columns[x] = ImageX(Left + x);
        int previous = -1;
        for (int y = 0; y < WindowHeight; y++)
        {
            Span<uint> row = target.Slice(y * WindowWidth, WindowWidth);
            int iy = ImageY(y);
            if (iy < 0)
            {
                row.Fill(black);
                continue;
            }
            if (iy == previous)
            {
                target.Slice((y - 1) * WindowWidth, WindowWidth).CopyTo(row);
                continue;
            }
            row[..Left].Fill(black);
            row[(Left + PictureWidth)..].Fill(black);
            ReadOnlySpan<uint> line = source.Slice(iy * ImageWidth, ImageWidth);
            Span<uint> picture = row.Slice(Left, PictureWidth);
            for (int x = 0; x < picture.Length; x++) picture[x] = line[columns[x]];
            previous = iy;
        }
    }
}
