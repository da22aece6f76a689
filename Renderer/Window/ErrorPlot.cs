namespace PathTracing.Rendering.Window;

/// <summary>
/// The overlay's log-log plot of the error against the reference over rendering time (<see cref="ErrorHistory"/>),
/// drawn straight into the window's RGBA frame: one curve per kernel on screen (the first yellow, the split
/// screen's right kernel blue), decade ticks on both axes, and a dashed line of slope -1/2 through the newest
/// point, 1/sqrt(t), which an unbiased kernel's error follows.
/// </summary>
internal static class ErrorPlot
{
    public static readonly (byte R, byte G, byte B)[] Colours = [(255, 200, 40), (70, 190, 255)];
    private static readonly (byte R, byte G, byte B) Axis = (170, 170, 170), Guide = (200, 200, 200);

    /// <summary>The plot's box for a picture at (<paramref name="left"/>, <paramref name="top"/>) of that size: its bottom-right corner, above the split screen's labels.</summary>
    public static (int X, int Y, int Width, int Height) Box(int left, int top, int pictureWidth, int pictureHeight, int scale)
    {
        int width = Math.Max(84 * scale, pictureWidth * 3 / 10), height = width * 2 / 3;
        int margin = 3 * scale, labels = (BitmapFont.LineHeight + 3) * scale;
        return (left + pictureWidth - width - margin, top + pictureHeight - height - margin - labels, width, height);
    }

    /// <summary>Draws <paramref name="curves"/> (seconds, error) into the box; nothing when no curve has a point.</summary>
    public static void Draw(byte[] rgba, int width, int height, (int X, int Y, int Width, int Height) box,
        (double Seconds, double Error)[][] curves, int scale)
    {
        var all = curves.SelectMany(c => c).ToArray();
        if (all.Length == 0) return;
        double xLow = Math.Log10(all.Min(p => p.Seconds)), xHigh = Math.Log10(all.Max(p => p.Seconds));
        double yLow = Math.Log10(all.Min(p => p.Error)) - 0.05, yHigh = Math.Log10(all.Max(p => p.Error)) + 0.05;
        if (xHigh - xLow < 1) xHigh = xLow + 1;
        if (yHigh - yLow < 1) yLow = yHigh - 1;
        // Background: the darkened band the text uses; the caption on top.
        for (int y = Math.Max(0, box.Y); y < Math.Min(height, box.Y + box.Height); y++)
            for (int x = Math.Max(0, box.X); x < Math.Min(width, box.X + box.Width); x++)
            {
                int i = 4 * (y * width + x);
                rgba[i] = (byte)(rgba[i] * 2 / 5);
                rgba[i + 1] = (byte)(rgba[i + 1] * 2 / 5);
                rgba[i + 2] = (byte)(rgba[i + 2] * 2 / 5);
            }
        int pad = 3 * scale, caption = BitmapFont.LineHeight * scale;
        BitmapFont.DrawLine(rgba, width, height, box.X + pad, box.Y + pad, "error vs time", scale);
        int plotLeft = box.X + pad, plotRight = box.X + box.Width - pad, plotTop = box.Y + pad + caption, plotBottom = box.Y + box.Height - pad;
        if (plotRight - plotLeft < 8 || plotBottom - plotTop < 8) return;
        int Px(double logSeconds) => plotLeft + (int)Math.Round((logSeconds - xLow) / (xHigh - xLow) * (plotRight - plotLeft));
        int Py(double logError) => plotBottom - (int)Math.Round((logError - yLow) / (yHigh - yLow) * (plotBottom - plotTop));
        void Clip(int x0, int y0, int x1, int y1, (byte, byte, byte) colour, int thickness, bool dashed) =>
            Line(rgba, width, height, x0, y0, x1, y1, colour, thickness, dashed, (plotLeft, plotTop, plotRight, plotBottom));
        Clip(plotLeft, plotBottom, plotRight, plotBottom, Axis, 1, false);
        Clip(plotLeft, plotTop, plotLeft, plotBottom, Axis, 1, false);
        for (int k = (int)Math.Ceiling(xLow); k <= xHigh; k++) Clip(Px(k), plotBottom, Px(k), plotBottom - 3 * scale, Axis, 1, false);
        for (int k = (int)Math.Ceiling(yLow); k <= yHigh; k++) Clip(plotLeft, Py(k), plotLeft + 3 * scale, Py(k), Axis, 1, false);
        // 1/sqrt(t) through the newest point of the longest curve.
        var anchor = curves.OrderByDescending(c => c.Length).First()[^1];
        double ax = Math.Log10(anchor.Seconds), ay = Math.Log10(anchor.Error);
        Clip(Px(xLow), Py(ay - 0.5 * (xLow - ax)), Px(xHigh), Py(ay - 0.5 * (xHigh - ax)), Guide, 1, true);
        for (int c = 0; c < curves.Length; c++)
        {
            var points = curves[c];
            for (int i = 0; i < points.Length; i++)
            {
                int x = Px(Math.Log10(points[i].Seconds)), y = Py(Math.Log10(points[i].Error));
                if (i > 0) Clip(Px(Math.Log10(points[i - 1].Seconds)), Py(Math.Log10(points[i - 1].Error)), x, y, Colours[c], scale, false);
                Clip(x, y - scale, x, y - scale, Colours[c], 2 * scale + 1, false);
            }
        }
    }

    /// <summary>A line of <paramref name="thickness"/> pixels square per step, inside <paramref name="clip"/> (inclusive) and the frame.</summary>
    private static void Line(Span<byte> rgba, int width, int height, int x0, int y0, int x1, int y1, (byte R, byte G, byte B) colour,
        int thickness, bool dashed, (int Left, int Top, int Right, int Bottom) clip)
    {
        int steps = Math.Max(Math.Abs(x1 - x0), Math.Abs(y1 - y0));
        for (int s = 0; s <= steps; s++)
        {
            if (dashed && s / 4 % 2 == 1) continue;
            int x = steps == 0 ? x0 : x0 + (int)Math.Round((double)(x1 - x0) * s / steps);
            int y = steps == 0 ? y0 : y0 + (int)Math.Round((double)(y1 - y0) * s / steps);
            for (int dy = 0; dy < thickness; dy++)
                for (int dx = 0; dx < thickness; dx++)
                {
                    int px = x + dx - thickness / 2, py = y + dy;
                    if (px < clip.Left || px > clip.Right || py < clip.Top || py > clip.Bottom || px >= width || py >= height || px < 0 || py < 0) continue;
                    int i = 4 * (py * width + px);
                    (rgba[i], rgba[i + 1], rgba[i + 2]) = colour;
                }
        }
    }
}
