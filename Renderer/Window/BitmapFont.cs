namespace PathTracing.Rendering.Window;

/// <summary>
/// A 5x7 pixel font drawn straight into the window's RGBA frame, so the readouts are part of the one
/// texture uploaded per frame (and visible in screenshots) without any text-rendering library.
/// Lower-case letters are drawn as capitals.
/// </summary>
internal static class BitmapFont
{
    public const int GlyphWidth = 5, GlyphHeight = 7, Advance = 6, LineHeight = 9;

    // Each glyph: seven rows, top first, the five low bits of each row from left (bit 4) to right (bit 0).
    private static readonly Dictionary<char, byte[]> Glyphs = Parse(new Dictionary<char, string>
    {
        ['0'] = "0E 11 13 15 19 11 0E",
        ['1'] = "04 0C 04 04 04 04 0E",
        ['2'] = "0E 11 01 02 04 08 1F",
        ['3'] = "1F 02 04 02 01 11 0E",
        ['4'] = "02 06 0A 12 1F 02 02",
        ['5'] = "1F 10 1E 01 01 11 0E",
        ['6'] = "06 08 10 1E 11 11 0E",
        ['7'] = "1F 01 02 04 08 08 08",
        ['8'] = "0E 11 11 0E 11 11 0E",
        ['9'] = "0E 11 11 0F 01 02 0C",
        ['A'] = "0E 11 11 11 1F 11 11",
        ['B'] = "1E 11 11 1E 11 11 1E",
        ['C'] = "0E 11 10 10 10 11 0E",
        ['D'] = "1C 12 11 11 11 12 1C",
        ['E'] = "1F 10 10 1E 10 10 1F",
        ['F'] = "1F 10 10 1E 10 10 10",
        ['G'] = "0E 11 10 17 11 11 0F",
        ['H'] = "11 11 11 1F 11 11 11",
        ['I'] = "0E 04 04 04 04 04 0E",
        ['J'] = "07 02 02 02 02 12 0C",
        ['K'] = "11 12 14 18 14 12 11",
        ['L'] = "10 10 10 10 10 10 1F",
        ['M'] = "11 1B 15 15 11 11 11",
        ['N'] = "11 11 19 15 13 11 11",
        ['O'] = "0E 11 11 11 11 11 0E",
        ['P'] = "1E 11 11 1E 10 10 10",
        ['Q'] = "0E 11 11 11 15 12 0D",
        ['R'] = "1E 11 11 1E 14 12 11",
        ['S'] = "0F 10 10 0E 01 01 1E",
        ['T'] = "1F 04 04 04 04 04 04",
        ['U'] = "11 11 11 11 11 11 0E",
        ['V'] = "11 11 11 11 11 0A 04",
        ['W'] = "11 11 11 15 15 15 0A",
        ['X'] = "11 11 0A 04 0A 11 11",
        ['Y'] = "11 11 11 0A 04 04 04",
        ['Z'] = "1F 01 02 04 08 10 1F",
        [' '] = "00 00 00 00 00 00 00",
        ['.'] = "00 00 00 00 00 0C 0C",
        [','] = "00 00 00 00 0C 04 08",
        [':'] = "00 0C 0C 00 0C 0C 00",
        ['/'] = "00 01 02 04 08 10 00",
        ['-'] = "00 00 00 1F 00 00 00",
        ['+'] = "00 04 04 1F 04 04 00",
        ['='] = "00 00 1F 00 1F 00 00",
        ['['] = "0E 08 08 08 08 08 0E",
        [']'] = "0E 02 02 02 02 02 0E",
        ['('] = "02 04 08 08 08 04 02",
        [')'] = "08 04 02 02 02 04 08",
        ['%'] = "18 19 02 04 08 13 03",
        ['_'] = "00 00 00 00 00 00 1F",
        ['<'] = "02 04 08 10 08 04 02",
        ['>'] = "08 04 02 01 02 04 08",
        ['\''] = "0C 04 08 00 00 00 00",
        ['?'] = "0E 11 01 02 04 00 04",
        ['!'] = "04 04 04 04 04 00 04",
        ['*'] = "00 04 15 0E 15 04 00",
        ['#'] = "0A 0A 1F 0A 1F 0A 0A",
        ['|'] = "04 04 04 04 04 04 04",
        [';'] = "00 0C 0C 00 0C 04 08",
        ['"'] = "0A 0A 0A 00 00 00 00",
        ['$'] = "04 0F 14 0E 05 1E 04",
        ['&'] = "0C 12 14 08 15 12 0D",
        ['@'] = "0E 11 01 0D 15 15 0E",
        ['\\'] = "00 10 08 04 02 01 00",
        ['^'] = "04 0A 11 00 00 00 00",
        ['`'] = "08 04 02 00 00 00 00",
        ['{'] = "02 04 04 08 04 04 02",
        ['}'] = "08 04 04 02 04 04 08",
        ['~'] = "00 00 08 15 02 00 00",
    });

    private static Dictionary<char, byte[]> Parse(Dictionary<char, string> rows) =>
        rows.ToDictionary(kv => kv.Key, kv => kv.Value.Split(' ').Select(h => Convert.ToByte(h, 16)).ToArray());

    /// <summary>True when <paramref name="c"/> has a glyph of its own (a lower-case letter has its capital's); any other character draws as '?'.</summary>
    public static bool HasGlyph(char c) => Glyphs.ContainsKey(char.ToUpperInvariant(c));

    /// <summary>Width in pixels of <paramref name="text"/> at <paramref name="scale"/>.</summary>
    public static int Measure(string text, int scale) => text.Length * Advance * scale;

    /// <summary>
    /// Draws one line of white text with its top-left corner at (<paramref name="x"/>, <paramref name="y"/>)
    /// on a darkened band, so it reads on any image. Pixels outside the frame are skipped.
    /// </summary>
    public static void DrawLine(Span<byte> rgba, int width, int height, int x, int y, string text, int scale)
    {
        int bandWidth = Measure(text, scale) + 2 * scale, bandHeight = LineHeight * scale;
        for (int py = Math.Max(0, y - scale); py < Math.Min(height, y - scale + bandHeight); py++)
            for (int px = Math.Max(0, x - scale); px < Math.Min(width, x - scale + bandWidth); px++)
            {
                int i = 4 * (py * width + px);
                rgba[i] = (byte)(rgba[i] * 2 / 5);
                rgba[i + 1] = (byte)(rgba[i + 1] * 2 / 5);
                rgba[i + 2] = (byte)(rgba[i + 2] * 2 / 5);
            }
        for (int c = 0; c < text.Length; c++)
        {
            if (!Glyphs.TryGetValue(char.ToUpperInvariant(text[c]), out byte[]? glyph)) glyph = Glyphs['?'];
            int left = x + c * Advance * scale;
            for (int row = 0; row < GlyphHeight; row++)
                for (int column = 0; column < GlyphWidth; column++)
                {
                    if ((glyph[row] & (0x10 >> column)) == 0) continue;
                    for (int sy = 0; sy < scale; sy++)
                        for (int sx = 0; sx < scale; sx++)
                        {
                            int px = left + column * scale + sx, py = y + row * scale + sy;
                            if (px < 0 || px >= width || py < 0 || py >= height) continue;
                            int i = 4 * (py * width + px);
                            rgba[i] = rgba[i + 1] = rgba[i + 2] = 255;
                        }
                }
        }
    }
}
