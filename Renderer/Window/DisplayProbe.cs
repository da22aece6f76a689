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
            // XInitThreads must be the process's first Xlib call; OpenTK's X11 back end makes it too.
            XInitThreads();
            IntPtr connection = XOpenDisplay(IntPtr.Zero);
            if (connection == IntPtr.Zero)
            {
                why = $"cannot open X display '{display}'";
                return false;
            }
            XCloseDisplay(connection);
            why = $"X display '{display}'";
            return true;
        }
        catch (Exception e) when (e is DllNotFoundException or EntryPointNotFoundException)
        {
            why = "libX11.so.6 is not installed (apt-get install libx11-6)";
            return false;
        }
    }

    [DllImport("libX11.so.6")]
    private static extern int XInitThreads();

    /// <summary>A null name means "the display DISPLAY names".</summary>
    [DllImport("libX11.so.6")]
    private static extern IntPtr XOpenDisplay(IntPtr name);

    [DllImport("libX11.so.6")]
    private static extern int XCloseDisplay(IntPtr display);
}
