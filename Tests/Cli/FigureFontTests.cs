using System.Diagnostics;
using PathTracing.Rendering.Figures;
using SixLabors.ImageSharp.PixelFormats;

namespace PathTracing.Tests.Cli;

/// <summary>
/// The plots' text comes from the font inside the program, never from the system's fonts: a Linux machine with only the
/// .NET SDK has none, and SkiaSharp then draws plots without a single letter.
/// </summary>
public sealed class FigureFontTests
{
    [Fact]
    public void The_plots_ask_for_the_embedded_font_and_it_is_answered_before_the_systems_fonts()
    {
        Assert.Equal("DejaVu Sans", FigureFont.Use());
        Assert.Equal(FigureFont.Name, ScottPlot.Fonts.Default);
        Assert.Equal("EmbeddedResolver", ScottPlot.Fonts.FontResolvers[0].GetType().Name);
        SkiaSharp.SKTypeface typeface = ScottPlot.Fonts.GetTypeface(FigureFont.Name, bold: true, italic: false);
        Assert.Equal("DejaVu Sans", typeface.FamilyName);
        Assert.True(typeface.GlyphCount > 1000);
    }

    /// <summary>
    /// The real program, in a mount namespace where the system's font folders are empty (as root, with <c>unshare</c>; skipped
    /// elsewhere): its plot still has its title. Without the embedded font this drew no text at all.
    /// </summary>
    [Fact]
    public void A_plot_has_its_text_on_a_machine_without_fonts()
    {
        if (!OperatingSystem.IsLinux() || Environment.UserName != "root" || !File.Exists("/usr/bin/unshare"))
            Assert.Skip("needs Linux, root and unshare to hide the system's fonts");
        using var folder = new TemporaryFolder();
        string empty = Directory.CreateDirectory(folder.File("no-fonts")).FullName;
        string hide = string.Join(" && ", new[] { "/usr/share/fonts", "/usr/local/share/fonts" }
            .Where(Directory.Exists).Select(d => $"mount --bind '{empty}' '{d}'"));
        string renderer = Path.Combine(AppContext.BaseDirectory, "PathTracing.Renderer.dll");
        string command = $"{(hide.Length > 0 ? hide + " && " : "")}exec dotnet '{renderer}' figures --scene furnace --size 8x8 --kernels pathtracer --spp 1,2 --out '{folder.File("out")}'";
        var info = new ProcessStartInfo("unshare", ["-m", "sh", "-c", command]) { RedirectStandardOutput = true, RedirectStandardError = true };
        using Process process = Process.Start(info)!;
        string output = process.StandardOutput.ReadToEnd() + process.StandardError.ReadToEnd();
        Assert.True(process.WaitForExit(120_000), output);
        if (process.ExitCode != 0 && output.Contains("unshare", StringComparison.Ordinal)) Assert.Skip($"unshare was refused here: {output}");
        Assert.True(process.ExitCode == 0, output);

        using var plot = SixLabors.ImageSharp.Image.Load<Rgba32>(folder.File("out/furnace-error-spp.png"));
        // The title is dark text centred in the top 40 pixels of a white plot.
        int dark = 0;
        plot.ProcessPixelRows(rows =>
        {
            for (int y = 0; y < 40; y++)
                foreach (Rgba32 p in rows.GetRowSpan(y)[(plot.Width / 4)..(3 * plot.Width / 4)])
                    if (p.R < 128 && p.G < 128 && p.B < 128) dark++;
        });
        Assert.True(dark > 100, $"{dark} dark pixels where the title is");
    }
}
