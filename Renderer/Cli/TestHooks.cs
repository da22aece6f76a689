using System.Globalization;

namespace PathTracing.Rendering.Cli;

/// <summary>
/// A hook for the signal tests only, off unless its environment variable is set: with
/// <c>PATHTRACER_TEST_PAUSE_WRITE_MS=N</c> the output's write pauses N milliseconds after its first bytes
/// (the PFM header), after printing <c>test hook: pausing the write of ...</c> on stderr, so a test can
/// send a signal while the temporary file exists. Nothing else changes.
/// </summary>
internal static class TestHooks
{
    public const string PauseWriteVariable = "PATHTRACER_TEST_PAUSE_WRITE_MS";

    /// <summary><paramref name="file"/> itself, or with the hook set a stream that pauses once after its first write.</summary>
    public static Stream PausingWrite(Stream file, string path) =>
        int.TryParse(Environment.GetEnvironmentVariable(PauseWriteVariable), NumberStyles.None, CultureInfo.InvariantCulture, out int ms) && ms > 0
            ? new PausingStream(file, path, ms) : file;

    private sealed class PausingStream(Stream inner, string path, int milliseconds) : Stream
    {
        private bool paused;

        public override bool CanRead => false;
        public override bool CanSeek => false;
        public override bool CanWrite => true;
        public override long Length => inner.Length;
        public override long Position { get => inner.Position; set => throw new NotSupportedException(); }
        public override void Flush() => inner.Flush();
        public override int Read(byte[] buffer, int offset, int count) => throw new NotSupportedException();
        public override long Seek(long offset, SeekOrigin origin) => throw new NotSupportedException();
        public override void SetLength(long value) => throw new NotSupportedException();
        public override void Write(byte[] buffer, int offset, int count) => Write(buffer.AsSpan(offset, count));

        public override void Write(ReadOnlySpan<byte> buffer)
        {
            inner.Write(buffer);
            if (paused) return;
            paused = true;
            inner.Flush();
            Console.Error.WriteLine($"test hook: pausing the write of {path} for {milliseconds} ms");
            Console.Error.Flush();
            Thread.Sleep(milliseconds);
        }
    }
}
