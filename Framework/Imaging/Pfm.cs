using System.Globalization;
using System.Text;

namespace PathTracing.Imaging;

/// <summary>
/// The Portable Float Map: linear RGB in 32-bit floats, the format of the Mitsuba references.
/// Header "PF", width and height, then a scale whose sign gives the byte order (negative: little
/// endian); rows are stored from the bottom up.
/// </summary>
public static class Pfm
{
    /// <summary>Reads a colour PFM ("PF"), or a grey one ("Pf") as three equal channels.</summary>
    public static Image Read(string path)
    {
        byte[] bytes;
        try
        {
            bytes = File.ReadAllBytes(path);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            throw new InvalidDataException($"{path}: cannot read: {e.Message}", e);
        }
        return Read(bytes, path);
    }

    public static Image Read(byte[] bytes, string name)
    {
        int position = 0;
        string magic = Token(bytes, ref position, name);
        int channels = magic switch
        {
            "PF" => 3,
            "Pf" => 1,
            _ => throw new InvalidDataException($"{name}: not a PFM file (starts with '{magic}', expected 'PF' or 'Pf')"),
        };
        int width = Integer(Token(bytes, ref position, name), "width", name);
        int height = Integer(Token(bytes, ref position, name), "height", name);
        string scaleText = Token(bytes, ref position, name);
        if (!float.TryParse(scaleText, NumberStyles.Float, CultureInfo.InvariantCulture, out float scale) || scale == 0 || !float.IsFinite(scale))
            throw new InvalidDataException($"{name}: bad PFM scale '{scaleText}'");
        position++; // the single white-space character after the scale
        long expected = (long)width * height * channels * 4;
        if (bytes.Length - position < expected)
            throw new InvalidDataException($"{name}: PFM data is {bytes.Length - position} bytes, expected {expected} for {width}x{height}");
        bool littleEndian = scale < 0;
        var image = new Image(width, height);
        for (int row = 0; row < height; row++)
        {
            int y = height - 1 - row;
            for (int x = 0; x < width; x++)
            {
                for (int c = 0; c < 3; c++)
                {
                    int offset = position + 4 * ((row * width + x) * channels + (channels == 3 ? c : 0));
                    var span = bytes.AsSpan(offset, 4);
                    float value = littleEndian
                        ? System.Buffers.Binary.BinaryPrimitives.ReadSingleLittleEndian(span)
                        : System.Buffers.Binary.BinaryPrimitives.ReadSingleBigEndian(span);
                    image.Pixels[3 * (y * width + x) + c] = value;
                }
            }
        }
        return image;
    }

    /// <summary>Writes a little-endian colour PFM, completely or not at all.</summary>
    public static void Write(string path, Image image) => AtomicFile.Write(path, stream => Write(stream, image));

    public static void Write(Stream stream, Image image)
    {
        byte[] header = Encoding.ASCII.GetBytes($"PF\n{image.Width} {image.Height}\n-1.0\n");
        stream.Write(header);
        byte[] row = new byte[12 * image.Width];
        for (int y = image.Height - 1; y >= 0; y--)
        {
            for (int i = 0; i < 3 * image.Width; i++)
                System.Buffers.Binary.BinaryPrimitives.WriteSingleLittleEndian(row.AsSpan(4 * i), image.Pixels[3 * y * image.Width + i]);
            stream.Write(row);
        }
    }

    private static string Token(byte[] bytes, ref int position, string name)
    {
        while (position < bytes.Length && char.IsWhiteSpace((char)bytes[position])) position++;
        int start = position;
        while (position < bytes.Length && !char.IsWhiteSpace((char)bytes[position]) && position - start < 32) position++;
        if (position == start) throw new InvalidDataException($"{name}: PFM header ends early");
        return Encoding.ASCII.GetString(bytes, start, position - start);
    }

    private static int Integer(string text, string what, string name)
    {
        if (!int.TryParse(text, NumberStyles.None, CultureInfo.InvariantCulture, out int value) || value <= 0 || value > 1 << 15)
            throw new InvalidDataException($"{name}: bad PFM {what} '{text}'");
        return value;
    }
}
