using PathTracing.Scenes.BuiltIn;

namespace PathTracing.Scenes;

/// <summary>A scene the library knows by name.</summary>
public sealed record SceneInfo(string Name, string Description, Func<Scene> Create);

/// <summary>
/// The scenes by name, for the command line's and the window's <c>--scene</c>: the built-in C# scenes,
/// and scene files by path.
/// </summary>
public static class SceneLibrary
{
    public const string DefaultName = "lecture";

    public static IReadOnlyList<SceneInfo> BuiltIn { get; } =
    [
        new("lecture", "the lecture's room: diffuse, mirror and glass spheres, one area light (640x360)", Lecture.Create),
        new("cornell", "the Cornell box of cbox-boxes.xml, rebuilt in C# (200x200)", Cornell.Create),
        new("furnace", "white furnace: a sphere of albedo 0.5 under uniform light 1 (64x64)", Furnace.Create),
        new("glossy", "slide 11's glossy reflection: metal spheres from polished to rough in the lecture's room (640x360)", Glossy.Create),
        new("motion", "motion blur: the Cornell box with a flying ball and a sliding box, shutter open from 0 to 1 (200x200)", Motion.Create),
    ];

    /// <summary>The built-in scene of that name, or a scene file at that path.</summary>
    public static Scene Load(string nameOrPath)
    {
        SceneInfo? info = BuiltIn.FirstOrDefault(s => string.Equals(s.Name, nameOrPath, StringComparison.OrdinalIgnoreCase));
        if (info is not null) return info.Create();
        if (File.Exists(nameOrPath))
        {
            if (!nameOrPath.EndsWith(".xml", StringComparison.OrdinalIgnoreCase))
                throw new SceneLoadException(nameOrPath, 0, "not a scene file: expected a Mitsuba 3 scene (.xml)");
            return Mitsuba.MitsubaLoader.Load(nameOrPath);
        }
        throw new SceneLoadException(nameOrPath, 0,
            $"no built-in scene of that name and no such file; built-in scenes: {string.Join(", ", BuiltIn.Select(s => s.Name))}");
    }

    /// <summary>The folder of the scene files and reference images shipped with the program.</summary>
    public static string DataFolder => Path.Combine(AppContext.BaseDirectory, "Data");
}

/// <summary>A scene that cannot be loaded: the file, the line (0 when none applies) and what is wrong.</summary>
public sealed class SceneLoadException(string file, int line, string problem)
    : Exception(line > 0 ? $"{file}:{line}: {problem}" : $"{file}: {problem}")
{
    public string File { get; } = file;
    public int Line { get; } = line;
    public string Problem { get; } = problem;
}
