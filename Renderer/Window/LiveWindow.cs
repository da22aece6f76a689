namespace PathTracing.Rendering.Window;

/// <summary>
/// The live window for lecture demos: the accumulated average of a scene, one more sample per pixel
/// each frame, with the readouts the room needs (samples per pixel, time, rays per second, energy).
/// Without a display it says so in one line and renders headless instead, so running the program never
/// just fails.
/// </summary>
public static class LiveWindow
{
    /// <summary>Opens the window and runs it until closed; returns the process exit code.</summary>
    public static int Run(WindowOptions options)
    {
        int result = Open(options, out LiveSession? session, out WindowHost? host);
        if (host is null || session is null) return result;
        using (session)
        using (host)
        {
            Console.WriteLine($"{session.Scene.Name}: {session.KernelName} at {options.Job.Width}x{options.Job.Height}. Keys:");
            foreach (string line in KeyHelp.Lines()) Console.WriteLine(line);
            session.Start();
            while (host.Tick())
            {
            }
        }
        return 0;
    }

    /// <summary>
    /// Opens the real window and hands a <see cref="WindowDriver"/> to <paramref name="test"/>, which runs
    /// the loop, reads back pixels and types keys; closes the window afterwards. Returns what
    /// <see cref="Run"/> would: 0, or the fallback's or an error's exit code when no window opened (then
    /// <paramref name="test"/> is not called).
    /// </summary>
    public static int RunForTest(WindowOptions options, Action<WindowDriver> test)
    {
        int result = Open(options, out LiveSession? session, out WindowHost? host);
        if (host is null || session is null) return result;
        using (session)
        using (host)
        {
            session.Start();
            test(new WindowDriver(host));
        }
        return 0;
    }

    private static int Open(WindowOptions options, out LiveSession? session, out WindowHost? host)
    {
        session = null;
        host = null;
        // Checked before any OpenTK type runs: a failed OpenTK initializer would stay failed for the process.
        if (!DisplayProbe.CanOpenDisplay(out string why)) return Fallback(options, $"No display available ({why})");
        RenderJob job = options.Job;
        try
        {
            session = new LiveSession(job.Scene, job.Kernel, job.Width, job.Height, job.Seed, options.ScreenshotFolder);
        }
        catch (Exception e) when (e is KeyNotFoundException or ArgumentException or InvalidOperationException)
        {
            Console.Error.WriteLine($"error: {e.Message}");
            return 2;
        }
        try
        {
            host = WindowHost.Open(session, job.Width, job.Height);
            return 0;
        }
        catch (Exception e) when (e is not OutOfMemoryException)
        {
            session.Dispose();
            session = null;
            return Fallback(options, $"No window could open ({e.GetBaseException().Message})");
        }
    }

    private static int Fallback(WindowOptions options, string reason)
    {
        string target = options.HeadlessOutput is null ? "" : $" to {options.HeadlessOutput}";
        Console.Error.WriteLine($"{reason}; rendering headless{target} instead");
        return options.HeadlessFallback();
    }
}
