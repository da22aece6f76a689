using PathTracing.Rendering.Window;
using static PathTracing.Rendering.Window.NativeLibraries;

namespace PathTracing.Tests.Window;

/// <summary>
/// The names OpenTK 2.0 asks for ("SDL2.dll", "opengl32.dll", Mono's Windows spellings) and the files the resolver
/// tries for each on each system, in order: macOS is never run here, so this is what shows its mapping.
/// </summary>
[Trait("Category", "Window")]
public sealed class NativeLibrariesTests
{
    private const string Program = "/Applications/PathTracer";

    [Fact]
    public void On_macOS_SDL2_is_looked_for_beside_the_program_then_in_Homebrew_and_MacPorts_folders()
    {
        Assert.Equal(
        [
            "/Applications/PathTracer/libSDL2-2.0.0.dylib", "/Applications/PathTracer/libSDL2.dylib",
            "/opt/homebrew/lib/libSDL2-2.0.0.dylib", "/opt/homebrew/lib/libSDL2.dylib",
            "/usr/local/lib/libSDL2-2.0.0.dylib", "/usr/local/lib/libSDL2.dylib",
            "/opt/local/lib/libSDL2-2.0.0.dylib", "/opt/local/lib/libSDL2.dylib",
            "SDL2.dll",
        ], Candidates(DesktopSystem.MacOS, "SDL2.dll", Program));
        Assert.Equal(Candidates(DesktopSystem.MacOS, "SDL2.dll", Program).SkipLast(1), Candidates(DesktopSystem.MacOS, "libSDL2.so", Program).SkipLast(1));
    }

    [Fact]
    public void On_macOS_OpenGL_is_Apples_framework()
    {
        Assert.Equal(["/System/Library/Frameworks/OpenGL.framework/OpenGL", "opengl32.dll"], Candidates(DesktopSystem.MacOS, "opengl32.dll", Program));
    }

    [Theory]
    [InlineData("SDL2.dll", "libSDL2-2.0.so.0")]
    [InlineData("opengl32.dll", "libGL.so.1")]
    [InlineData("libX11", "libX11.so.6")]
    [InlineData("libXi", "libXi.so.6")]
    [InlineData("libEGL.dll", "libEGL.so.1")]
    public void On_Linux_names_map_to_the_sonames_runtime_packages_install(string name, string soname)
    {
        Assert.Equal([soname, name], Candidates(DesktopSystem.Linux, name, Program));
    }

    [Fact]
    public void On_Windows_SDL2_dll_beside_the_program_comes_first_and_other_names_are_left_to_Windows()
    {
        Assert.Equal([Path.Combine(Program, "SDL2.dll"), "SDL2.dll"], Candidates(DesktopSystem.Windows, "SDL2.dll", Program));
        Assert.Equal(["opengl32.dll"], Candidates(DesktopSystem.Windows, "opengl32.dll", Program));
    }

    [Fact]
    public void The_display_probe_says_yes_only_where_it_saw_a_display()
    {
        DisplayProbe.Answer answer = DisplayProbe.Probe(out string why);
        Assert.False(string.IsNullOrWhiteSpace(why));
        if (OperatingSystem.IsLinux())
        {
            Assert.NotEqual(DisplayProbe.Answer.Unknown, answer);
            Assert.Equal(answer == DisplayProbe.Answer.Yes, DisplayProbe.CanOpenDisplay(out _));
        }
        else
        {
            Assert.NotEqual(DisplayProbe.Answer.Yes, answer);
        }
    }
}
