using System.Reflection;
using System.Runtime.InteropServices;

namespace PathTracing.Rendering.Window;

/// <summary>
/// OpenTK 2.0 was built for .NET Framework and Mono, which read its <c>OpenTK.dll.config</c> to map
/// Windows library names ("SDL2.dll", "opengl32.dll") to Linux ones; .NET 10 ignores that file. This
/// resolver does the same mapping, to the versioned names the runtime packages install (the unversioned
/// "libX11.so" exists only with the -dev packages).
/// </summary>
internal static class NativeLibraries
{
    private static readonly Dictionary<string, string> LinuxNames = new(StringComparer.Ordinal)
    {
        ["SDL2.dll"] = "libSDL2-2.0.so.0",
        ["libSDL2.so"] = "libSDL2-2.0.so.0",
        ["libX11"] = "libX11.so.6",
        ["libXi"] = "libXi.so.6",
        ["libXxf86vm"] = "libXxf86vm.so.1",
        ["libXinerama"] = "libXinerama.so.1",
        ["opengl32.dll"] = "libGL.so.1",
        ["libc"] = "libc.so.6",
        ["dl"] = "libdl.so.2",
        ["libEGL.dll"] = "libEGL.so.1",
    };

    private static int registered;

    /// <summary>
    /// Registers the resolver for OpenTK's assembly, once per process. It must run before any OpenTK type's
    /// static state is touched: <c>typeof</c> only loads the assembly and runs no OpenTK code.
    /// On Windows and macOS OpenTK's own names are right, so nothing is registered.
    /// </summary>
    public static void Register()
    {
        if (!OperatingSystem.IsLinux() || Interlocked.Exchange(ref registered, 1) == 1) return;
        NativeLibrary.SetDllImportResolver(typeof(OpenTK.GameWindow).Assembly, Resolve);
    }

    private static IntPtr Resolve(string name, Assembly assembly, DllImportSearchPath? searchPath)
    {
        if (LinuxNames.TryGetValue(name, out string? linuxName) && NativeLibrary.TryLoad(linuxName, assembly, searchPath, out IntPtr handle))
            return handle;
        return NativeLibrary.TryLoad(name, assembly, searchPath, out handle) ? handle : IntPtr.Zero;
    }
}
