using System.CommandLine;
using PathTracing.Kernels;
using PathTracing.Scenes;

namespace PathTracing.Rendering.Cli;

/// <summary><c>list</c>: the names <c>--scene</c> and <c>--kernel</c> accept, with what each one is.</summary>
internal static class ListCommand
{
    public static Command Create(CliContext context)
    {
        var command = new Command("list", "list the built-in scenes and the registered kernels");
        command.SetAction(_ => Cli.Guard(context, () => Execute(context)));
        return command;
    }

    public static int Execute(CliContext context)
    {
        TextWriter output = context.Out;
        IReadOnlyList<KernelInfo> kernels = KernelRegistry.All;
        int width = SceneLibrary.BuiltIn.Select(s => s.Name.Length).Concat(kernels.Select(k => k.Name.Length)).Max() + 2;

        output.WriteLine("Scenes (--scene; a scene file path works too):");
        foreach (SceneInfo scene in SceneLibrary.BuiltIn)
        {
            string mark = scene.Name == SceneLibrary.DefaultName ? " (default)" : "";
            output.WriteLine($"  {scene.Name.PadRight(width)}{scene.Description}{mark}");
        }
        output.WriteLine();
        output.WriteLine("Kernels (--kernel):");
        foreach (KernelInfo kernel in kernels)
        {
            string mark = string.Equals(kernel.Name, KernelRegistry.DefaultName, StringComparison.OrdinalIgnoreCase) ? " (default)" : "";
            output.WriteLine($"  {kernel.Name.PadRight(width)}{kernel.Description}{mark}");
        }
        return ExitCodes.Ok;
    }
}
