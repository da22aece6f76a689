using System.Runtime.InteropServices;
using PathTracing.Imaging;

namespace PathTracing.Rendering.Cli;

/// <summary>
/// While a render (and its write) or a benchmark runs: the first Ctrl+C (SIGINT), SIGTERM (what
/// <c>timeout</c>, Docker, CI cancellation send) or SIGHUP (a closing terminal) asks it to stop after the
/// current frame, so what was accumulated is still written, and the exit code says which signal
/// (<see cref="ExitCodes.ForSignal"/>). A signal during the write lets the write finish. A second signal
/// ends the process at once, after deleting any temporary file being written (<see cref="AtomicFile.Abandon"/>).
/// Only these commands listen, so the live window keeps the signals' usual meaning.
/// </summary>
internal sealed class SignalScope : IDisposable
{
    private readonly CancellationTokenSource stop;
    private readonly TextWriter error;
    private readonly List<PosixSignalRegistration> registrations = [];
    private int received;

    public SignalScope(CliContext context)
    {
        stop = CancellationTokenSource.CreateLinkedTokenSource(context.Cancel);
        error = context.Error;
        if (!context.StopOnCtrlC) return;
        foreach (PosixSignal signal in new[] { PosixSignal.SIGINT, PosixSignal.SIGTERM, PosixSignal.SIGHUP })
        {
            try
            {
                registrations.Add(PosixSignalRegistration.Create(signal, OnSignal));
            }
            catch (PlatformNotSupportedException)
            {
                // SIGHUP or SIGTERM on a system without them: that signal keeps its default.
            }
        }
    }

    /// <summary>Cancelled by the context's token or by a signal.</summary>
    public CancellationToken Token => stop.Token;

    /// <summary>The exit code of the first signal received (130, 143, 129), or null when none came.</summary>
    public int? SignalExitCode { get; private set; }

    /// <summary>The command's exit code: the signal's that stopped it, else 130 when the context's token stopped it, else 0.</summary>
    public int ExitCode(bool interrupted) => SignalExitCode ?? (interrupted ? ExitCodes.Interrupted : ExitCodes.Ok);

    private void OnSignal(PosixSignalContext signal)
    {
        if (Interlocked.Increment(ref received) > 1)
        {
            // The second signal: no temporary file may stay behind, then the signal's default (the process ends).
            AtomicFile.Abandon();
            error.WriteLine($"{Name(signal.Signal)}: quitting at once");
            return;
        }
        signal.Cancel = true;
        SignalExitCode = ExitCodes.ForSignal(signal.Signal);
        error.WriteLine($"{Name(signal.Signal)}: stopping after this frame and saving (send it again to quit at once)");
        stop.Cancel();
    }

    private static string Name(PosixSignal signal) => signal == PosixSignal.SIGINT ? "Ctrl+C" : signal.ToString();

    public void Dispose()
    {
        foreach (PosixSignalRegistration registration in registrations) registration.Dispose();
        stop.Dispose();
    }
}
