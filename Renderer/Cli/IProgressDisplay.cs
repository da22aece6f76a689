namespace PathTracing.Rendering.Cli;

/// <summary>Shows how far a long piece of work is: a live bar on a terminal, plain lines in a log.</summary>
internal interface IProgressDisplay
{
    /// <summary>Runs <paramref name="work"/>, which reports its progress as (fraction done in [0, 1], a short status) through the action it is given.</summary>
    T Run<T>(string title, Func<Action<double, string>, T> work);
}

/// <summary>Picks the display for a run: Spectre.Console's bar when stdout is a terminal, else plain lines on stderr.</summary>
internal static class ProgressDisplay
{
    public static IProgressDisplay For(CliContext context) =>
        context.Interactive ? new SpectreProgressDisplay(context.Out) : new PlainProgressDisplay(context.Error);
}
