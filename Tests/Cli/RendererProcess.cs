using System.Diagnostics;

namespace PathTracing.Tests.Cli;

/// <summary>
/// The built program as a real child process (<c>dotnet PathTracing.Renderer.dll ...</c>, the copy beside
/// the test assembly), for what only a process shows: signals, exit codes, memory limits. Its stderr is
/// collected line by line so a test can wait for a progress line before it sends a signal.
/// </summary>
internal sealed class RendererProcess : IDisposable
{
    private readonly Process process;
    private readonly List<string> errorLines = [];
    private readonly Task<string> output;

    public RendererProcess(IEnumerable<string> arguments, IReadOnlyDictionary<string, string>? environment = null, string? workingDirectory = null)
    {
        var info = new ProcessStartInfo("dotnet")
        {
            RedirectStandardOutput = true,
            RedirectStandardError = true,
            UseShellExecute = false,
            WorkingDirectory = workingDirectory ?? Environment.CurrentDirectory,
        };
        info.ArgumentList.Add(Path.Combine(AppContext.BaseDirectory, "PathTracing.Renderer.dll"));
        foreach (string argument in arguments) info.ArgumentList.Add(argument);
        foreach ((string name, string value) in environment ?? new Dictionary<string, string>()) info.Environment[name] = value;
        process = Process.Start(info) ?? throw new InvalidOperationException("dotnet did not start");
        process.ErrorDataReceived += (_, e) =>
        {
            if (e.Data is null) return;
            lock (errorLines) errorLines.Add(e.Data);
        };
        process.BeginErrorReadLine();
        output = process.StandardOutput.ReadToEndAsync();
    }

    public int Id => process.Id;

    public string Error
    {
        get { lock (errorLines) return string.Join('\n', errorLines); }
    }

    /// <summary>Waits until a line of stderr contains <paramref name="text"/>; false after <paramref name="timeout"/> or when the process ended first.</summary>
    public bool WaitForError(string text, TimeSpan timeout)
    {
        var clock = Stopwatch.StartNew();
        while (clock.Elapsed < timeout)
        {
            lock (errorLines)
                if (errorLines.Any(line => line.Contains(text, StringComparison.Ordinal))) return true;
            if (process.HasExited) return false;
            Thread.Sleep(20);
        }
        return false;
    }

    /// <summary>Sends <paramref name="signal"/> (TERM, HUP, INT, KILL) with <c>kill -s</c>.</summary>
    public void Signal(string signal)
    {
        using Process kill = Process.Start("kill", ["-s", signal, process.Id.ToString(System.Globalization.CultureInfo.InvariantCulture)]);
        kill.WaitForExit();
    }

    /// <summary>The exit code, or null when the process did not end within <paramref name="timeout"/>.</summary>
    public int? WaitForExit(TimeSpan timeout)
    {
        if (!process.WaitForExit(timeout)) return null;
        process.WaitForExit();
        return process.ExitCode;
    }

    public string Output => output.IsCompleted ? output.Result : "";

    public override string ToString() => $"stdout:\n{Output}\nstderr:\n{Error}";

    public void Dispose()
    {
        try
        {
            if (!process.HasExited) process.Kill(entireProcessTree: true);
        }
        catch (InvalidOperationException) { }
        process.Dispose();
    }
}
