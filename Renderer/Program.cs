using PathTracing.Rendering.Cli;

namespace PathTracing.Rendering;

/// <summary>
/// The program: <c>dotnet run --project Renderer</c> opens the live window; <c>render</c>, <c>bench</c> and
/// <c>list</c> work headless (see <see cref="Cli.Cli"/>). During a render the first Ctrl+C, SIGTERM or SIGHUP
/// stops after the current frame and writes what was accumulated; a second one ends the process at once.
/// </summary>
internal static class Program
{
    private static int Main(string[] args) =>
        Cli.Cli.Run(args, new CliContext(Console.Out, Console.Error, Interactive: !Console.IsOutputRedirected, StopOnCtrlC: true));
}
