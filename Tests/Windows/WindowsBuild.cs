using System.Diagnostics;
using System.Text;

namespace PathTracing.Tests.Windows;

/// <summary>
/// The program as a Windows student gets it: <c>dotnet publish Renderer -c Release -r win-x64 --self-contained</c>,
/// published once for the test class and run under Wine (Debian's <c>wine64</c>) in a Wine prefix of its own.
/// Where Wine is missing, or this is not Linux, <see cref="SkipReason"/> says so and the tests skip.
/// </summary>
public sealed class WindowsBuild : IDisposable
{
    /// <summary>Where Debian and Ubuntu put the 64-bit loader, then the names other packagings use.</summary>
    private static readonly string[] WineCandidates = ["/usr/lib/wine/wine64", "/usr/bin/wine64", "/usr/bin/wine"];

    private readonly string root = Directory.CreateTempSubdirectory("pathtracer-wine-").FullName;

    public WindowsBuild()
    {
        Program = Path.Combine(root, "win-x64", "PathTracing.Renderer.exe");
        Prefix = Path.Combine(root, "prefix");
        if (!OperatingSystem.IsLinux())
        {
            SkipReason = "the Windows build is run under Wine, on Linux only";
            return;
        }
        Wine = WineCandidates.FirstOrDefault(File.Exists);
        if (Wine is null)
        {
            SkipReason = $"Wine is not installed (none of {string.Join(", ", WineCandidates)}; apt-get install wine64, as .ci/run does)";
            return;
        }
        string project = Path.Combine(RepositoryRoot(), "Renderer", "Renderer.csproj");
        Run("dotnet", ["publish", project, "-c", "Release", "-r", "win-x64", "--self-contained", "-o", Path.GetDirectoryName(Program)!,
            "-nodeReuse:false", "-p:UseSharedCompilation=false"], TimeSpan.FromMinutes(5), wine: false);
        if (!File.Exists(Program)) throw new InvalidOperationException($"dotnet publish made no {Program}");
        // Made without a display (under Xvfb a first start of Wine's desktop crashed into winedbg and never
        // finished) and without Wine's Mono and Gecko installers (no network for them). The override is for
        // wineboot alone: with mscoree.dll turned off, .NET cannot load its own assemblies.
        Run(Wine, ["wineboot", "--init"], TimeSpan.FromMinutes(3), wine: true, withDisplay: false,
            extra: new Dictionary<string, string> { ["WINEDLLOVERRIDES"] = "mscoree=;mshtml=" });
        // Its desktop, made without a display, would outlive it in the wineserver, and SDL2 cannot make a window
        // on that desktop ("Invalid window"): end the wineserver, so the first window starts a desktop on the display.
        StopWineServer();
    }

    /// <summary>Why the tests cannot run here, or null.</summary>
    public string? SkipReason { get; }

    /// <summary>The Wine loader that runs Windows programs.</summary>
    public string? Wine { get; }

    /// <summary>The published <c>PathTracing.Renderer.exe</c>.</summary>
    public string Program { get; }

    /// <summary>The Wine prefix (the Windows installation Wine keeps in a folder).</summary>
    public string Prefix { get; }

    /// <summary>A Linux path as the Windows program sees it: Wine's drive Z: is the Linux root.</summary>
    public static string WindowsPath(string linuxPath) => "Z:" + linuxPath.Replace('/', '\\');

    /// <summary>Starts the Windows program under Wine with <paramref name="arguments"/> and extra environment variables.</summary>
    public RunningProgram Start(IEnumerable<string> arguments, IReadOnlyDictionary<string, string>? environment = null)
    {
        var info = Info(Wine!, [Program, .. arguments], wine: true);
        foreach ((string name, string value) in environment ?? new Dictionary<string, string>()) info.Environment[name] = value;
        return new RunningProgram(info);
    }

    /// <summary>Runs the Windows program to its end; returns exit code, standard output and standard error.</summary>
    public (int ExitCode, string Out, string Error) RunProgram(IEnumerable<string> arguments, TimeSpan timeout)
    {
        using RunningProgram program = Start(arguments);
        return program.Finish(timeout);
    }

    private ProcessStartInfo Info(string file, IEnumerable<string> arguments, bool wine)
    {
        // In the build's own folder, so that a headless fallback's picture lands there and goes with it.
        var info = new ProcessStartInfo(file)
        {
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            RedirectStandardInput = true,
            UseShellExecute = false,
            WorkingDirectory = root,
        };
        foreach (string argument in arguments) info.ArgumentList.Add(argument);
        // The test host's runtime and MSBuild settings are dotnet test's own (with them the publish made a
        // program that could not load System.Runtime.dll): the publish and the Windows program start without them.
        foreach (string name in info.Environment.Keys.Where(IsRuntimeSetting).ToArray()) info.Environment.Remove(name);
        if (wine)
        {
            info.Environment["WINEPREFIX"] = Prefix;
            info.Environment["WINEDEBUG"] = "-all";
        }
        info.Environment["MSBUILDDISABLENODEREUSE"] = "1";
        return info;
    }

    private static bool IsRuntimeSetting(string name) =>
        new[] { "DOTNET_", "CORECLR_", "COMPlus_", "MSBUILD", "VSTEST", "TESTINGPLATFORM" }.Any(p => name.StartsWith(p, StringComparison.OrdinalIgnoreCase));

    private void Run(string file, IEnumerable<string> arguments, TimeSpan timeout, bool wine, bool withDisplay = true,
        IReadOnlyDictionary<string, string>? extra = null)
    {
        ProcessStartInfo info = Info(file, arguments, wine);
        if (!withDisplay) info.Environment.Remove("DISPLAY");
        foreach ((string name, string value) in extra ?? new Dictionary<string, string>()) info.Environment[name] = value;
        using var program = new RunningProgram(info);
        (int code, string output, string error) = program.Finish(timeout);
        if (code != 0)
            throw new InvalidOperationException($"{file} {string.Join(' ', arguments)} exited {code}\n{Tail(output)}\n{Tail(error)}");
    }

    internal static string Tail(string text) => text.Length <= 4000 ? text : text[^4000..];

    /// <summary>The folder of PathTracer.sln, above the test assembly.</summary>
    public static string RepositoryRoot()
    {
        for (DirectoryInfo? folder = new(AppContext.BaseDirectory); folder is not null; folder = folder.Parent)
            if (File.Exists(Path.Combine(folder.FullName, "PathTracer.sln"))) return folder.FullName;
        throw new InvalidOperationException($"no PathTracer.sln above {AppContext.BaseDirectory}");
    }

    /// <summary>Ends the prefix's wineserver and whatever it still runs.</summary>
    private void StopWineServer()
    {
        string server = Path.Combine(Path.GetDirectoryName(Wine!)!, "wineserver");
        try
        {
            using var kill = new RunningProgram(Info(File.Exists(server) ? server : "wineserver", ["-k"], wine: true));
            kill.Finish(TimeSpan.FromSeconds(20));
        }
        catch (System.ComponentModel.Win32Exception)
        {
        }
    }

    public void Dispose()
    {
        // Nothing the prefix runs outlives the test run.
        if (Wine is not null) StopWineServer();
        try
        {
            Directory.Delete(root, recursive: true);
        }
        catch (IOException)
        {
        }
    }

    /// <summary>Text for an assertion message: the command's output, shortened.</summary>
    public static string Describe((int ExitCode, string Out, string Error) run) =>
        $"exit {run.ExitCode}\nstdout:\n{Tail(run.Out)}\nstderr:\n{Tail(run.Error)}";
}

/// <summary>A child process whose output is collected from the start, so a full pipe never stalls it.</summary>
public sealed class RunningProgram : IDisposable
{
    private readonly Process process;
    private readonly StringBuilder output = new(), error = new();

    public RunningProgram(ProcessStartInfo info)
    {
        process = new Process { StartInfo = info };
        process.OutputDataReceived += (_, e) => { lock (output) output.AppendLine(e.Data); };
        process.ErrorDataReceived += (_, e) => { lock (error) error.AppendLine(e.Data); };
        process.Start();
        process.BeginOutputReadLine();
        process.BeginErrorReadLine();
        process.StandardInput.Close();
    }

    public bool HasExited => process.HasExited;

    /// <summary>Standard output so far.</summary>
    public string Out { get { lock (output) return output.ToString(); } }

    /// <summary>Standard error so far.</summary>
    public string Error { get { lock (error) return error.ToString(); } }

    /// <summary>Waits for the end (killing the process after <paramref name="timeout"/>, exit code -1) and returns its output.</summary>
    public (int ExitCode, string Out, string Error) Finish(TimeSpan timeout)
    {
        if (!process.WaitForExit(timeout))
        {
            process.Kill(entireProcessTree: true);
            process.WaitForExit(10_000);
            return (-1, Out, $"killed after {timeout.TotalSeconds:0} s\n{Error}");
        }
        // Not WaitForExit(): it waits for the end of the output too, which never comes while the wineserver
        // this process started still holds the pipes; a moment lets the last lines arrive.
        Thread.Sleep(200);
        return (process.ExitCode, Out, Error);
    }

    public void Dispose()
    {
        if (!process.HasExited)
        {
            process.Kill(entireProcessTree: true);
            process.WaitForExit(10_000);
        }
        process.Dispose();
    }
}
