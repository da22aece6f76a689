using ScottPlot;
using SkiaSharp;

namespace PathTracing.Rendering.Figures;

/// <summary>
/// The plots' one font, DejaVu Sans, embedded in the program (<c>Figures/Fonts/</c>, with its licence). SkiaSharp, which
/// draws ScottPlot's plots, otherwise takes its fonts from the system, and a Linux machine with only the .NET SDK has none:
/// its plots came out with no text at all. <see cref="Use"/> puts a resolver for this font ahead of the system's and makes
/// it ScottPlot's default, so a plot's text never depends on the fonts installed; a font that cannot be loaded is an
/// error that says so, not a plot without labels.
/// </summary>
internal static class FigureFont
{
    /// <summary>The family name the plots ask for (also the SVG files' <c>font-family</c>).</summary>
    public const string Name = "DejaVu Sans";

    private const string Resource = "PathTracing.Rendering.Figures.DejaVuSans.ttf";

    private static readonly Lazy<SKTypeface> Typeface = new(Load, LazyThreadSafetyMode.ExecutionAndPublication);

    /// <summary>Registers the embedded font with ScottPlot (once) and returns its name; throws <see cref="InvalidOperationException"/> saying why when it cannot.</summary>
    public static string Use()
    {
        SKTypeface typeface = Typeface.Value;
        lock (Fonts.FontResolvers)
        {
            if (!Fonts.FontResolvers.OfType<EmbeddedResolver>().Any()) Fonts.FontResolvers.Insert(0, new EmbeddedResolver(typeface));
            Fonts.Default = Name;
        }
        return Name;
    }

    private static SKTypeface Load()
    {
        using Stream? stream = typeof(FigureFont).Assembly.GetManifestResourceStream(Resource);
        if (stream is null) throw new InvalidOperationException($"the plots' font {Resource} is not in the program (Renderer.csproj embeds it)");
        try
        {
            using var data = SKData.Create(stream);
            SKTypeface? typeface = SKTypeface.FromData(data);
            if (typeface is null || typeface.GlyphCount == 0) throw new InvalidOperationException($"SkiaSharp could not read the plots' font {Resource}");
            return typeface;
        }
        catch (Exception e) when (e is DllNotFoundException or TypeInitializationException or BadImageFormatException)
        {
            throw new InvalidOperationException(
                $"SkiaSharp's native library, which draws the plots, could not be loaded ({e.GetType().Name}: {e.InnerException?.Message ?? e.Message}); " +
                "it comes with the ScottPlot package (SkiaSharp.NativeAssets.* for this system)", e);
        }
    }

    /// <summary>Answers every request for <see cref="Name"/>, in any weight or slant, with the embedded typeface; other names go on to the next resolver.</summary>
    private sealed class EmbeddedResolver(SKTypeface typeface) : IFontResolver
    {
        public SKTypeface? CreateTypeface(string fontName, FontWeight weight, FontSlant slant, FontSpacing spacing) => For(fontName);

        public SKTypeface? CreateTypeface(string fontName, bool bold, bool italic) => For(fontName);

        private SKTypeface? For(string fontName) => string.Equals(fontName, Name, StringComparison.OrdinalIgnoreCase) ? typeface : null;
    }
}
