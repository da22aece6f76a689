using System.Runtime.InteropServices;

namespace PathTracing.Rendering.Window;

/// <summary>
/// Answers "can a window open here?" without touching OpenTK: a failed OpenTK type initializer stays
/// failed for the whole process, so the window asks Xlib directly first.
/// </summary>
public static class DisplayProbe
{
    /// <summary>
    /// True when an X display can be opened (Linux), or on Windows and macOS, where there is no cheap
    /// check and the window's own try/catch is the guard. <paramref name="why"/> says what failed.
    /// </summary>
    public static bool CanOpenDisplay(out string why)
    {
        if (!OperatingSystem.IsLinux())
        {
            why = "not Linux: no X display check";
            return true;
        }
        string? display = Environment.GetEnvironmentVariable("DISPLAY");
        if (string.IsNullOrEmpty(display))
        {
            why = "DISPLAY is not set";
            return false;
        }
        try
        {
            lock (Gate)
            {
                if (connection != IntPtr.Zero)
                {
                    why = $"X display '{display}'";
                    return true;
                }
                // XInitThreads must be the process's first Xlib call; OpenTK's X11 back end makes it too.
                XInitThreads();
                for (int attempt = 0; attempt < 5 && connection == IntPtr.Zero; attempt++)
                {
                    if (attempt > 0) Thread.Sleep(20);
                    connection = XOpenDisplay(IntPtr.Zero);
                }
                if (connection == IntPtr.Zero)
                {
                    why = $"cannot open X display '{display}'";
                    return false;
                }
                why = $"X display '{display}'";
                return true;
            }
        }
        catch (Exception e) when (e is DllNotFoundException or EntryPointNotFoundException)
        {
            why = "libX11.so.6 is not installed (apt-get install libx11-6)";
            return false;
        }
    }

    private static readonly object Gate = new();

    /// <summary>
    /// The probe's connection stays open for the life of the process. Xlib opening a display right after
    /// the process closed its last one fails now and then (measured under Xvfb: 25 of 200 open-close
    /// cycles; none while another connection is open), and SDL opens its own right after this probe.
    /// </summary>
    private static IntPtr connection;

    [DllImport("libX11.so.6")]
    private static extern int XInitThreads();

    /// <summary>A null name means "the display DISPLAY names".</summary>
    [DllImport("libX11.so.6")]
    private static extern IntPtr XOpenDisplay(IntPtr name);
}
