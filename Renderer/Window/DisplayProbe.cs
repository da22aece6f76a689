using System.Runtime.InteropServices;

namespace PathTracing.Rendering.Window;

/// <summary>
/// Answers "can a window open here?" without touching OpenTK: a failed OpenTK type initializer stays
/// failed for the whole process, so the window asks Xlib directly first.
/// </summary>
public static class DisplayProbe
{
    /// <summary>What the probe knows: a display is there, none is, or it cannot tell without opening a window.</summary>
    public enum Answer { Yes, No, Unknown }

    /// <summary>
    /// False only when no window can open: on Linux, when no X display opens; on Windows, in a session with
    /// no desktop (a service); macOS has no cheap check, so there the window's own try/catch is the guard.
    /// <paramref name="why"/> says what was found.
    /// </summary>
    public static bool CanOpenDisplay(out string why) => Probe(out why) != Answer.No;

    /// <summary>
    /// Yes where a display was seen (Linux: an X display opened), No where none can be, Unknown where
    /// only opening a window would tell (Windows and macOS): tests of the real window run on Yes only.
    /// </summary>
    public static Answer Probe(out string why)
    {
        if (OperatingSystem.IsWindows())
        {
            if (!Environment.UserInteractive)
            {
                why = "Windows: this session has no desktop (a service)";
                return Answer.No;
            }
            why = "Windows: a desktop session; no check before the window opens";
            return Answer.Unknown;
        }
        if (OperatingSystem.IsMacOS())
        {
            string? sdl2 = NativeLibraries.FindSdl2();
            why = sdl2 is null
                ? "macOS: no check before the window opens; SDL2 not found (brew install sdl2), so OpenTK's own Cocoa back end, untested, is tried"
                : $"macOS: no check before the window opens; SDL2 from {sdl2}";
            return Answer.Unknown;
        }
        return ProbeX11(out why) ? Answer.Yes : Answer.No;
    }

    private static bool ProbeX11(out string why)
    {
        string? display = Environment.GetEnvironmentVariable("DISPLAY");
        if (string.IsNullOrEmpty(display))
        {
            why = string.IsNullOrEmpty(Environment.GetEnvironmentVariable("WAYLAND_DISPLAY"))
                ? "DISPLAY is not set"
                : "DISPLAY is not set: a Wayland session without XWayland, which the window needs";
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
