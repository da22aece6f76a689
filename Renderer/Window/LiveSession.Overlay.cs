namespace PathTracing.Rendering.Window;

public sealed partial class LiveSession
{
    /// <summary>
    /// Fills <paramref name="frame"/> with what the window shows: the newest published image and, unless
    /// hidden with O, the readouts, help and probe drawn on it. Returns false when nothing changed since the
    /// last call, so the window uploads a texture only when there is something new.
    /// </summary>
    public bool Compose(DisplayFrame frame)
    {
        string overlay = ShowOverlay ? string.Join("\n", OverlayLines()) : "";
        Letterbox box;
        bool noise;
        lock (gate)
        {
            box = PublishedBox();
            noise = publishedNoise; // of the frame drawn here, read with it
            if (publishedSerial == composedSerial && overlay == composedOverlay && frame.Width == box.WindowWidth
                && frame.Height == box.WindowHeight) return false;
            frame.Resize(box.WindowWidth, box.WindowHeight);
            box.Draw(publishedFrame, frame.Rgba); // projector mode: scaled into the window, letterboxed
            composedSerial = publishedSerial;
        }
        composedOverlay = overlay;
        if (overlay.Length > 0) DrawOverlay(frame, box, noise);
        return true;
    }

    private void DrawOverlay(DisplayFrame frame, Letterbox box, bool noise)
    {
        int scale = box.FontScale;
        int lineHeight = BitmapFont.LineHeight * scale, margin = 3 * scale;
        // Readouts wrap to the window's width: at 160x90 they take several short lines.
        List<string> lines = OverlayLayout(frame.Width, scale);
        for (int i = 0; i < lines.Count; i++)
            BitmapFont.DrawLine(frame.Rgba, frame.Width, frame.Height, margin, margin + i * lineHeight, lines[i], scale);
        // The labels follow the frame on screen, which may still be the one from before F was pressed.
        FrameStats shown = Stats;
        if (noise) NoiseHeatMap.DrawLegend(frame, shown.Exposure, scale);
        if (shown.RightEnergy is not null && shown.Kernel.Split(" | ") is [string leftLabel, string rightLabel])
        {
            // The window column where the image's right half starts, and the picture's bottom corners.
            int middle = box.Left + (int)(((long)(box.ImageWidth / 2) * box.PictureWidth + box.ImageWidth - 1) / box.ImageWidth);
            for (int y = box.Top; y < box.Top + box.PictureHeight; y++)
            {
                int p = 4 * (y * frame.Width + middle);
                frame.Rgba[p] = frame.Rgba[p + 1] = frame.Rgba[p + 2] = 255;
            }
            int bottom = box.Top + box.PictureHeight - margin - BitmapFont.GlyphHeight * scale;
            BitmapFont.DrawLine(frame.Rgba, frame.Width, frame.Height, box.Left + margin, bottom, leftLabel, scale);
            BitmapFont.DrawLine(frame.Rgba, frame.Width, frame.Height,
                box.Left + box.PictureWidth - margin - BitmapFont.Measure(rightLabel, scale), bottom, rightLabel, scale);
        }
        DrawErrorPlot(frame, box, scale);
    }

    /// <summary>
}
