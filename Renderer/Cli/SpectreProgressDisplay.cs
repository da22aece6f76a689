using Spectre.Console;

namespace PathTracing.Rendering.Cli;

/// <summary>A live Spectre.Console progress bar with the elapsed and remaining time, for a terminal.</summary>
internal sealed class SpectreProgressDisplay(TextWriter writer) : IProgressDisplay
{
    private const double Steps = 1000;

    public T Run<T>(string title, Func<Action<double, string>, T> work)
    {
        IAnsiConsole console = AnsiConsole.Create(new AnsiConsoleSettings { Out = new AnsiConsoleOutput(writer) });
        return console.Progress()
            .AutoClear(false)
            .Columns(new TaskDescriptionColumn { Alignment = Justify.Left }, new ProgressBarColumn(), new PercentageColumn(),
                new ElapsedTimeColumn(), new RemainingTimeColumn())
            .Start(progress =>
            {
                ProgressTask task = progress.AddTask(Markup.Escape(title), maxValue: Steps);
                T result = work((fraction, status) =>
                {
                    task.Value = Math.Clamp(fraction, 0, 1) * Steps;
                    task.Description = Markup.Escape($"{title}  {status}");
                });
                task.Value = Steps;
                return result;
            });
    }
}
