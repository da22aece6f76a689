using System.Diagnostics;
using OpenTK.Input;

namespace PathTracing.Rendering.Window;

/// <summary>
/// Drives a real live window from a test (<see cref="LiveWindow.RunForTest"/>): runs the window's loop,
/// reads back what it drew, and types keys. Keys go through the X server with xdotool when it is
/// installed and the window can be focused, so they take the real KeyDown path; otherwise through the
/// same handler the KeyDown event calls. <see cref="KeyPath"/> says which was used.
/// </summary>
public sealed class WindowDriver
{
    private readonly WindowHost host;
    private readonly string? windowId;

    internal WindowDriver(WindowHost host)
    {
        this.host = host;
        windowId = FindAndFocus();
        KeyPath = windowId is null ? "KeyDown handler (xdotool unavailable)" : "xdotool";
    }

    public LiveSession Session => host.Session;
    /// <summary>"xdotool" while every key so far arrived through the X server; otherwise how keys were delivered.</summary>
    public string KeyPath { get; private set; }
    public int ClientWidth => host.ClientWidth;
    public int ClientHeight => host.ClientHeight;

    /// <summary>Runs the window's loop until <paramref name="condition"/> holds; false if it did not within the timeout.</summary>
    public bool RunUntil(Func<bool> condition, double timeoutSeconds = 30)
    {
        var clock = Stopwatch.StartNew();
        while (!condition())
        {
            if (clock.Elapsed.TotalSeconds > timeoutSeconds || !host.Tick()) return condition();
        }
        return true;
    }

    /// <summary>Runs the window's loop for <paramref name="seconds"/>.</summary>
    public void RunFor(double seconds)
    {
        var clock = Stopwatch.StartNew();
        while (clock.Elapsed.TotalSeconds < seconds && host.Tick())
        {
        }
    }

    /// <summary>Composes and draws the newest frame and reads it back with glReadPixels before the swap: RGBA rows from the top.</summary>
    public (byte[] Rgba, int Width, int Height) ReadFramebuffer()
    {
        (byte[], int, int) result = default;
        host.Tick((pixels, w, h) => result = (pixels, w, h));
        return result;
    }

    /// <summary>Types <paramref name="key"/> and runs the loop until the session has acted on it.</summary>
    public void SendKey(Key key, bool shift = false)
    {
        int before = Session.KeysHandled;
        string? name = XdotoolName(key);
        if (windowId is not null && name is not null)
        {
            Xdotool($"key --clearmodifiers {(shift ? "shift+" : "")}{name}");
            if (RunUntil(() => Session.KeysHandled > before, 5)) return;
            KeyPath = "KeyDown handler (a key sent with xdotool did not arrive)";
        }
        host.OnKeyDown(key, shift);
        if (KeyRouter.UsCharacter(key) is char typed) host.OnKeyPress(typed);
    }

    /// <summary>
    /// Types the X keysym <paramref name="keysym"/> (for example "plus") with xdotool, as the current keyboard
    /// layout of the X server produces it, and runs the loop until the session acted; false when xdotool is
    /// missing or nothing was acted on within the timeout.
    /// </summary>
    public bool TypeKeysym(string keysym, double timeoutSeconds = 5)
    {
        int before = Session.KeysHandled;
        if (windowId is null || Xdotool($"key --clearmodifiers {keysym}") is null) return false;
        return RunUntil(() => Session.KeysHandled > before, timeoutSeconds);
    }

    /// <summary>Runs <paramref name="program"/> (a test sets the X keyboard layout with setxkbmap) and returns its output, or null when it is missing or fails.</summary>
    public static string? Run(string program, string arguments) => RunProgram(program, arguments);

    /// <summary>
    /// Drags with the left mouse button from (<paramref name="fromX"/>, <paramref name="fromY"/>) to
    /// (<paramref name="toX"/>, <paramref name="toY"/>) in window pixels, in <paramref name="steps"/> moves:
    /// through the X server with xdotool when it is there, otherwise through the window's own mouse handlers.
    /// </summary>
    public void Drag(int fromX, int fromY, int toX, int toY, int steps = 4)
    {
        if (windowId is not null && Xdotool($"mousemove --window {windowId} {fromX} {fromY}") is not null)
        {
            RunFor(0.1);
            Xdotool("mousedown 1");
            RunFor(0.1);
            for (int i = 1; i <= steps; i++)
            {
                Xdotool($"mousemove --window {windowId} {fromX + (toX - fromX) * i / steps} {fromY + (toY - fromY) * i / steps}");
                RunFor(0.05);
            }
            Xdotool("mouseup 1");
            RunFor(0.1);
            return;
        }
        MousePath = "mouse handlers (xdotool unavailable)";
        host.OnMouseMove(fromX, fromY);
        host.OnMouseButton(MouseButton.Left, true, fromX, fromY);
        for (int i = 1; i <= steps; i++) host.OnMouseMove(fromX + (toX - fromX) * i / steps, fromY + (toY - fromY) * i / steps);
        host.OnMouseButton(MouseButton.Left, false, toX, toY);
    }

    /// <summary>
    /// Clicks the right mouse button at (<paramref name="x"/>, <paramref name="y"/>) in window pixels and runs the loop until
    /// the session has acted on it: through the X server with xdotool when it is there, else through the window's handlers.
    /// </summary>
    public void RightClick(int x, int y)
    {
        int before = Session.KeysHandled;
        if (windowId is not null && Xdotool($"mousemove --window {windowId} {x} {y}") is not null)
        {
            RunFor(0.1);
            Xdotool("click 3");
            if (RunUntil(() => Session.KeysHandled > before, 5)) return;
        }
        MousePath = windowId is null ? "mouse handlers (xdotool unavailable)" : "mouse handlers (a click sent with xdotool did not arrive)";
        host.OnMouseMove(x, y);
        host.OnMouseButton(MouseButton.Right, true, x, y);
        host.OnMouseButton(MouseButton.Right, false, x, y);
    }

    /// <summary>Moves the mouse to (<paramref name="x"/>, <paramref name="y"/>) in window pixels: with xdotool when it is there, else through the window's handler.</summary>
    public void MoveMouse(int x, int y)
    {
        if (windowId is not null && Xdotool($"mousemove --window {windowId} {x} {y}") is not null)
        {
            RunFor(0.2);
            return;
        }
        MousePath = "mouse handlers (xdotool unavailable)";
        host.OnMouseMove(x, y);
    }

    /// <summary>"xdotool" while every drag went through the X server.</summary>
    public string MousePath { get; private set; } = "xdotool";

    /// <summary>Sets the window's client area; the session re-renders at the new size.</summary>
    public void Resize(int width, int height)
    {
        host.Resize(width, height);
        host.Tick();
    }

    private string? FindAndFocus()
    {
        for (int attempt = 0; attempt < 20; attempt++)
        {
            host.Tick();
            string? ids = Xdotool($"search --name \"^{WindowHost.TitlePrefix}\"");
            if (ids is null) return null;
            string? id = ids.Split('\n', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries)
                .LastOrDefault(s => s.All(char.IsAsciiDigit));
            if (id is not null)
            {
                Xdotool($"windowfocus --sync {id}");
                for (int i = 0; i < 10; i++) host.Tick();
                return id;
            }
            Thread.Sleep(50);
        }
        return null;
    }

    /// <summary>Runs xdotool and returns its output, or null when it is not installed or fails.</summary>
    private static string? Xdotool(string arguments) => RunProgram("xdotool", arguments);

    private static string? RunProgram(string program, string arguments)
    {
        try
        {
            using var process = Process.Start(new ProcessStartInfo(program, arguments)
            {
                RedirectStandardOutput = true,
                RedirectStandardError = true,
                UseShellExecute = false,
            });
            if (process is null) return null;
            // Outputs are a line or two, far below the pipe's buffer, so waiting before reading cannot deadlock.
            if (!process.WaitForExit(5000))
            {
                process.Kill();
                return null;
            }
            return process.ExitCode == 0 ? process.StandardOutput.ReadToEnd() : null;
        }
        catch (System.ComponentModel.Win32Exception)
        {
            return null;
        }
    }

    private static string? XdotoolName(Key key) => key switch
    {
        >= Key.A and <= Key.Z => ((char)('a' + (key - Key.A))).ToString(),
        >= Key.Number0 and <= Key.Number9 => ((char)('0' + (key - Key.Number0))).ToString(),
        Key.Space => "space",
        Key.Escape => "Escape",
        Key.Plus => "equal",
        Key.Minus => "minus",
        Key.BracketLeft => "bracketleft",
        Key.BracketRight => "bracketright",
        Key.PageUp => "Prior",
        Key.PageDown => "Next",
        Key.Left => "Left",
        Key.Right => "Right",
        Key.Up => "Up",
        Key.Down => "Down",
        Key.F11 => "F11",
        Key.Home => "Home",
        _ => null,
    };
}
