using OpenTK.Input;
using PathTracing.Rendering.Window;

namespace PathTracing.Tests.Window;

/// <summary>What the window tests do to a session again and again: step it, look at what it shows, compare pictures.</summary>
internal static class SessionHelpers
{
    /// <summary>Renders <paramref name="count"/> frames synchronously (<see cref="LiveSession.Step"/>).</summary>
    public static void Steps(LiveSession session, int count)
    {
        for (int i = 0; i < count; i++) session.Step();
    }

    /// <summary>The bytes the window would upload, without the overlay.</summary>
    public static byte[] Shown(LiveSession session)
    {
        if (session.ShowOverlay) session.HandleKey(Key.O);
        var frame = new DisplayFrame();
        session.Compose(frame);
        return frame.Rgba;
    }

    /// <summary>Largest difference of any colour channel between two RGBA images (alpha ignored).</summary>
    public static int LargestDifference(byte[] a, byte[] b)
    {
        Assert.Equal(a.Length, b.Length);
        int largest = 0;
        for (int i = 0; i < a.Length; i++)
            if (i % 4 != 3) largest = Math.Max(largest, Math.Abs(a[i] - b[i]));
        return largest;
    }
}
