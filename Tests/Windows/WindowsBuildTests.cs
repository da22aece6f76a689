using System.Diagnostics;
using System.Text.RegularExpressions;
using PathTracing.Rendering.Window;
using PathTracing.Tests.Cli;
using SixLabors.ImageSharp.PixelFormats;

namespace PathTracing.Tests.Windows;

/// <summary>
/// The Windows build, proven on Linux under Wine (CI installs wine64; without it these skip, saying why):
/// its headless renders are the Linux build's bytes, and its window opens, shows the image, answers keys
/// and closes on Esc with exit code 0, both with OpenTK's own Win32 back end and with SDL2.dll beside it.
/// One publish serves the class (about 30 s); the window tests need an X display (CI: Xvfb with Mesa,
/// through which Wine's opengl32 draws).
/// </summary>
[Trait("Category", "Windows")]
[Collection(nameof(Window.RealWindow))]
public sealed partial class WindowsBuildTests(WindowsBuild build) : IClassFixture<WindowsBuild>
{
    private static readonly TimeSpan RenderTimeout = TimeSpan.FromMinutes(2);

    private void SkipWithoutWine()
    {
        if (build.SkipReason is not null) Assert.Skip(build.SkipReason);
    }

    [Theory]
    [InlineData("cornell", "pathtracer", "48x48", "4", "pfm")]
    [InlineData("cornell", "method2", "48x48", "8", "png")]
    [InlineData("lecture", "pathtracer.nee", "64x36", "2", "pfm")]
    public void A_headless_render_gives_the_Linux_builds_bytes(string scene, string kernel, string size, string spp, string format)
    {
        SkipWithoutWine();
        using var folder = new TemporaryFolder();
        string linux = folder.File($"linux.{format}"), windows = folder.File($"windows.{format}");
        string[] common = ["render", "--scene", scene, "--kernel", kernel, "--size", size, "--spp", spp, "--seed", "7"];

        CliRun here = CliRun.Of([.. common, "--out", linux]);
        Assert.True(here.ExitCode == 0, here.ToString());
        var run = build.RunProgram([.. common, "--out", WindowsBuild.WindowsPath(windows)], RenderTimeout);

        Assert.True(run.ExitCode == 0, WindowsBuild.Describe(run));
        Assert.True(File.Exists(windows), WindowsBuild.Describe(run));
        Assert.Equal(File.ReadAllBytes(linux), File.ReadAllBytes(windows));
    }

    [Fact]
    public void The_window_opens_with_OpenTKs_Win32_back_end_and_answers_keys()
    {
        SkipWithoutWine();
        SkipWithoutDisplayTools();
        File.Delete(Path.Combine(Path.GetDirectoryName(build.Program)!, "SDL2.dll"));
        using var folder = new TemporaryFolder();
        string capture = folder.File("capture.png");

        string atMethod2 = folder.File("method2.png");
        // Wine draws OpenTK's GL child window off screen, so the proof of the picture is what the window drew,
        // taken while method2 is still on (method1's few samples are mostly black).
        (string title, string output) = DriveWindow(new Dictionary<string, string> { [WindowCapture.Variable] = WindowsBuild.WindowsPath(capture) },
            _ => { if (File.Exists(capture)) File.Copy(capture, atMethod2); });

        Assert.True(File.Exists(atMethod2), $"the window wrote no capture\n{output}");
        AssertCornellWalls(atMethod2, "the window's own capture");
        Assert.Contains("method1", title);
    }

    [Fact]
    public void The_window_opens_with_SDL2_beside_the_program_and_a_screenshot_shows_the_image()
    {
        SkipWithoutWine();
        SkipWithoutDisplayTools();
        string sdl = Path.Combine(AppContext.BaseDirectory, "wine", "SDL2.dll");
        Assert.True(File.Exists(sdl), $"the test build has no {sdl} (the MonoGame.Library.SDL package's Windows SDL2)");
        string beside = Path.Combine(Path.GetDirectoryName(build.Program)!, "SDL2.dll");
        File.Copy(sdl, beside, overwrite: true);
        try
        {
            using var folder = new TemporaryFolder();
            string screenshot = folder.File("screenshot.png");
            (string title, _) = DriveWindow(null, id => Screenshot(id, screenshot));
            AssertCornellWalls(screenshot, "the X screenshot of the window");
            Assert.Contains("method1", title);
        }
        finally
        {
            File.Delete(beside);
        }
    }

    /// <summary>
    /// Starts the window on cornell with method2, waits for it to show 8 samples per pixel, lets
    /// <paramref name="whileOpen"/> look at it, types 1 (method1, so the title must change) and Esc, and checks
    /// the exit code 0. Returns the last title and the program's output.
    /// </summary>
    private (string Title, string Output) DriveWindow(IReadOnlyDictionary<string, string>? environment, Action<string>? whileOpen)
    {
        using RunningProgram program = build.Start(["--scene", "cornell", "--kernel", "method2", "--size", "200x200"], environment);
        string Output() => $"stdout:\n{WindowsBuild.Tail(program.Out)}\nstderr:\n{WindowsBuild.Tail(program.Error)}";

        string? id = null;
        Assert.True(WaitFor(() => !program.HasExited && (id = FindWindow()) is not null, TimeSpan.FromSeconds(90)), $"no window titled '{WindowHost.TitlePrefix}' appeared\n{Output()}");
        Assert.True(WaitFor(() => Spp(Title(id!)) >= 8 && Title(id!).Contains("method2"), TimeSpan.FromSeconds(60)), $"the title never showed method2 at 8 spp: '{Title(id!)}'\n{Output()}");
        // The capture is written twice a second: wait for one made after 8 spp.
        Thread.Sleep(1500);
        whileOpen?.Invoke(id!);

        Xdotool("key", "--window", id!, "1");
        Assert.True(WaitFor(() => Title(id!).Contains("method1"), TimeSpan.FromSeconds(30)), $"key 1 did not switch the kernel: '{Title(id!)}'\n{Output()}");
        string title = Title(id!);

        Xdotool("key", "--window", id!, "Escape");
        var end = program.Finish(TimeSpan.FromSeconds(30));
        Assert.True(end.ExitCode == 0, $"Esc should end the program with 0\n{WindowsBuild.Describe(end)}");
        return (title, Output());
    }

    /// <summary>
    /// The left wall of the Cornell box is red and the right one green, below the overlay: a picture, not a
    /// uniform screen. In direct light the right wall is a dim green (about 43, 56, 25 in sRGB), hence the ratios.
    /// </summary>
    private static void AssertCornellWalls(string png, string what)
    {
        using var image = SixLabors.ImageSharp.Image.Load<Rgb24>(png);
        (double R, double G, double B) Mean(double x0, double x1)
        {
            double r = 0, g = 0, b = 0;
            int n = 0;
            for (int y = (int)(0.55 * image.Height); y < (int)(0.75 * image.Height); y++)
                for (int x = (int)(x0 * image.Width); x < (int)(x1 * image.Width); x++, n++)
                {
                    Rgb24 p = image[x, y];
                    (r, g, b) = (r + p.R, g + p.G, b + p.B);
                }
            return (r / n, g / n, b / n);
        }
        var left = Mean(0.03, 0.12);
        var right = Mean(0.88, 0.97);
        Assert.True(left.R > 2 * left.G && left.R > 2 * left.B && right.G > 1.2 * right.R && right.G > 1.5 * right.B,
            $"{what} ({image.Width}x{image.Height}) does not show the red and green walls: left {left}, right {right}");
    }

    private static void SkipWithoutDisplayTools()
    {
        if (DisplayProbe.Probe(out string why) != DisplayProbe.Answer.Yes) Assert.Skip($"no display: {why}");
        foreach (string tool in new[] { "xdotool", "import" })
            if (!OnPath(tool)) Assert.Skip($"{tool} is not installed (.ci/install-window-deps installs it)");
    }

    private static bool OnPath(string tool) =>
        (Environment.GetEnvironmentVariable("PATH") ?? "").Split(':').Any(folder => File.Exists(Path.Combine(folder, tool)));

    private static string? FindWindow()
    {
        string ids = Xdotool("search", "--name", "^" + WindowHost.TitlePrefix).Trim();
        return ids.Length == 0 ? null : ids.Split('\n')[0].Trim();
    }

    private static string Title(string id) => Xdotool("getwindowname", id).Trim();

    private static int Spp(string title) => SppPattern().Match(title) is { Success: true } m ? int.Parse(m.Groups[1].Value) : -1;

    [GeneratedRegex(@"(\d+) spp")]
    private static partial Regex SppPattern();

    /// <summary>The window's pixels as the X server shows them (ImageMagick's import of the root window, cropped to it).</summary>
    private static void Screenshot(string id, string png)
    {
        string shell = Xdotool("getwindowgeometry", "--shell", id);
        int Get(string key) => int.Parse(Regex.Match(shell, $"^{key}=(-?\\d+)", RegexOptions.Multiline).Groups[1].Value);
        Tool("import", "-window", "root", "-crop", $"{Get("WIDTH")}x{Get("HEIGHT")}+{Get("X")}+{Get("Y")}", "+repage", png);
    }

    private static string Xdotool(params string[] arguments) => Tool("xdotool", arguments);

    private static string Tool(string file, params string[] arguments)
    {
        var info = new ProcessStartInfo(file) { RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false };
        foreach (string argument in arguments) info.ArgumentList.Add(argument);
        using Process process = Process.Start(info)!;
        Task<string> output = process.StandardOutput.ReadToEndAsync();
        _ = process.StandardError.ReadToEndAsync();
        if (!process.WaitForExit(20_000)) process.Kill();
        return output.Result;
    }

    private static bool WaitFor(Func<bool> condition, TimeSpan timeout)
    {
        var clock = Stopwatch.StartNew();
        while (clock.Elapsed < timeout)
        {
            if (condition()) return true;
            Thread.Sleep(250);
        }
        return condition();
    }
}
