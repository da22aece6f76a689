namespace PathTracing.Rendering.Cli;

/// <summary>A user error: its message is printed as it is (no stack trace) and the process exits with <see cref="ExitCode"/>.</summary>
public sealed class CliException(int exitCode, string message, Exception? inner = null) : Exception(message, inner)
{
    public int ExitCode { get; } = exitCode;
}
