namespace PathTracing.Rendering.Cli;

/// <summary>
/// Progress for a redirected stdout (a log, a pipe, CI): one line each time another tenth is done, on
/// stderr so stdout keeps only the result.
/// </summary>
internal sealed class PlainProgressDisplay(TextWriter writer) : IProgressDisplay
{
    public T Run<T>(string title, Func<Action<double, string>, T> work)
    {
        int tenthsShown = 0;
        return work((fraction, status) =>
        {
            int tenths = (int)Math.Floor(Math.Clamp(fraction, 0, 1) * 10);
            if (tenths <= tenthsShown) return;
            tenthsShown = tenths;
            writer.WriteLine($"{title}: {10 * tenths,3}%  {status}");
            writer.Flush();
        });
    }
}
