using System.Globalization;
using PathTracing.Rendering.Figures;
using SixLabors.ImageSharp.PixelFormats;

namespace PathTracing.Tests.Cli;

/// <summary>
/// <c>figures</c> end to end, in-process, with sample budgets (the same figures for the same seed) on small images, and once
/// on <c>cornell</c> at its reference's size, where the errors are measured against Mitsuba's converged images.
/// </summary>
public sealed class FiguresCommandTests(CornellFigures cornell) : IClassFixture<CornellFigures>
{
    private static readonly string[] Small = ["figures", "--scene", "cornell", "--size", "32x24", "--kernels", "method2,pathtracer", "--spp", "1,4,16"];

    [Fact]
    public void Sample_budgets_write_the_strip_both_plots_as_png_and_svg_and_the_csv_and_nothing_else()
    {
        using var folder = new TemporaryFolder();
        CliRun run = CliRun.Of([.. Small, "--out", folder.Path]);
        Assert.True(run.ExitCode == 0, run.ToString());

        string[] figures = ["cornell-error-spp.png", "cornell-error-spp.svg", "cornell-error-time.png", "cornell-error-time.svg", "cornell-points.csv", "cornell-strip.png"];
        // At 32x24 there is no Mitsuba reference, so two are made and kept: direct light (method2) and all light (pathtracer.nee).
        string[] references = ["cornell-reference-method2-32x24-seed1000004-256spp.pfm", "cornell-reference-pathtracer.nee-32x24-seed1000004-256spp.pfm"];
        Assert.Equal([.. figures.Concat(references).Order(StringComparer.Ordinal)], folder.Entries());
        foreach (string file in figures) Assert.Contains($"-> {folder.File(file)}", run.Out);

        using (var strip = SixLabors.ImageSharp.Image.Load<Rgba32>(folder.File("cornell-strip.png")))
        {
            // A row per kernel, a column per budget: 4 px margins, a 9 px header line plus margins, two 9 px label lines and 1 px under each picture.
            Assert.Equal(4 + 3 * (32 + 4), strip.Width);
            Assert.Equal(9 + 8 + 2 * (24 + 19 + 4), strip.Height);
            Assert.True(Brightest(strip) == 255, "the labels are white");
        }
        foreach (string plot in new[] { "cornell-error-time.png", "cornell-error-spp.png" })
        {
            using var png = SixLabors.ImageSharp.Image.Load<Rgba32>(folder.File(plot));
            Assert.Equal((ErrorPlots.Width, ErrorPlots.Height), (png.Width, png.Height));
            Assert.True(Colours(png) > 50, $"{plot} is not blank: it has {Colours(png)} colours");
        }
        string svg = File.ReadAllText(folder.File("cornell-error-spp.svg"));
        Assert.Contains("<svg", svg);
        foreach (string text in new[] { "method2", "pathtracer", "samples per pixel", $"font-family=\"{FigureFont.Name}\"" }) Assert.Contains(text, svg);
    }

    [Fact]
    public void The_csv_has_a_row_per_budget_and_per_power_of_two_between_them()
    {
        using var folder = new TemporaryFolder();
        Assert.Equal(0, CliRun.Of([.. Small, "--out", folder.Path]).ExitCode);
        string[] lines = File.ReadAllLines(folder.File("cornell-points.csv"));
        Assert.Equal(PointsCsv.Header, lines[0]);
        string[] rows = lines[1..].Select(line => string.Join(',', line.Split(',')[..3])).ToArray();
        Assert.Equal(["method2,1spp,1", "method2,,2", "method2,4spp,4", "method2,,8", "method2,16spp,16",
            "pathtracer,1spp,1", "pathtracer,,2", "pathtracer,4spp,4", "pathtracer,,8", "pathtracer,16spp,16"], rows);
        foreach (string line in lines[1..])
        {
            string[] fields = line.Split(',');
            Assert.True(double.Parse(fields[3], CultureInfo.InvariantCulture) > 0, line);
            Assert.True(double.Parse(fields[4], CultureInfo.InvariantCulture) > 0, line);
            Assert.True(double.Parse(fields[6], CultureInfo.InvariantCulture) > 0, line);
        }
    }

    [Fact]
    public void The_same_seed_gives_the_same_points_but_for_the_times_and_another_seed_does_not()
    {
        using var first = new TemporaryFolder();
        using var second = new TemporaryFolder();
        using var third = new TemporaryFolder();
        Assert.Equal(0, CliRun.Of([.. Small, "--out", first.Path]).ExitCode);
        Assert.Equal(0, CliRun.Of([.. Small, "--out", second.Path]).ExitCode);
        Assert.Equal(0, CliRun.Of([.. Small, "--seed", "2", "--out", third.Path]).ExitCode);
        Assert.Equal(WithoutTimes(first), WithoutTimes(second));
        Assert.NotEqual(WithoutTimes(first), WithoutTimes(third));
        Assert.Equal(File.ReadAllBytes(first.File("cornell-reference-pathtracer.nee-32x24-seed1000004-256spp.pfm")),
            File.ReadAllBytes(second.File("cornell-reference-pathtracer.nee-32x24-seed1000004-256spp.pfm")));

        static string[] WithoutTimes(TemporaryFolder folder) => File.ReadAllLines(folder.File("cornell-points.csv"))
            .Select(line => line.Split(',')).Select(f => string.Join(',', f.Take(3).Concat(f.Skip(4)))).ToArray();
    }

    [Fact]
    public void A_reference_made_by_an_earlier_run_in_the_folder_is_used_again()
    {
        using var folder = new TemporaryFolder();
        Assert.Equal(0, CliRun.Of([.. Small, "--out", folder.Path]).ExitCode);
        CliRun again = CliRun.Of([.. Small, "--out", folder.Path]);
        Assert.True(again.ExitCode == 0, again.ToString());
        Assert.Contains("(made by an earlier run)", again.Out);
    }

    /// <summary>
    /// An unbiased kernel's relative RMSE falls as N^-1/2. Fitted over 1, 4, 16 and 64 spp on cornell against Mitsuba's
    /// references, seeds 1 to 6 gave slopes of -0.47 to -0.55 (Method 2) and -0.47 to -0.51 (the path tracer); the tolerance of
    /// 0.1 is about three times that spread, while a kernel whose error stopped falling (a bias) or fell as 1/N would miss it.
    /// </summary>
    [Theory]
    [InlineData("method2")]
    [InlineData("pathtracer")]
    public void The_error_falls_with_the_samples_as_a_power_law_of_slope_minus_one_half(string kernel)
    {
        (double spp, double error)[] points = cornell.Budgets(kernel);
        Assert.Equal([1.0, 4, 16, 64], points.Select(p => p.spp));
        double[] x = points.Select(p => Math.Log(p.spp)).ToArray(), y = points.Select(p => Math.Log(p.error)).ToArray();
        double mx = x.Average(), my = y.Average();
        double slope = x.Zip(y, (a, b) => (a - mx) * (b - my)).Sum() / x.Sum(a => (a - mx) * (a - mx));
        Assert.InRange(slope, -0.6, -0.4);
    }

    [Fact]
    public void Method_2s_error_is_below_method_1s_at_every_equal_number_of_samples()
    {
        var one = cornell.Budgets("method1");
        var two = cornell.Budgets("method2");
        Assert.Equal(one.Select(p => p.spp), two.Select(p => p.spp));
        Assert.All(one.Zip(two), pair => Assert.True(pair.Second.error < pair.First.error, $"at {pair.First.spp} spp: {pair.Second.error} against {pair.First.error}"));
        Assert.Matches(@"Method 2 / Method 1 variance per sample, measured: 0\.\d+", cornell.Run.Out);
    }

    [Fact]
    public void On_cornell_the_errors_are_against_mitsubas_references_and_mitsubas_own_runs_are_in_the_csv()
    {
        Assert.Contains("method1, method2 against direct light: Mitsuba 3's cbox-boxes.direct.pfm", cornell.Run.Out);
        Assert.Contains("pathtracer, pathtracer.nee against all light: Mitsuba 3's cbox-boxes.path.pfm", cornell.Run.Out);
        string[] mitsuba = cornell.Csv.Where(line => line.StartsWith("mitsuba3.path,", StringComparison.Ordinal)).ToArray();
        Assert.Equal(["mitsuba3.path,0.49s,,0.49,,0.032", "mitsuba3.path,1.94s,,1.94,,0.016", "mitsuba3.path,8.2s,,8.2,,0.0096"],
            mitsuba.Select(line => string.Join(',', line.Split(',')[..6])));
        Assert.Contains("equal time 0.49 s: pathtracer.nee blockRelRMSE", cornell.Run.Out);
    }

    [Theory]
    [InlineData("--times", "1,0.5", "--times")]
    [InlineData("--times", "soon", "--times")]
    [InlineData("--spp", "4,4", "--spp")]
    [InlineData("--spp", "0", "--spp")]
    [InlineData("--spp", "1,x", "--spp")]
    [InlineData("--kernels", "method1,,method2", "--kernels")]
    [InlineData("--kernels", "method1,METHOD1", "--kernels")]
    [InlineData("--kernels", "nosuch", "--kernels")]
    [InlineData("--exposure", "-1", "--exposure")]
    [InlineData("--size", "0x4", "--size")]
    public void A_bad_argument_exits_2_with_a_message_naming_it(string option, string value, string named)
    {
        using var folder = new TemporaryFolder();
        CliRun run = CliRun.Of("figures", "--scene", "furnace", "--size", "8x8", "--spp", "1", option, value, "--out", folder.Path);
        Assert.True(run.ExitCode == 2, run.ToString());
        Assert.Contains(named, run.Error);
        Assert.Empty(folder.Entries());
    }

    [Fact]
    public void Times_and_samples_together_are_refused()
    {
        CliRun run = CliRun.Of("figures", "--scene", "furnace", "--times", "0.1", "--spp", "1", "--out", "never");
        Assert.Equal(2, run.ExitCode);
        Assert.Contains("--times and --spp", run.Error);
        Assert.False(Directory.Exists("never"));
    }

    [Fact]
    public void An_out_that_cannot_be_written_exits_4_before_anything_is_rendered()
    {
        using var folder = new TemporaryFolder();
        File.WriteAllText(folder.File("a-file"), "");
        CliRun onFile = CliRun.Of("figures", "--scene", "cornell", "--spp", "1,4", "--out", folder.File("a-file"));
        Assert.True(onFile.ExitCode == 4, onFile.ToString());
        Assert.Contains("--out", onFile.Error);
        Assert.DoesNotContain("spp", onFile.Out);
        if (OperatingSystem.IsLinux() && Directory.Exists("/proc/self"))
        {
            // /proc takes no new files or folders, even for root.
            CliRun inProc = CliRun.Of("figures", "--scene", "cornell", "--spp", "1,4", "--out", "/proc/figures");
            Assert.True(inProc.ExitCode == 4, inProc.ToString());
            Assert.Contains("/proc/figures", inProc.Error);
            Assert.Empty(inProc.Out);
        }
    }

    private static int Brightest(SixLabors.ImageSharp.Image<Rgba32> image)
    {
        int brightest = 0;
        image.ProcessPixelRows(rows =>
        {
            for (int y = 0; y < rows.Height; y++)
                foreach (Rgba32 p in rows.GetRowSpan(y)) brightest = Math.Max(brightest, Math.Min(p.R, Math.Min(p.G, p.B)));
        });
        return brightest;
    }

    private static int Colours(SixLabors.ImageSharp.Image<Rgba32> image)
    {
        var colours = new HashSet<uint>();
        image.ProcessPixelRows(rows =>
        {
            for (int y = 0; y < rows.Height; y++)
                foreach (Rgba32 p in rows.GetRowSpan(y)) colours.Add(p.PackedValue);
        });
        return colours.Count;
    }
}

/// <summary>
/// One <c>figures</c> run on <c>cornell</c> at 200x200, Mitsuba's references' size, with Method 1, Method 2, the path tracer
/// and next event estimation at 1, 4, 16 and 64 spp, shared by the tests that read its errors.
/// </summary>
public sealed class CornellFigures : IDisposable
{
    private readonly TemporaryFolder folder = new();

    public CornellFigures()
    {
        Run = CliRun.Of("figures", "--scene", "cornell", "--kernels", "method1,method2,pathtracer,pathtracer.nee", "--spp", "1,4,16,64", "--out", folder.Path);
        Assert.True(Run.ExitCode == 0, Run.ToString());
        Csv = File.ReadAllLines(folder.File("cornell-points.csv"));
    }

    internal CliRun Run { get; }

    public string[] Csv { get; }

    /// <summary>A kernel's (spp, relative RMSE) at each budget.</summary>
    public (double spp, double error)[] Budgets(string kernel) => Csv.Skip(1).Select(line => line.Split(','))
        .Where(f => f[0] == kernel && f[1].Length > 0)
        .Select(f => (double.Parse(f[2], CultureInfo.InvariantCulture), double.Parse(f[4], CultureInfo.InvariantCulture))).ToArray();

    public void Dispose() => folder.Dispose();
}
