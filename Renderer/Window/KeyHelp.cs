namespace PathTracing.Rendering.Window;

/// <summary>The window's keys, printed to the console at start and shown on H (docs/WINDOW.md has the same table).</summary>
public static class KeyHelp
{
    public static IReadOnlyList<(string Keys, string Action)> Keys { get; } =
    [
        ("1..9, 0", "pick a kernel, 0 the tenth (split screen: left half; Shift+1..9, 0: right half); resets"),
        ("W A S D Q E", "move the camera: forward, left, back, right, down, up; resets"),
        ("arrow keys", "turn the camera; resets"),
        ("left mouse drag", "look around: the scene follows the pointer; resets"),
        ("J / K", "lens aperture smaller / larger, a stop a key (K opens a pinhole, J closes the smallest); resets"),
        ("N / M", "focus nearer / farther; resets"),
        ("right click", "focus on what is under the mouse; resets"),
        ("Home", "back to the scene's own camera; resets"),
        ("Space", "pause / continue"),
        ("R", "reset the accumulation"),
        ("+ / -", "exposure up / down, the characters typed on any layout, or keypad + -; no reset"),
        ("[ ] or PgDn PgUp", "samples per pixel per frame, 1..16 (the first frame after a reset takes 1)"),
        ("P", "save the average as PNG and linear PFM"),
        ("V", "noise view: standard error of each pixel's mean, black 0 .. white; blue: no estimate yet"),
        ("B", "shutter open / closed: motion blur on, or the still picture at its opening; resets"),
        ("F", "split screen: two kernels, each renders the whole frame, each half shows its own (method1 | method2)"),
        ("I", "show objIdx, distance t and material under the mouse"),
        ("O", "hide / show the text overlay"),
        ("H", "show / hide this help"),
        ("F11", "fullscreen on / off (the render keeps its size, scaled to fit)"),
        ("Esc", "close the window"),
    ];

    /// <summary>The table as console lines.</summary>
    public static IEnumerable<string> Lines() => Keys.Select(k => $"  {k.Keys,-18} {k.Action}");
}
