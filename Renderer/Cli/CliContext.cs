namespace PathTracing.Rendering.Cli;

/// <summary>
/// Where a command line run writes and what it may assume: the two text streams, whether stdout is a
/// terminal (then progress is a Spectre.Console bar, else plain lines), and the Ctrl+C token (a render
/// stops after the current frame and still writes what it has).
/// </summary>
public sealed record CliContext(TextWriter Out, TextWriter Error, bool Interactive = false, CancellationToken Cancel = default);
