using System.Numerics;
using System.Xml.Linq;

namespace PathTracing.Scenes.Mitsuba;

public static partial class MitsubaLoader
{
    private sealed partial class Builder
    {
        /// <summary>The environment emitter read so far: a scene has at most one.</summary>
        private XElement? environment;

        /// <summary>The area emitters read so far: one defined outside the shapes is read there, and again by no shape that refs it.</summary>
        private readonly Dictionary<XElement, Material> areaLights = new();

        /// <summary>Each area emitter's shape, the one it is attached to.</summary>
        private readonly Dictionary<XElement, XElement> emitterShapes = new();

        private Material AreaLight(XElement element, string shapeName)
        {
            if (areaLights.TryGetValue(element, out Material? known)) return known;
            var plugin = new MitsubaPlugin(context, element);
            if (plugin.Type != "area") Unsupported(context, plugin, "area");
            plugin.CheckChildren();
            if (plugin.Has("to_world"))
                throw context.Error(plugin.At("to_world"), "an area emitter is placed by its shape; a to_world of its own is not allowed (as in Mitsuba)");
            // Mitsuba's area light emits radiance 1 unless told, from the front only.
            Material light = PathTracing.Material.Light(plugin.Color("radiance", Vector3.One, emitter: true), plugin.Id ?? $"light ({shapeName})");
            plugin.WarnUnused();
            Validate(light, element);
            areaLights[element] = light;
            return light;
        }

        /// <summary>
        /// A <c>constant</c> emitter: radiance from every direction that leaves the scene (one a scene; Mitsuba refuses a second). An
        /// <c>area</c> emitter here is only defined, for the shapes that <c>ref</c> it.
        /// </summary>
        private void Environment(XElement element, Scene scene)
        {
            var plugin = new MitsubaPlugin(context, element);
            if (plugin.Type == "area")
            {
                // One with an id is for the shapes that <ref> it (which read it there), as in Mitsuba; one without is
                // attached to nothing, and Mitsuba, whose scene keeps only emitters that are not on surfaces, drops it.
                if (plugin.Id is null) context.Warn(element, "an area emitter outside any shape, and without an id that a shape could <ref>, emits nothing; ignored");
                // Read here too, so that a bad one is an error even where no shape refs it.
                else AreaLight(element, plugin.Id);
                return;
            }
            if (plugin.Type != "constant") Unsupported(context, plugin, "constant");
            plugin.CheckChildren();
            Vector3 radiance = plugin.Color("radiance", Vector3.One, emitter: true);
            if (!(radiance.X >= 0 && radiance.Y >= 0 && radiance.Z >= 0)) throw context.Error(element, $"radiance {radiance} must not be negative");
            // Mitsuba takes one environment emitter and refuses a second.
            if (environment is not null)
                throw context.Error(element, $"a second environment emitter (the first is on {context.Where(environment, element)}); a scene has one");
            environment = element;
            scene.Environment = radiance;
            plugin.WarnUnused();
        }
    }
}
