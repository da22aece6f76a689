namespace PathTracing.Rendering.Window;

/// <summary>The window's keys, printed to the console at start and shown on H (docs/WINDOW.md has the same table).</summary>
public static class KeyHelp
{
    public static IReadOnlyList<(string Keys, string Action)> Keys { get; } =
    [
        ("1..9, 0", "pick a kernel, 0 the tenth (split screen: left half; Shift+1..9, 0: right half); resets"),
        ("W A S D Q E", "move the camera: forward, left, back, right, down, up; resets"),
        ("arrow keys", "turn the camera; resets"),
        ("Space", "pause / continue"),
        ("R", "reset the accumulation"),
        ("+ / -", "exposure up / down (no reset)"),
        ("[ ] or PgUp PgDn", "samples per pixel per frame, 1..16"),
        ("P", "save the average as PNG and linear PFM"),
        ("V", "noise view: standard error of each pixel's mean as a heat map"),
        ("F", "split screen: two kernels side by side (method1 | method2)"),
        ("I", "show objIdx, distance t and material under the mouse"),
        ("O", "hide / show the text overlay"),
        ("H", "show / hide this help"),
        ("Esc", "close the window"),
    ];

    /// <summary>The table as console lines.</summary>
    public static IEnumerable<string> Lines() => Keys.Select(k => $"  {k.Keys,-18} {k.Action}");
}
