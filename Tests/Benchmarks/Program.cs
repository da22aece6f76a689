using BenchmarkDotNet.Running;

namespace PathTracing.Benchmarks;

/// <summary>
/// Runs the benchmarks: <c>dotnet run -c Release --project Tests/Benchmarks -- --filter '*'</c>
/// (BenchmarkDotNet's own options: <c>--list flat</c>, <c>--job short</c>, ...).
/// </summary>
public static class Program
{
    public static void Main(string[] args) => BenchmarkSwitcher.FromAssembly(typeof(Program).Assembly).Run(args);
}
