using System.Runtime.InteropServices;

namespace PathTracing.Rendering.Cli;

/// <summary>The process exit codes of the command line, so scripts and graders can tell failures apart.</summary>
public static class ExitCodes
{
    public const int Ok = 0;
    /// <summary>Something went wrong that is not the user's fault: a bug, reported with its message; or out of memory.</summary>
    public const int Unexpected = 1;
    /// <summary>Bad arguments: an unknown option, command or scene name, a bad value, an unknown kernel, an unsupported output format, an image too large for the memory.</summary>
    public const int Usage = 2;
    /// <summary>The scene file could not be loaded (an error in the file, or its film too large for the memory).</summary>
    public const int Scene = 3;
    /// <summary>The output file could not be written (checked before rendering where possible); nothing was left behind.</summary>
    public const int Output = 4;
    /// <summary>Stopped by SIGHUP (128 + 1: a closing terminal); what was rendered was still written.</summary>
    public const int HangUp = 129;
    /// <summary>Interrupted by Ctrl+C (128 + SIGINT, as shells report it); what was rendered was still written.</summary>
    public const int Interrupted = 130;
    /// <summary>Stopped by SIGTERM (128 + 15: <c>timeout</c>, <c>docker stop</c>, CI cancellation); what was rendered was still written.</summary>
    public const int Terminated = 143;

    /// <summary>128 + the signal's number, as shells report a process the signal ended.</summary>
    public static int ForSignal(PosixSignal signal) => signal switch
    {
        PosixSignal.SIGHUP => HangUp,
        PosixSignal.SIGTERM => Terminated,
        _ => Interrupted,
    };
}
