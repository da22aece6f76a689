namespace PathTracing.Rendering.Cli;

/// <summary>
/// While a render or a benchmark runs: the first Ctrl+C asks it to stop after the current frame (so
/// what was accumulated is still written), a second one ends the process at once. Only these commands
/// listen, so the live window keeps Ctrl+C's usual meaning.
/// </summary>
internal sealed class CtrlCScope : IDisposable
{
    private readonly CancellationTokenSource stop;
    private readonly TextWriter error;
    private readonly bool listening;

    public CtrlCScope(CliContext context)
    {
        stop = CancellationTokenSource.CreateLinkedTokenSource(context.Cancel);
        error = context.Error;
        listening = context.StopOnCtrlC;
        if (listening) Console.CancelKeyPress += OnCancelKeyPress;
    }

    /// <summary>Cancelled by the context's token or by Ctrl+C.</summary>
    public CancellationToken Token => stop.Token;

    private void OnCancelKeyPress(object? sender, ConsoleCancelEventArgs e)
    {
        if (stop.IsCancellationRequested) return;
        e.Cancel = true;
        error.WriteLine("Ctrl+C: stopping after this frame (press again to quit at once)");
        stop.Cancel();
    }

    public void Dispose()
    {
        if (listening) Console.CancelKeyPress -= OnCancelKeyPress;
        stop.Dispose();
    }
}
