using PathTracing.Rendering.Cli;

namespace PathTracing.Rendering;

/// <summary>
/// The program: <c>dotnet run --project Renderer</c> opens the live window; <c>render</c>, <c>bench</c> and
/// <c>list</c> work headless (see <see cref="Cli.Cli"/>). The first Ctrl+C asks a render to stop after
/// the current frame and write what it has; a second one ends the process at once.
/// </summary>
internal static class Program
{
    private static int Main(string[] args)
    {
        using var cancel = new CancellationTokenSource();
        Console.CancelKeyPress += (_, e) =>
        {
            if (cancel.IsCancellationRequested) return;
            e.Cancel = true;
            Console.Error.WriteLine("Ctrl+C: stopping after this frame (press again to quit at once)");
            cancel.Cancel();
        };
        var context = new CliContext(Console.Out, Console.Error, Interactive: !Console.IsOutputRedirected, cancel.Token);
        return Cli.Cli.Run(args, context);
    }
}
