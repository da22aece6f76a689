using System.Globalization;

namespace PathTracing.Rendering.Cli;

/// <summary>An image size as the command line writes it: <c>WIDTHxHEIGHT</c>, for example <c>200x200</c>.</summary>
public readonly record struct ImageSize(int Width, int Height)
{
    /// <summary>The largest side accepted: larger images would not fit the accumulator's arrays comfortably.</summary>
    public const int MaxSide = 16384;

    /// <summary>Reads <c>WIDTHxHEIGHT</c> (either 'x' or 'X', both sides 1 to <see cref="MaxSide"/>); on failure says why in <paramref name="problem"/>.</summary>
    public static bool TryParse(string? text, out ImageSize size, out string problem)
    {
        size = default;
        string[] parts = (text ?? "").Trim().Split('x', 'X');
        if (parts.Length != 2 || !TryParseSide(parts[0], out int width) || !TryParseSide(parts[1], out int height))
        {
            problem = $"'{text}' is not a size; write WIDTHxHEIGHT, for example 200x200";
            return false;
        }
        if (width < 1 || height < 1 || width > MaxSide || height > MaxSide)
        {
            problem = $"'{text}': width and height must be between 1 and {MaxSide}";
            return false;
        }
        size = new ImageSize(width, height);
        problem = "";
        return true;
    }

    private static bool TryParseSide(string text, out int side) =>
        int.TryParse(text, NumberStyles.None, CultureInfo.InvariantCulture, out side);

    public override string ToString() => $"{Width}x{Height}";
}
