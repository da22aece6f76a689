using System.Reflection.Metadata;

[assembly: MetadataUpdateHandler(typeof(PathTracing.Rendering.Window.HotReload))]

namespace PathTracing.Rendering.Window;

/// <summary>
/// .NET Hot Reload for the live window: under <c>dotnet watch --project Renderer</c> an edit to a kernel (a student's
/// in Assignments, or one of the framework's) is patched into the running program, and then the runtime calls
/// <see cref="UpdateApplication"/>. Every open session drops its kernel instances, so the next frame is made by
/// new objects of the edited code, and restarts its average: the picture converges again with the new kernel.
/// </summary>
internal static class HotReload
{
    private static readonly object Gate = new();
    private static readonly List<WeakReference<LiveSession>> Sessions = [];

    /// <summary>How many updates have been applied since the program started.</summary>
    public static int Updates { get; private set; }

    /// <summary>Called by a session as it opens: it hears of every update until <see cref="Unregister"/>.</summary>
    public static void Register(LiveSession session)
    {
        lock (Gate)
        {
            Sessions.RemoveAll(r => !r.TryGetTarget(out _));
            Sessions.Add(new WeakReference<LiveSession>(session));
        }
    }

    public static void Unregister(LiveSession session)
    {
        lock (Gate) Sessions.RemoveAll(r => !r.TryGetTarget(out LiveSession? s) || ReferenceEquals(s, session));
    }

    /// <summary>The runtime's first call after an update: nothing of the window caches reflection, so nothing to clear beyond the kernels.</summary>
    public static void ClearCache(Type[]? types)
    {
    }

    /// <summary>The runtime's call after an update (<paramref name="types"/>: the types changed, or null when unknown): every session reloads.</summary>
    public static void UpdateApplication(Type[]? types)
    {
        LiveSession[] live;
        lock (Gate)
        {
            Updates++;
            live = Sessions.Select(r => r.TryGetTarget(out LiveSession? s) ? s : null).OfType<LiveSession>().ToArray();
        }
        string what = types is { Length: > 0 } ? string.Join(", ", types.Select(t => t.Name).Distinct().Take(4)) : "code";
        foreach (LiveSession session in live) session.ReloadKernels($"hot reload: {what} changed; restarted");
    }
}
