using System.Reflection;
using System.Runtime.CompilerServices;

namespace PathTracing.Tests.Windows;

/// <summary>
/// Every method of OpenTK 2.0's Windows and macOS back ends compiles here, on Linux: the JIT resolves each
/// type a method uses, so an assembly .NET 10 lacks (System.Drawing.Common, for the Win32 window's icon) fails
/// here even where Wine is not installed to run the Windows build.
/// </summary>
[Trait("Category", "Window")]
public sealed class OpenTKPreparationTests
{
    [Theory]
    [InlineData("OpenTK.Platform.Windows")]
    [InlineData("OpenTK.Platform.MacOS")]
    [InlineData("OpenTK.Platform.SDL2")]
    public void Every_method_of_a_back_end_compiles(string ns)
    {
        Assembly openTK = typeof(OpenTK.GameWindow).Assembly;
        Type[] types = openTK.GetTypes().Where(t => t.Namespace == ns && !t.ContainsGenericParameters).ToArray();
        Assert.NotEmpty(types);
        var failures = new List<string>();
        int prepared = 0, skipped = 0;
        foreach (Type type in types)
        {
            const BindingFlags all = BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.Instance | BindingFlags.Static | BindingFlags.DeclaredOnly;
            foreach (MethodBase method in type.GetMethods(all).Cast<MethodBase>().Concat(type.GetConstructors(all)))
            {
                if (method.IsAbstract || method.ContainsGenericParameters || (method.MethodImplementationFlags & MethodImplAttributes.InternalCall) != 0) continue;
                if ((method.Attributes & MethodAttributes.PinvokeImpl) != 0) continue;
                try
                {
                    RuntimeHelpers.PrepareMethod(method.MethodHandle);
                    prepared++;
                }
                catch (PlatformNotSupportedException)
                {
                    // A method .NET will not compile ahead of its call on this system (vararg calls); not a missing assembly.
                    skipped++;
                }
                catch (Exception e) when (e is FileNotFoundException or TypeLoadException or MissingMethodException or BadImageFormatException)
                {
                    failures.Add($"{type.FullName}.{method.Name}: {e.GetType().Name}: {e.Message}");
                }
            }
        }
        Assert.True(failures.Count == 0, $"{failures.Count} of {prepared + failures.Count} methods do not compile:\n{string.Join('\n', failures.Take(20))}");
        Assert.True(prepared > 2 * skipped, $"{prepared} methods compiled and {skipped} could not be tried");
        TestContext.Current.TestOutputHelper?.WriteLine($"{ns}: {prepared} methods compiled, {skipped} not tried (vararg)");
    }
}
