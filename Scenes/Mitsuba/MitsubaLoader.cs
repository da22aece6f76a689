using System.Xml.Linq;

namespace PathTracing.Scenes.Mitsuba;

/// <summary>
/// Loads a Mitsuba 3 scene file (scene version 3.x) into a <see cref="Scene"/>: the subset of the format
/// described in <c>Data/mitsuba</c>'s scenes (perspective sensor, hdrfilm, independent sampler, path and
/// direct integrators, diffuse, conductor, dielectric and twosided BSDFs, rectangle, cube, sphere and obj
/// shapes, area and constant emitters, <c>default</c> parameters and <c>ref</c>s). The file, not code,
/// describes the scene, as in Mitsuba.
/// </summary>
/// <remarks>
/// Anything wrong is one <see cref="SceneLoadException"/> naming the file, the line and what was expected.
/// Anything unsupported but harmless (an unknown property, a Mitchell filter) is a warning in
/// <see cref="Scene.Warnings"/>, and loading goes on.
/// </remarks>
public static partial class MitsubaLoader
{
    /// <summary>The largest film side accepted, so a corrupt file cannot ask for an absurd size; whether an accepted size fits this machine's memory the renderer checks before allocating (Renderer/Cli/MemoryCheck.cs).</summary>
    public const int MaxFilmSize = 16384;
    /// <summary>The largest sample count accepted.</summary>
    public const int MaxSampleCount = 1 << 20;
    /// <summary>The largest scene file read, in characters.</summary>
    public const long MaxFileCharacters = 1L << 26;

    public static Scene Load(string path)
    {
        var budget = new MitsubaXml.Budget();
        return new Builder(path, budget).Build(MitsubaXml.Read(path, path, 0, budget));
    }

    /// <summary>Turns one document into a scene; it holds the per-file state.</summary>
    private sealed partial class Builder(string path, MitsubaXml.Budget budget)
    {
        private readonly MitsubaContext context = new(path);

        public Scene Build(XDocument document)
        {
            XElement root = document.Root ?? throw context.Error(document, "the file has no root element");
            if (root.Name.LocalName != "scene") throw context.Error(root, $"the root element is <{MitsubaContext.Shorten(root.Name.LocalName)}>, expected <scene>");
            CheckVersion(root);
            ExpandIncludes(root, 0);
            // Anywhere in the file, as Mitsuba reads them, in document order (a default's value may use an earlier one).
            foreach (XElement e in root.Descendants("default")) context.AddDefault(e);
            foreach (XElement e in root.Descendants())
                if (e.Attribute("id") is not null && MitsubaPlugin.ObjectTags.Contains(e.Name.LocalName) && e.Name.LocalName != "ref")
                    context.AddId(e);

            var scene = new Scene(Path.GetFileNameWithoutExtension(path)) { Source = path, DefaultKernel = PathTracing.Kernels.KernelRegistry.DefaultName };
            bool haveSensor = false;
            XElement? integrator = null;
            // Once, not once per film: many films would make it quadratic.
            var referenced = root.Descendants("ref").Select(r => r.Attribute("id")?.Value).OfType<string>().ToHashSet(StringComparer.Ordinal);
            foreach (XElement element in root.Elements())
            {
                switch (element.Name.LocalName)
                {
                    case "default":
                        break;
                    case "integrator":
                        // Mitsuba refuses a second integrator (it keeps one), where it allows several sensors.
                        if (integrator is not null)
                            throw context.Error(element, $"a second <integrator> (the first is on {context.Where(integrator, element)}); a scene has one");
                        scene.DefaultKernel = Integrator(element, scene);
                        integrator = element;
                        break;
                    case "sensor":
                        if (haveSensor) context.Warn(element, "a second <sensor>; the first one is used");
                        else Sensor(element, scene);
                        haveSensor = true;
                        break;
                    case "bsdf":
                        Material(element);
                        if (element.Attribute("id") is null) context.Warn(element, "a <bsdf> outside any shape and without an id is never used");
                        break;
                    case "shape":
                        Shape(element, scene);
                        break;
                    case "emitter":
                        Environment(element, scene);
                        break;
                    case "ref":
                        context.Resolve(element, null);
                        context.Warn(element, "a <ref> directly inside <scene> adds nothing; ignored");
                        break;
                    case "film" or "sampler" or "rfilter":
                        // One with an id is for the sensor or film that refs it, which reads it there. Mitsuba keeps one that
                        // nothing refs among the scene's children, where nothing reads it.
                        if (!(element.Attribute("id") is XAttribute id && referenced.Contains(id.Value)))
                            context.Warn(element, $"a <{element.Name.LocalName}> directly inside <scene> that nothing <ref>s has no effect (as in Mitsuba); ignored");
                        break;
                    default:
                        throw context.Error(element, $"<{MitsubaContext.Shorten(element.Name.LocalName)}> is not supported inside <scene>; expected integrator, sensor, bsdf, shape, emitter or default");
                }
            }
            if (!haveSensor) context.Warn(root, "no <sensor>: the default camera is used");
            scene.Warnings.AddRange(context.Warnings);
            return scene;
        }

        /// <summary>
        /// Mitsuba's <c>&lt;include filename="..."/&gt;</c> directly in a scene: the included file's own
        /// <c>&lt;scene&gt;</c> children take its place, in order (its path relative to the file that includes it).
        /// Their errors name the included file and its lines.
        /// </summary>
        private void ExpandIncludes(XElement root, int depth)
        {
            foreach (XElement include in root.Elements("include").ToList())
            {
                if (depth >= MitsubaLimits.MaxIncludeDepth) throw context.Error(include, $"includes nest deeper than {MitsubaLimits.MaxIncludeDepth} files: does a file include itself?");
                // The depth alone lets a few files that each include the next several times make millions of reads.
                if (--budget.IncludedFiles < 0) throw context.Error(include, $"more than {MitsubaLimits.MaxIncludedFiles} included files (counting each include of a file again)");
                context.CheckAttributes(include, "filename");
                string name = context.RequireAttribute(include, "filename");
                string file = FindFile(include, name, "included");
                XElement included = MitsubaXml.Read(file, context.FileOf(include), MitsubaContext.Line(include), budget).Root
                    ?? throw context.Error(include, $"included file \"{MitsubaContext.Shorten(name)}\" has no root element");
                MitsubaContext.MarkSource(included, file);
                if (included.Name.LocalName != "scene")
                    throw context.Error(included, $"the root element is <{MitsubaContext.Shorten(included.Name.LocalName)}>, expected <scene> (this loader includes whole scenes only)");
                CheckVersion(included);
                ExpandIncludes(included, depth + 1);
                // Moved, not copied, so that each keeps its line; and marked, as it leaves the included root behind. All at
                // once: removing children one by one walks the list each time, quadratic in a file of many elements.
                List<XElement> children = [.. included.Elements()];
                included.RemoveNodes();
                foreach (XElement child in children) MitsubaContext.MarkSource(child, file);
                include.AddBeforeSelf(children);
                include.Remove();
            }
        }

        /// <summary>
        /// The full path of the file <paramref name="at"/> names, relative to the file <paramref name="at"/> is in (with
        /// <paramref name="orBesideScene"/>, failing that, to the scene file); one error naming the line when the name
        /// is bad or no such file exists.
        /// </summary>
        private string FindFile(XElement at, string name, string what, bool orBesideScene = false)
        {
            string file;
            try
            {
                file = Path.GetFullPath(Path.Combine(context.FolderOf(at), name));
                if (orBesideScene && !File.Exists(file))
                {
                    string besideScene = Path.GetFullPath(Path.Combine(context.FolderOf(at.Document!.Root!), name));
                    if (File.Exists(besideScene)) file = besideScene;
                }
            }
            catch (Exception e) when (e is ArgumentException or NotSupportedException or PathTooLongException)
            {
                throw context.Error(at, $"bad {what} file name \"{MitsubaContext.Shorten(name)}\": {e.Message}");
            }
            if (Directory.Exists(file)) throw context.Error(at, $"{what} file \"{MitsubaContext.Shorten(name)}\" is a folder, not a file ({file})");
            if (!File.Exists(file)) throw context.Error(at, $"{what} file \"{MitsubaContext.Shorten(name)}\" not found (looked for {file})");
            return file;
        }

        private void CheckVersion(XElement root)
        {
            string? version = context.Attribute(root, "version");
            if (version is null)
            {
                context.Warn(root, "<scene> has no version; read as version 3");
                return;
            }
            // Mitsuba 3 reads version 2 files as they are (it rewrites only older ones, whose names differ).
            string major = version.Split('.')[0].Trim();
            if (major != "3" && major != "2") throw context.Error(root, $"scene version \"{MitsubaContext.Shorten(version)}\" is not supported; expected 2.x or 3.x (Mitsuba 2 or 3)");
        }

        private static void Unsupported(MitsubaContext context, MitsubaPlugin plugin, params string[] supported) =>
            throw UnsupportedType(context, plugin, supported);

        private static SceneLoadException UnsupportedType(MitsubaContext context, MitsubaPlugin plugin, params string[] supported) =>
            context.Error(plugin.Element, $"<{plugin.Tag} type=\"{MitsubaContext.Shorten(plugin.Type)}\"> is not supported; expected type {string.Join(", ", supported.Select(s => $"\"{s}\""))}");
    }
}
