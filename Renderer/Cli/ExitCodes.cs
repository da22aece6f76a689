namespace PathTracing.Rendering.Cli;

/// <summary>The process exit codes of the command line, so scripts and graders can tell failures apart.</summary>
public static class ExitCodes
{
    public const int Ok = 0;
    /// <summary>Something went wrong that is not the user's fault: a bug, reported with its message.</summary>
    public const int Unexpected = 1;
    /// <summary>Bad arguments: an unknown option or command, a bad value, an unknown kernel, an unsupported output format.</summary>
    public const int Usage = 2;
    /// <summary>The scene could not be loaded (no such built-in scene or file, or an error in the file).</summary>
    public const int Scene = 3;
    /// <summary>The output file could not be written; nothing was left behind.</summary>
    public const int Output = 4;
    /// <summary>Interrupted by Ctrl+C (128 + SIGINT, as shells report it); what was rendered was still written.</summary>
    public const int Interrupted = 130;
}
