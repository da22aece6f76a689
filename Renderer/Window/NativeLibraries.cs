using System.Reflection;
using System.Runtime.InteropServices;

namespace PathTracing.Rendering.Window;

/// <summary>
/// OpenTK 2.0 was built for .NET Framework and Mono, which read its <c>OpenTK.dll.config</c> to map its
/// Windows library names ("SDL2.dll", "opengl32.dll") to each system's; .NET 10 ignores that file. This
/// resolver does the same mapping: on Linux to the versioned names the runtime packages install (the
/// unversioned "libX11.so" exists only with the -dev packages), on macOS to SDL2's dylib beside the program
/// or where Homebrew (Apple Silicon and Intel) and MacPorts put it, and to Apple's OpenGL framework. With
/// SDL2 found, OpenTK prefers its SDL2 back end on every system; on Windows the names are already right,
/// and <c>SDL2.dll</c> beside the program is found there by Windows itself.
/// </summary>
internal static class NativeLibraries
{
    /// <summary>The systems the resolver knows, as <see cref="Candidates"/> takes them.</summary>
    public enum DesktopSystem { Windows, Linux, MacOS }

    private static readonly Dictionary<string, string[]> LinuxNames = new(StringComparer.Ordinal)
    {
        ["SDL2.dll"] = ["libSDL2-2.0.so.0"],
        ["libSDL2.so"] = ["libSDL2-2.0.so.0"],
        ["libX11"] = ["libX11.so.6"],
        ["libXi"] = ["libXi.so.6"],
        ["libXxf86vm"] = ["libXxf86vm.so.1"],
        ["libXinerama"] = ["libXinerama.so.1"],
        ["opengl32.dll"] = ["libGL.so.1"],
        ["libc"] = ["libc.so.6"],
        ["dl"] = ["libdl.so.2"],
        ["libEGL.dll"] = ["libEGL.so.1"],
    };

    /// <summary>Where macOS package managers put libraries: Homebrew on Apple Silicon, Homebrew on Intel, MacPorts.</summary>
    public static readonly IReadOnlyList<string> MacFolders = ["/opt/homebrew/lib", "/usr/local/lib", "/opt/local/lib"];

    /// <summary>SDL2's names on macOS: the versioned one Homebrew and MacPorts install, and the plain link.</summary>
    private static readonly string[] MacSdlNames = ["libSDL2-2.0.0.dylib", "libSDL2.dylib"];

    private static readonly Dictionary<string, string[]> MacNames = new(StringComparer.Ordinal)
    {
        ["opengl32.dll"] = ["/System/Library/Frameworks/OpenGL.framework/OpenGL"],
        ["libc"] = ["/usr/lib/libSystem.dylib"],
        ["dl"] = ["/usr/lib/libSystem.dylib"],
    };

    private static int registered;

    /// <summary>The system this process runs on.</summary>
    public static DesktopSystem Current =>
        OperatingSystem.IsWindows() ? DesktopSystem.Windows : OperatingSystem.IsMacOS() ? DesktopSystem.MacOS : DesktopSystem.Linux;

    /// <summary>
    /// Registers the resolver for OpenTK's assembly, once per process. It must run before any OpenTK type's
    /// static state is touched: <c>typeof</c> only loads the assembly and runs no OpenTK code.
    /// </summary>
    public static void Register()
    {
        if (Current == DesktopSystem.Windows || Interlocked.Exchange(ref registered, 1) == 1) return;
        NativeLibrary.SetDllImportResolver(typeof(OpenTK.GameWindow).Assembly, Resolve);
    }

    /// <summary>
    /// The files or names tried, in order, for OpenTK's library <paramref name="name"/> on <paramref name="system"/>,
    /// with the program in <paramref name="programFolder"/>; the name itself comes last, as the system's own search.
    /// </summary>
    public static IReadOnlyList<string> Candidates(DesktopSystem system, string name, string programFolder)
    {
        var candidates = new List<string>();
        switch (system)
        {
            case DesktopSystem.Linux:
                if (LinuxNames.TryGetValue(name, out string[]? linux)) candidates.AddRange(linux);
                break;
            case DesktopSystem.MacOS:
                if (IsSdl2(name))
                {
                    foreach (string file in MacSdlNames) candidates.Add(Path.Combine(programFolder, file));
                    foreach (string folder in MacFolders)
                        foreach (string file in MacSdlNames)
                            candidates.Add(Path.Combine(folder, file));
                }
                else if (MacNames.TryGetValue(name, out string[]? mac))
                {
                    candidates.AddRange(mac);
                }
                break;
            case DesktopSystem.Windows:
                if (IsSdl2(name)) candidates.Add(Path.Combine(programFolder, "SDL2.dll"));
                break;
        }
        candidates.Add(name);
        return candidates;
    }

    /// <summary>Where SDL2 would be loaded from on this system, or null when none of its candidates exists or loads.</summary>
    public static string? FindSdl2()
    {
        foreach (string candidate in Candidates(Current, "SDL2.dll", AppContext.BaseDirectory))
        {
            if (!NativeLibrary.TryLoad(candidate, out IntPtr handle)) continue;
            NativeLibrary.Free(handle);
            return candidate;
        }
        return null;
    }

    private static bool IsSdl2(string name) => name is "SDL2.dll" or "libSDL2.so" or "SDL2";

    private static IntPtr Resolve(string name, Assembly assembly, DllImportSearchPath? searchPath)
    {
        foreach (string candidate in Candidates(Current, name, AppContext.BaseDirectory))
        {
            bool isPath = Path.IsPathRooted(candidate);
            if (isPath ? NativeLibrary.TryLoad(candidate, out IntPtr handle) : NativeLibrary.TryLoad(candidate, assembly, searchPath, out handle))
                return handle;
        }
        return IntPtr.Zero;
    }
}
