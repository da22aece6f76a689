using PathTracing.Imaging;
using PathTracing.Scenes;

namespace PathTracing.Tests;

/// <summary>The scene files and Mitsuba reference images shipped in Scenes/Data.</summary>
internal static class TestData
{
    public static string Mitsuba(string file) => Path.Combine(SceneLibrary.DataFolder, "mitsuba", file);

    public static Image Reference(string file) => Pfm.Read(Mitsuba(file));
}
