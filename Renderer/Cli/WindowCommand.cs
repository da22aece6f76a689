using System.CommandLine;
using PathTracing.Rendering.Window;
using PathTracing.Scenes;

namespace PathTracing.Rendering.Cli;

/// <summary>
/// <c>window</c>, also what the program does without arguments: opens the live window for lecture demos.
/// The scene and kernel are resolved here first, once, so a typo fails with the same messages and exit codes as
/// <c>render</c>, and the window and its fallback take the job as it is. Where no window can open, the window
/// calls back to render the scene headless to <c>&lt;scene&gt;-&lt;kernel&gt;.png</c> in the current folder.
/// </summary>
internal static class WindowCommand
{
    /// <summary>The window's options, fresh for each command that takes them (the root command and <c>window</c>).</summary>
    private sealed record Options(Option<string?> Scene, Option<string?> Kernel, Option<ImageSize?> Size, Option<uint> Seed)
    {
        public static Options Create() => new(CliOptions.Scene(SceneLibrary.DefaultName), CliOptions.Kernel(), CliOptions.Size(), CliOptions.Seed());

        public void AddTo(Command command)
        {
            command.Options.Add(Scene);
            command.Options.Add(Kernel);
            command.Options.Add(Size);
            command.Options.Add(Seed);
        }
    }

    public static Command Create(CliContext context)
    {
        var command = new Command("window", "open the live window (the default when no command is given)");
        AddTo(command, context);
        return command;
    }

    /// <summary>Gives <paramref name="command"/> the window's options and makes it open the window.</summary>
    public static void AddTo(Command command, CliContext context)
    {
        var options = Options.Create();
        options.AddTo(command);
        command.SetAction(result => Cli.Guard(context, () => Execute(context,
            result.GetValue(options.Scene) ?? SceneLibrary.DefaultName, result.GetValue(options.Kernel), result.GetValue(options.Size),
            result.GetValue(options.Seed))));
    }

    /// <summary>
    /// Resolves the job and opens the window on it with <paramref name="openWindow"/> (<see cref="LiveWindow.Run"/>; a
    /// test passes its own, to see what the window is given); returns the exit code.
    /// </summary>
    public static int Execute(CliContext context, string sceneName, string? kernel, ImageSize? requestedSize, uint seed,
        Func<WindowOptions, int>? openWindow = null)
    {
        RenderJob job = SceneSetup.Resolve(sceneName, kernel, requestedSize, seed, context.Error);
        // The window's accumulators, or its headless fallback's, must fit as a render's would.
        MemoryCheck.Check(new ImageSize(job.Width, job.Height), requestedSize, sceneName);
        string fallbackFile = $"{SceneSetup.SceneLabel(sceneName)}-{job.Kernel}.png";
        int Fallback() => Cli.Guard(context, () => RenderCommand.Render(context, job, requestedSize, new RenderRequest(
            SamplesPerPixel: null, Time: null, SamplesPerFrame: 1, Threads: null, Exposure: 1, fallbackFile)));
        return (openWindow ?? LiveWindow.Run)(new WindowOptions(job, Fallback, HeadlessOutput: fallbackFile));
    }
}
