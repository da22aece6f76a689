using System.Runtime.ExceptionServices;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// The graders' parallel loop: dedicated threads, one per core, rather than the thread pool's. A kernel that loops for
/// ever inside one sample keeps its thread, which a check that timed out abandons; on the thread pool such threads would
/// starve every later check (the pool grows slowly). Each thread has the 64 MB stack of a check's thread, so a correct
/// but deep recursion (thousands of bounces) is not mistaken for an endless one.
/// </summary>
public static class Workers
{
    public const int StackBytes = 64 * 1024 * 1024;

    /// <summary>Runs <paramref name="body"/>(i) for i in [0, <paramref name="count"/>), in any order; rethrows the first exception.</summary>
    public static void For(int count, Action<int> body)
    {
        int threads = Math.Min(Environment.ProcessorCount, count);
        int next = -1;
        ExceptionDispatchInfo? failure = null;
        void Work()
        {
            try
            {
                for (int i = Interlocked.Increment(ref next); i < count && Volatile.Read(ref failure) is null; i = Interlocked.Increment(ref next))
                    body(i);
            }
            catch (Exception e)
            {
                Interlocked.CompareExchange(ref failure, ExceptionDispatchInfo.Capture(e), null);
            }
        }
        var workers = new Thread[threads];
        for (int t = 0; t < threads; t++)
        {
            workers[t] = new Thread(Work, StackBytes) { IsBackground = true, Name = $"grading worker {t}" };
            workers[t].Start();
        }
        foreach (Thread worker in workers) worker.Join();
        failure?.Throw();
    }
}
