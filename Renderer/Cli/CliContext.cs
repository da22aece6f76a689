namespace PathTracing.Rendering.Cli;

/// <summary>
/// Where a command line run writes and what it may assume: the two text streams, whether stdout is a
/// terminal (then progress is a Spectre.Console bar, else plain lines), a token that stops a render
/// after its current frame, and whether Ctrl+C, SIGTERM and SIGHUP should do the same (the real program; not the tests).
/// </summary>
public sealed record CliContext(TextWriter Out, TextWriter Error, bool Interactive = false, CancellationToken Cancel = default,
    bool StopOnCtrlC = false);
