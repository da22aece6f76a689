namespace PathTracing.Rendering.Window;

/// <summary>The live window for lecture demos.</summary>
public static class LiveWindow
{
    /// <summary>Opens the window and runs it until closed; returns the process exit code.</summary>
    public static int Run(WindowOptions options)
    {
        Console.Error.WriteLine("the live window is not available in this build; rendering headless instead");
        return options.HeadlessFallback();
    }
}
