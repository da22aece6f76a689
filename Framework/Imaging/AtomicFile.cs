using System.Diagnostics;
using System.Globalization;
using System.Text;

namespace PathTracing.Imaging;

/// <summary>
/// Writes a file completely or not at all: into a temporary file beside it, then renamed over it. The
/// temporary file is named <c>.&lt;start of the name&gt;.&lt;pid&gt;.&lt;random&gt;.tmp</c>, shortened so it fits
/// the file system's 255-byte name limit for any valid name; it is removed on every way out, including
/// a signal that ends the process (<see cref="Abandon"/>), and one left by a killed process (SIGKILL, a
/// power cut) is removed by the next write of the same file once its process is gone.
/// </summary>
public static class AtomicFile
{
    /// <summary>The longest file name, in UTF-8 bytes, that Linux, macOS and Windows file systems accept.</summary>
    public const int MaxNameBytes = 255;

    private static readonly Lock InFlightLock = new();
    private static readonly HashSet<string> InFlight = [];
    private static bool abandoned;

    /// <summary>
    /// Calls <paramref name="write"/> on a temporary file in the target's folder and moves it to
    /// <paramref name="path"/> once written and flushed. On any failure the temporary file is deleted
    /// and whatever was at <paramref name="path"/> before is left as it was. Errors of the file system
    /// name <paramref name="path"/>, never the temporary file.
    /// </summary>
    public static void Write(string path, Action<Stream> write)
    {
        string full = Path.GetFullPath(path);
        string folder = Path.GetDirectoryName(full) ?? ".";
        if (!Directory.Exists(folder)) throw new IOException($"cannot write '{path}': folder '{folder}' does not exist");
        RemoveStaleTemporaries(full);
        string temporary = Begin(full);
        try
        {
            using (var stream = new FileStream(temporary, FileMode.CreateNew, FileAccess.Write, FileShare.None))
            {
                write(stream);
                stream.Flush(flushToDisk: true);
            }
            lock (InFlightLock)
            {
                if (abandoned) throw new OperationCanceledException($"the write of '{path}' was abandoned: the process is ending");
                File.Move(temporary, full, overwrite: true);
                InFlight.Remove(temporary);
            }
        }
        catch (Exception e)
        {
            End(temporary);
            if (e is IOException or UnauthorizedAccessException && e.Message.Contains(temporary, StringComparison.Ordinal))
                throw Renamed(e, temporary, path);
            throw;
        }
    }

    /// <summary>
    /// Checks, before minutes of rendering, that <paramref name="path"/> could be written: creates and
    /// deletes a temporary file of the name <see cref="Write"/> would use. Throws an <see cref="IOException"/>
    /// or <see cref="UnauthorizedAccessException"/> that names <paramref name="path"/>.
    /// </summary>
    public static void Probe(string path)
    {
        string full = Path.GetFullPath(path);
        string temporary = Begin(full);
        try
        {
            using (new FileStream(temporary, FileMode.CreateNew, FileAccess.Write, FileShare.None)) { }
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            throw Renamed(e, temporary, path);
        }
        finally
        {
            End(temporary);
        }
    }

    /// <summary>
    /// The process is ending (a second Ctrl+C or SIGTERM): deletes every temporary file being written and
    /// makes any write still running fail instead of renaming. Safe to call from a signal handler.
    /// </summary>
    public static void Abandon()
    {
        lock (InFlightLock)
        {
            abandoned = true;
            foreach (string temporary in InFlight) TryDelete(temporary);
            InFlight.Clear();
        }
    }

    /// <summary>
    /// The temporary file's name for <paramref name="fileName"/> in process <paramref name="processId"/>:
    /// <c>.&lt;start of the name&gt;.&lt;pid&gt;.&lt;8 hex digits&gt;.tmp</c>, at most <see cref="MaxNameBytes"/> UTF-8 bytes.
    /// </summary>
    public static string TemporaryName(string fileName, int processId, string random)
    {
        string suffix = string.Create(CultureInfo.InvariantCulture, $".{processId}.{random}.tmp");
        return $".{Prefix(fileName, MaxNameBytes - 1 - suffix.Length)}{suffix}";
    }

    private static string Begin(string full)
    {
        string folder = Path.GetDirectoryName(full) ?? ".";
        string temporary = Path.Combine(folder, TemporaryName(Path.GetFileName(full), Environment.ProcessId, Guid.NewGuid().ToString("N")[..8]));
        lock (InFlightLock)
        {
            if (abandoned) throw new OperationCanceledException($"not writing '{full}': the process is ending");
            InFlight.Add(temporary);
        }
        return temporary;
    }

    private static void End(string temporary)
    {
        lock (InFlightLock)
        {
            TryDelete(temporary);
            InFlight.Remove(temporary);
        }
    }

    /// <summary>The longest start of <paramref name="name"/> of at most <paramref name="maxBytes"/> UTF-8 bytes, not splitting a character.</summary>
    private static string Prefix(string name, int maxBytes)
    {
        if (Encoding.UTF8.GetByteCount(name) <= maxBytes) return name;
        var prefix = new StringBuilder();
        int bytes = 0;
        foreach (Rune rune in name.EnumerateRunes())
        {
            if (bytes + rune.Utf8SequenceLength > maxBytes) break;
            bytes += rune.Utf8SequenceLength;
            prefix.Append(rune.ToString());
        }
        return prefix.ToString();
    }

    /// <summary>Deletes temporary files of <paramref name="full"/>'s name whose process is no longer running (it was killed mid-write).</summary>
    private static void RemoveStaleTemporaries(string full)
    {
        string folder = Path.GetDirectoryName(full) ?? ".";
        string prefix = "." + Prefix(Path.GetFileName(full), MaxNameBytes - 1 - ".4294967295.00000000.tmp".Length);
        try
        {
            foreach (string candidate in Directory.EnumerateFiles(folder, ".*.tmp"))
            {
                string name = Path.GetFileName(candidate);
                if (!name.StartsWith(prefix, StringComparison.Ordinal)) continue;
                string[] tail = name[prefix.Length..].Split('.');
                // What follows the name's start: [rest of the name parts...] pid, random, "tmp".
                if (tail.Length < 3 || tail[^1] != "tmp" || !IsRandom(tail[^2])
                    || !int.TryParse(tail[^3], NumberStyles.None, CultureInfo.InvariantCulture, out int pid)) continue;
                if (pid == Environment.ProcessId || IsRunning(pid)) continue;
                TryDelete(candidate);
            }
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            // Cleaning up is a courtesy: a folder that cannot be listed fails the write itself, with its own message.
        }
    }

    /// <summary>The random part: 8 hex digits, or the 32 of the longer names earlier versions wrote.</summary>
    private static bool IsRandom(string text) => text.Length is 8 or 32 && text.All(char.IsAsciiHexDigitLower);

    private static bool IsRunning(int pid)
    {
        try
        {
            using var process = Process.GetProcessById(pid);
            return !process.HasExited;
        }
        catch (ArgumentException)
        {
            return false;
        }
        catch (InvalidOperationException)
        {
            return false;
        }
    }

    private static void TryDelete(string file)
    {
        try { File.Delete(file); } catch (IOException) { } catch (UnauthorizedAccessException) { }
    }

    private static Exception Renamed(Exception e, string temporary, string path)
    {
        string message = e.Message.Replace(temporary, Path.GetFullPath(path), StringComparison.Ordinal);
        if (!message.StartsWith("cannot write", StringComparison.Ordinal)) message = $"cannot write '{path}': {message}";
        return e is UnauthorizedAccessException ? new UnauthorizedAccessException(message, e) : new IOException(message, e);
    }
}
