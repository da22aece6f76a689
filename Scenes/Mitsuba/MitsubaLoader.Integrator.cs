using System.Xml.Linq;

namespace PathTracing.Scenes.Mitsuba;

public static partial class MitsubaLoader
{
    /// <summary>
    /// The integrators this loader knows, and the kernel each maps to. Mitsuba's <c>volpath</c> is its path
    /// tracer with participating media; this loader takes no media, and without them it renders what <c>path</c> does.
    /// </summary>
    public static IReadOnlyDictionary<string, string> Kernels { get; } = new Dictionary<string, string>
    {
        ["path"] = "pathtracer",
        ["volpath"] = "pathtracer",
        ["direct"] = "method2",
    };

    private sealed partial class Builder
    {
        private string Integrator(XElement element, Scene scene)
        {
            var plugin = new MitsubaPlugin(context, element);
            if (!Kernels.TryGetValue(plugin.Type, out string? kernel)) Unsupported(context, plugin, [.. Kernels.Keys]);
            plugin.CheckChildren();
            int maxDepth = plugin.Integer("max_depth", -1, -1, int.MaxValue);
            // Mitsuba's path length: 1 sees only emitters, 2 adds direct light, -1 is unlimited. The direct integrator has no depth.
            if (plugin.Type != "direct") scene.MaxDepth = maxDepth;
            // Mitsuba's hide_emitters: camera rays pass through the lights, and where they leave the scene they see black
            // (path.cpp: a ray is "valid" only once it has met a surface, and an invalid one returns 0).
            scene.HideEmitters = plugin.Boolean("hide_emitters", false);
            plugin.WarnUnused();
            return kernel!;
        }
    }
}
