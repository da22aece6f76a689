using System.CommandLine;
using System.CommandLine.Parsing;
using PathTracing.Assignments;
using PathTracing.Kernels;

namespace PathTracing.Rendering.Cli;

/// <summary>
/// The command line: <c>window</c> (the default), <c>render</c>, <c>bench</c>, <c>figures</c> and <c>list</c>. Everything
/// goes through <see cref="Run(string[], CliContext)"/>, so the tests run the program in-process. User
/// errors print one clear message and exit with a code from <see cref="ExitCodes"/>, never with a stack trace.
/// </summary>
public static class Cli
{
    /// <summary>Runs the command line with output to the given writers, as a redirected process would (plain progress lines); returns the exit code.</summary>
    public static int Run(string[] args, TextWriter stdout, TextWriter stderr) => Run(args, new CliContext(stdout, stderr));

    /// <summary>Runs the command line in <paramref name="context"/>; returns the exit code.</summary>
    public static int Run(string[] args, CliContext context)
    {
        try
        {
            RegisterStudentKernels();
            RootCommand root = CreateRoot(context);
            ParseResult result = root.Parse(args);
            if (result.Errors.Count > 0) return ReportParseErrors(context, result);
            return result.Invoke(new InvocationConfiguration
            {
                Output = context.Out,
                Error = context.Error,
                EnableDefaultExceptionHandler = false,
                ProcessTerminationTimeout = null,
            });
        }
        catch (Exception e)
        {
            return Guard(context, () => throw e);
        }
    }

    /// <summary>The students' kernels (the Assignments assembly) join the registry once, as the program starts, before any command looks one up.</summary>
    private static void RegisterStudentKernels() => KernelRegistry.AddAssembly(typeof(AssignmentsAssembly).Assembly);

    private static RootCommand CreateRoot(CliContext context)
    {
        var root = new RootCommand("PathTracer: the lecture's path tracing framework. Without a command it opens the live window.")
        {
            RenderCommand.Create(context),
            BenchCommand.Create(context),
            FiguresCommand.Create(context),
            ListCommand.Create(context),
            WindowCommand.Create(context),
        };
        WindowCommand.AddTo(root, context);
        return root;
    }

    /// <summary>Bad arguments: each problem on stderr (they name the option and the value), where to find help, exit 2.</summary>
    private static int ReportParseErrors(CliContext context, ParseResult result)
    {
        foreach (ParseError error in result.Errors) context.Error.WriteLine($"error: {error.Message}");
        string command = result.CommandResult.Command is RootCommand ? "" : $" {result.CommandResult.Command.Name}";
        string usage = command.Length == 0 ? " [command] [options]" : $"{command} [options]";
        context.Error.WriteLine($"usage: PathTracing.Renderer{usage}; see 'PathTracing.Renderer{command} --help'");
        return ExitCodes.Usage;
    }

    /// <summary>
    /// Runs a command's work and turns what it throws into an exit code: a <see cref="CliException"/>
    /// prints its message; anything else is unexpected and prints its type and message (exit 1).
    /// </summary>
    internal static int Guard(CliContext context, Func<int> work)
    {
        try
        {
            return work();
        }
        catch (CliException e)
        {
            context.Error.WriteLine($"error: {e.Message}");
            return e.ExitCode;
        }
        catch (OperationCanceledException)
        {
            context.Error.WriteLine("interrupted");
            return ExitCodes.Interrupted;
        }
        catch (NotImplementedException e)
        {
            // A student kernel whose exercise is not written yet: its stub says which exercise.
            context.Error.WriteLine($"error: not written yet: {e.Message}");
            return ExitCodes.Unexpected;
        }
        catch (OutOfMemoryException e)
        {
            context.Error.WriteLine($"error: out of memory: {e.Message} Try a smaller --size, fewer --threads, or close other programs.");
            return ExitCodes.Unexpected;
        }
        catch (InsufficientExecutionStackException e)
        {
            // Most likely a kernel whose recursion never ends, stopped by Scene.Intersect before the stack overflows.
            context.Error.WriteLine($"error: {e.Message}");
            return ExitCodes.Unexpected;
        }
        catch (Exception e)
        {
            context.Error.WriteLine($"error: unexpected {e.GetType().Name}: {e.Message}");
            return ExitCodes.Unexpected;
        }
    }
}
