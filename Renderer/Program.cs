namespace PathTracing.Rendering;

internal static class Program
{
    private static int Main(string[] args)
    {
        Console.Error.WriteLine("the command line is being written");
        return args.Length == 0 ? 1 : 1;
    }
}
