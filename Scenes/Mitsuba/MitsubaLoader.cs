using System.Numerics;
using System.Xml;
using System.Xml.Linq;
using PathTracing.Scenes.Wavefront;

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
public static class MitsubaLoader
{
    /// <summary>The largest film side accepted, so a corrupt file cannot ask for an absurd size; whether an accepted size fits this machine's memory the renderer checks before allocating (Renderer/Cli/MemoryCheck.cs).</summary>
    public const int MaxFilmSize = 16384;
    /// <summary>The largest sample count accepted.</summary>
    public const int MaxSampleCount = 1 << 20;
    /// <summary>The largest scene file read, in characters.</summary>
    public const long MaxFileCharacters = 1L << 26;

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

    public static Scene Load(string path)
    {
        var budget = new MitsubaXml.Budget();
        return new Builder(path, budget).Build(MitsubaXml.Read(path, path, 0, budget));
    }

    /// <summary>Turns one document into a scene; it holds the per-file state.</summary>
    private sealed class Builder(string path, MitsubaXml.Budget budget)
    {
        private readonly MitsubaContext context = new(path);
        private readonly Dictionary<XElement, Material> materials = new();
        private readonly HashSet<XElement> building = new();
        private readonly Dictionary<(string, bool, Matrix4x4), Mesh> meshes = new();
        /// <summary>The environment emitter read so far: a scene has at most one.</summary>
        private XElement? environment;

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

        /// <summary>The <c>perspective</c> sensor with its <c>film</c> and <c>sampler</c>: the camera, the image size and the sample count.</summary>
        private void Sensor(XElement element, Scene scene)
        {
            var plugin = new MitsubaPlugin(context, element);
            if (plugin.Type != "perspective") Unsupported(context, plugin, "perspective");
            plugin.CheckChildren("film", "sampler");
            // An off-centre principal point shifts the image: refused, not warned about.
            foreach (string offset in (string[])["principal_point_offset_x", "principal_point_offset_y"])
                if (plugin.Float(offset, 0) != 0)
                    throw context.Error(plugin.At(offset), $"{offset} is not supported; the image is centred on the view direction");
            if (plugin.Has("fov") && plugin.Has("focal_length"))
                throw context.Error(plugin.At("focal_length"), "give either a field of view ('fov') or a focal length ('focal_length'), not both");
            // Mitsuba reads fov_axis only with a fov (a focal length always sets the diagonal), and refuses it otherwise.
            if (plugin.Has("fov_axis") && !plugin.Has("fov"))
                throw context.Error(plugin.At("fov_axis"), "fov_axis needs a fov; without one the focal length (50mm unless given) sets the diagonal angle");
            float fov;
            string axisName;
            if (plugin.Has("fov"))
            {
                fov = plugin.Float("fov", 90);
                axisName = (plugin.String("fov_axis") ?? "x").ToLowerInvariant(); // Mitsuba ignores its case
            }
            else
            {
                // Mitsuba's focal length (50 mm when neither is given) is that of a lens on 35 mm film (36 x 24 mm):
                // it sets the angle across the film's diagonal.
                double focalLength = plugin.Millimetres("focal_length", 50);
                fov = (float)(2 * Math.Atan(Math.Sqrt(36 * 36 + 24 * 24) / (2 * focalLength)) * 180 / Math.PI);
                axisName = "diagonal";
            }
            if (!(fov > 0 && fov < 180)) throw context.Error(element, $"fov {fov} must be between 0 and 180 degrees");
            FovAxis axis = axisName switch
            {
                "x" => FovAxis.X,
                "y" => FovAxis.Y,
                "diagonal" => FovAxis.Diagonal,
                "smaller" => FovAxis.Smaller,
                "larger" => FovAxis.Larger,
                _ => throw context.Error(element, $"fov_axis \"{MitsubaContext.Shorten(axisName)}\" is not one of x, y, diagonal, smaller, larger"),
            };
            Matrix4x4 toWorld = plugin.Transform("to_world");
            // Mitsuba refuses a camera to_world that scales or shears (perspective.cpp, by transform.h's has_scale: its
            // rotation part times its transpose must be the identity to 1e-3); a mirror is allowed.
            if (!MitsubaTransform.IsRotationTimes(toWorld, 1, 1e-3f))
                throw context.Error(plugin.At("to_world"), "a sensor's to_world may only rotate, mirror and move the camera, not scale or shear it (as in Mitsuba)");
            Vector3 position = Vector3.Transform(Vector3.Zero, toWorld);
            Vector3 forward = Vector3.TransformNormal(Vector3.UnitZ, toWorld);
            Vector3 up = Vector3.TransformNormal(Vector3.UnitY, toWorld);
            Vector3 left = Vector3.TransformNormal(Vector3.UnitX, toWorld);
            // A to_world that turns the camera's frame left-handed mirrors Mitsuba's image left to right.
            bool mirrored = Vector3.Dot(left, Vector3.Cross(up, forward)) < 0;
            // Mitsuba's film, when none is given, is an hdrfilm with its default (Gaussian) filter.
            PixelFilter filter = PixelFilter.Gaussian();
            // Mitsuba's sensor without a film has its default one: 768 x 576 (which also sets the aspect the fov
            // is measured with); without a sampler, 4 samples per pixel.
            (scene.DefaultWidth, scene.DefaultHeight, scene.DefaultSamplesPerPixel) = (768, 576, 4);
            if (plugin.SingleChildOf("film") is XElement film) filter = Film(film, scene);
            // Mitsuba's clipping planes, along the view direction: nothing nearer than 0.01 or farther than 10,000 is seen.
            float near = plugin.Float("near_clip", 1e-2f), far = plugin.Float("far_clip", 1e4f);
            if (!(near > 0) || !float.IsFinite(near)) throw context.Error(plugin.At("near_clip"), $"near_clip {near} must be a positive distance");
            if (!(far > near)) throw context.Error(plugin.At(plugin.Has("far_clip") ? "far_clip" : "near_clip"), $"near_clip {near} must be less than far_clip {far}");
            try
            {
                scene.Camera = new Camera(position, position + forward, up, fov, axis) { Filter = filter, Mirrored = mirrored, NearClip = near, FarClip = far };
            }
            catch (ArgumentException e)
            {
                throw context.Error(element, $"bad sensor: {e.Message}");
            }
            if (plugin.SingleChildOf("sampler") is XElement sampler) Sampler(sampler, scene);
            plugin.WarnUnused();
        }

        /// <summary>The film's size and its pixel filter (Mitsuba's default, a Gaussian of standard deviation 0.5, when it names none).</summary>
        private PixelFilter Film(XElement element, Scene scene)
        {
            var plugin = new MitsubaPlugin(context, element);
            if (plugin.Type != "hdrfilm") Unsupported(context, plugin, "hdrfilm");
            plugin.CheckChildren("rfilter");
            // Mitsuba's defaults: 768 x 576.
            scene.DefaultWidth = plugin.Integer("width", 768, 1, MaxFilmSize);
            scene.DefaultHeight = plugin.Integer("height", 576, 1, MaxFilmSize);
            // A crop window renders part of the image: refused, not warned about (unless it is the whole film).
            (string Name, int Whole)[] crops = [("crop_offset_x", 0), ("crop_offset_y", 0), ("crop_width", scene.DefaultWidth), ("crop_height", scene.DefaultHeight)];
            foreach ((string crop, int whole) in crops)
                if (plugin.Has(crop) && plugin.Integer(crop, whole, 0, MaxFilmSize) != whole)
                    throw context.Error(plugin.At(crop), $"{crop} is not supported; the whole film is rendered");
            // How Mitsuba would store the image: checked as Mitsuba checks them (hdrfilm.cpp); the renderer writes RGB, as
            // PNG or PFM by the output's name. A luminance or XYZ film is an RGB one here, which gets a warning.
            FilmFormat(plugin, "file_format", "openexr", ["openexr", "exr", "rgbe", "pfm"]);
            FilmFormat(plugin, "component_format", "float16", ["float16", "float32", "uint32"]);
            string pixels = FilmFormat(plugin, "pixel_format", "rgb", ["rgb", "rgba", "luminance", "luminance_alpha", "xyz", "xyza"]);
            if (pixels != "rgb") context.Warn(plugin.At("pixel_format"), $"pixel_format \"{pixels}\" is not supported; the image is RGB");
            // Samples outside the film, for its edge pixels' filters (Mitsuba's default: none).
            bool border = plugin.Boolean("sample_border", false);
            PixelFilter pixelFilter = PixelFilter.Gaussian(sampleBorder: border);
            if (plugin.SingleChildOf("rfilter") is XElement filter)
            {
                var rfilter = new MitsubaPlugin(context, filter);
                rfilter.CheckChildren();
                try
                {
                    pixelFilter = rfilter.Type switch
                    {
                        "box" => PixelFilter.Box,
                        // Mitsuba takes any filter half a pixel wide for the box, and its film then does without one
                        // (rfilter.cpp's is_box_filter; imageblock.cpp): a Gaussian's radius is 4 standard deviations.
                        "gaussian" => rfilter.Float("stddev", 0.5f) is float stddev && 4 * stddev == 0.5f ? PixelFilter.Box : PixelFilter.Gaussian(stddev, border),
                        "tent" => rfilter.Float("radius", 1f) is float radius && radius == 0.5f ? PixelFilter.Box : PixelFilter.Tent(radius, border),
                        "mitchell" or "catmullrom" or "lanczos" => NearestFilter(filter, rfilter.Type, border),
                        _ => throw UnsupportedType(context, rfilter, "box", "gaussian", "tent", "mitchell", "catmullrom", "lanczos"),
                    };
                }
                catch (ArgumentException e)
                {
                    throw context.Error(filter, $"bad rfilter: {e.Message}");
                }
                rfilter.WarnUnused();
            }
            plugin.WarnUnused();
            return pixelFilter;
        }

        /// <summary>One of a film's storage formats, in lower case as Mitsuba compares it; a value Mitsuba does not know is an error.</summary>
        private string FilmFormat(MitsubaPlugin plugin, string name, string fallback, string[] known)
        {
            string value = (plugin.String(name) ?? fallback).ToLowerInvariant();
            if (!known.Contains(value))
                throw context.Error(plugin.At(name), $"{name} \"{MitsubaContext.Shorten(value)}\" is not one of {string.Join(", ", known)}");
            return value;
        }

        /// <summary>
        /// For a filter with negative lobes (Mitchell, Catmull-Rom, Lanczos), which cannot be sampled as a density:
        /// a warning, and the nearest that can, a Gaussian of standard deviation 0.5.
        /// </summary>
        private PixelFilter NearestFilter(XElement filter, string type, bool sampleBorder)
        {
            context.Warn(filter, $"rfilter \"{MitsubaContext.Shorten(type)}\" is not supported; pixels are filtered by a Gaussian (stddev 0.5), the nearest supported");
            return PixelFilter.Gaussian(sampleBorder: sampleBorder);
        }

        private void Sampler(XElement element, Scene scene)
        {
            var plugin = new MitsubaPlugin(context, element);
            plugin.CheckChildren();
            int count = plugin.Integer("sample_count", 4, 1, MaxSampleCount);
            // Mitsuba's other samplers stratify, and round the count up to fill their grids (each set_sample_count).
            int rounded = plugin.Type switch
            {
                "independent" => count,
                "stratified" => Square(SmallestWithSquareAtLeast(count, 1, r => r + 1)),
                "multijitter" => Multijittered(count),
                "orthogonal" => Square(SmallestWithSquareAtLeast(count, 2, NextPrime)),
                "ldsampler" => Square(SmallestWithSquareAtLeast(count, 2, r => 2 * r)),
                _ => throw UnsupportedType(context, plugin, "independent", "stratified", "multijitter", "orthogonal", "ldsampler"),
            };
            if (plugin.Type != "independent")
                context.Warn(element, $"sampler \"{plugin.Type}\" is not supported; samples are independent" +
                    (rounded != count ? $", {rounded} a pixel (its sample_count {count} rounded up as Mitsuba rounds it)" : ""));
            if (rounded > MaxSampleCount) throw context.Error(plugin.At("sample_count"), $"sample_count {count} rounds up to {rounded}, more than {MaxSampleCount}");
            scene.DefaultSamplesPerPixel = rounded;
            plugin.WarnUnused();
        }

        private static int Square(int n) => n * n;

        /// <summary>
        /// A stratifying sampler's grid side, as Mitsuba's set_sample_count loops find it: from <paramref name="start"/>, the
        /// first side in the sequence <paramref name="next"/> makes (stratified: every number; orthogonal: the primes; ldsampler:
        /// the powers of two) whose square holds <paramref name="count"/>.
        /// </summary>
        private static int SmallestWithSquareAtLeast(int count, int start, Func<int, int> next)
        {
            int side = start;
            while (side * side < count) side = next(side);
            return side;
        }

        private static int NextPrime(int n)
        {
            do n++;
            while (!IsPrime(n));
            return n;
        }

        private static bool IsPrime(int n)
        {
            for (int d = 2; d * d <= n; d++)
                if (n % d == 0) return false;
            return true;
        }

        /// <summary>Mitsuba's multijitter grid: rows the square root of <paramref name="count"/> rounded down, and as many columns as fill it.</summary>
        private static int Multijittered(int count)
        {
            int rows = (int)MathF.Sqrt(count);
            return rows * ((count + rows - 1) / rows);
        }

        /// <summary>A BSDF as a framework material, made once per element however many shapes refer to it.</summary>
        private Material Material(XElement element)
        {
            if (materials.TryGetValue(element, out Material? known)) return known;
            if (building.Contains(element)) throw context.Error(element, "this <bsdf> contains itself (through a ref)");
            // The bsdfs being built are the recursion's depth: a chain of refs, each a twosided around the next, would overflow the stack.
            if (building.Count >= MitsubaLimits.MaxBsdfDepth)
                throw context.Error(element, $"bsdfs nest deeper than {MitsubaLimits.MaxBsdfDepth}, inside one another or through refs");
            building.Add(element);
            var plugin = new MitsubaPlugin(context, element);
            string name = plugin.DisplayName;
            Material material;
            switch (plugin.Type)
            {
                case "diffuse":
                    plugin.CheckChildren();
                    // Mitsuba's diffuse is one-sided: its back reflects nothing. Default reflectance 0.5.
                    material = new Material { albedo = plugin.Color("reflectance", new Vector3(0.5f)), TwoSided = false, Name = name };
                    break;
                case "conductor":
                    plugin.CheckChildren();
                    string preset = plugin.String("material") ?? "none";
                    if (preset != "none")
                        throw context.Error(element, $"conductor material \"{MitsubaContext.Shorten(preset)}\" is not supported; only \"none\" (a perfect mirror tinted by specular_reflectance)");
                    // A complex index of refraction makes a Fresnel conductor, not the perfect mirror drawn here: refused, not warned about.
                    foreach (string part in (string[])["eta", "k"])
                        if (plugin.Has(part))
                            throw context.Error(plugin.At(part), $"a conductor's {part} is not supported (a Fresnel conductor); material \"none\" with specular_reflectance gives a tinted mirror");
                    material = new Material { albedo = plugin.Color("specular_reflectance", Vector3.One), Reflectivity = 1, TwoSided = false, Name = name };
                    break;
                case "dielectric":
                    plugin.CheckChildren();
                    // Mitsuba's defaults: BK7 glass inside, air outside.
                    float inside = Ior(plugin, "int_ior", 1.5046f), outside = Ior(plugin, "ext_ior", 1.000277f);
                    // The glass's one tint weights reflection and refraction alike: Mitsuba's two tints when they agree.
                    Vector3 reflected = plugin.Color("specular_reflectance", Vector3.One), transmitted = plugin.Color("specular_transmittance", Vector3.One);
                    if (reflected != transmitted)
                        throw context.Error(plugin.At(plugin.Has("specular_transmittance") ? "specular_transmittance" : "specular_reflectance"),
                            "a dielectric whose specular_reflectance and specular_transmittance differ is not supported; give them the same colour");
                    material = PathTracing.Material.Glass(inside / outside, name, tint: reflected);
                    break;
                case "twosided":
                    plugin.CheckChildren("bsdf");
                    var nested = plugin.ChildrenOf("bsdf");
                    if (nested.Count is not (1 or 2))
                        throw context.Error(element, $"twosided needs one nested <bsdf> (both sides) or two (front, back), found {nested.Count}");
                    material = Material(nested[0].Target).With(twoSided: true, name: name);
                    // Mitsuba's twosided refuses a BSDF that transmits light, unless allow_transmission, with which both sides
                    // of the glass would be its outside: not how glass is drawn here, so refused as well.
                    bool allowTransmission = plugin.Boolean("allow_transmission", false);
                    for (int side = 0; side < nested.Count; side++)
                        if (Material(nested[side].Target).Refractivity > 0)
                            throw context.Error(nested[side].At, allowTransmission
                                ? "a dielectric in a twosided with allow_transmission is not supported (both sides of the glass would be its outside)"
                                : "a twosided cannot wrap a dielectric (Mitsuba: only materials without a transmission component can be nested)");
                    if (nested.Count == 2)
                    {
                        // As Mitsuba's twosided: the second is the back, which meets a ray there as if it were its front.
                        Material back = Material(nested[1].Target);
                        if (back.Back is not null) throw context.Error(nested[1].Target, "the back of a twosided cannot be a twosided with two sides itself");
                        material = material.With(back: back.With(twoSided: true));
                    }
                    break;
                default:
                    throw UnsupportedType(context, plugin, "diffuse", "conductor", "dielectric", "twosided");
            }
            plugin.WarnUnused();
            Validate(material, element);
            building.Remove(element);
            materials[element] = material;
            return material;
        }

        /// <summary>An index of refraction: a number, or one of the names Mitsuba knows for common media.</summary>
        private float Ior(MitsubaPlugin plugin, string name, float fallback)
        {
            if (!plugin.Has(name)) return fallback;
            if (plugin.Element.Elements().First(e => context.Attribute(e, "name") == name).Name.LocalName != "string")
            {
                float value = plugin.Float(name, fallback);
                if (!(value > 0)) throw context.Error(plugin.Element, $"{name} {value} must be positive");
                return value;
            }
            string medium = plugin.String(name)!;
            // Mitsuba's table of media (its ior.h), whose names it compares in lower case.
            return medium.ToLowerInvariant() switch
            {
                "vacuum" => 1.0f,
                "helium" => 1.000036f,
                "hydrogen" => 1.000132f,
                "air" => 1.000277f,
                "carbon dioxide" => 1.00045f,
                "water" => 1.3330f,
                "acetone" => 1.36f,
                "ethanol" => 1.361f,
                "carbon tetrachloride" => 1.461f,
                "glycerol" => 1.4729f,
                "benzene" => 1.501f,
                "silicone oil" => 1.52045f,
                "bromine" => 1.661f,
                "water ice" => 1.31f,
                "fused quartz" => 1.458f,
                "pyrex" => 1.470f,
                "acrylic glass" => 1.49f,
                "polypropylene" => 1.49f,
                "bk7" => 1.5046f,
                "sodium chloride" => 1.544f,
                "amber" => 1.55f,
                "pet" => 1.5750f,
                "diamond" => 2.419f,
                _ => throw context.Error(plugin.Element, $"{name} \"{MitsubaContext.Shorten(medium)}\" is not a known medium; give a number"),
            };
        }

        private void Validate(Material material, XElement at)
        {
            try
            {
                material.Validate();
            }
            catch (ArgumentException e)
            {
                throw context.Error(at, e.Message);
            }
        }

        /// <summary>A shape, with its BSDF or its area emitter as the material.</summary>
        private void Shape(XElement element, Scene scene)
        {
            var plugin = new MitsubaPlugin(context, element);
            plugin.CheckChildren("bsdf", "emitter");
            Shape? made = plugin.Type switch
            {
                "rectangle" => Rectangle(plugin),
                "cube" => Cube(plugin),
                "sphere" => Sphere(plugin),
                "obj" => ObjMesh(plugin),
                "disk" => Disk(plugin),
                _ => null,
            };
            Shape shape = made ?? throw UnsupportedType(context, plugin, "rectangle", "cube", "sphere", "obj", "disk");
            try
            {
                shape.Validate();
            }
            catch (ArgumentException e)
            {
                throw context.Error(element, $"bad {plugin.Type}: {e.Message}");
            }

            var bsdfs = plugin.ChildrenOf("bsdf");
            var emitters = plugin.ChildrenOf("emitter");
            if (bsdfs.Count > 1) throw context.Error(bsdfs[1].At, "a shape takes one <bsdf>");
            if (emitters.Count > 1) throw context.Error(emitters[1].At, "a shape takes one <emitter>");
            Material? bsdf = bsdfs.Count == 1 ? Material(bsdfs[0].Target) : null;
            Material material;
            if (emitters.Count == 1)
            {
                // Mitsuba attaches an emitter to one shape and refuses a second ("An endpoint can be only be attached to a single shape").
                if (emitterShapes.TryGetValue(emitters[0].Target, out XElement? first))
                    throw context.Error(emitters[0].At, $"this area emitter is already the emitter of the shape on {context.Where(first, emitters[0].At)}; an emitter belongs to one shape (as in Mitsuba): give each shape its own");
                emitterShapes[emitters[0].Target] = element;
                material = AreaLight(emitters[0].Target, plugin.DisplayName);
                // A light with a bsdf reflects as that bsdf does, as in Mitsuba (without one it reflects nothing).
                if (bsdf is not null) material = bsdf.With(emittance: material.emittance, name: material.Name);
            }
            else
            {
                // Mitsuba gives a shape without a BSDF a diffuse one of reflectance 0.5.
                material = bsdf ?? new Material { albedo = new Vector3(0.5f), TwoSided = false, Name = "default diffuse" };
            }
            plugin.WarnUnused();
            try
            {
                scene.Add(shape, material, plugin.Id ?? $"{plugin.Type} (line {MitsubaContext.Line(element)})");
            }
            catch (ArgumentException e)
            {
                throw context.Error(element, e.Message);
            }
        }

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

        private static bool FlipNormals(MitsubaPlugin plugin) => plugin.Boolean("flip_normals", false);

        private Shape Rectangle(MitsubaPlugin plugin)
        {
            Matrix4x4 toWorld = plugin.Transform("to_world");
            // Flipping z first turns the normal around; FromTransform keeps the transformed +z as the front.
            if (FlipNormals(plugin)) toWorld = Transforms.Scale(1, 1, -1) * toWorld;
            return PathTracing.Rectangle.FromTransform(toWorld);
        }

        private Shape Cube(MitsubaPlugin plugin)
        {
            return new Box(plugin.Transform("to_world"), inward: FlipNormals(plugin));
        }

        /// <summary>
        /// A sphere of <c>center</c> and <c>radius</c>, moved by <c>to_world</c>. One that does more than rotate, scale uniformly
        /// and translate (a non-uniform scale, a shear, or a rotation about an axis that is not of unit length, which
        /// Mitsuba does not normalise) gets a warning, and the sphere Mitsuba 3.9.1 then makes: centred where to_world
        /// puts the centre, of the radius to_world gives the x axis (its sphere.cpp: the norm of to_world * (radius, 0, 0)).
        /// </summary>
        private Shape Sphere(MitsubaPlugin plugin)
        {
            Vector3 center = plugin.Point("center", Vector3.Zero);
            float radius = plugin.Float("radius", 1);
            if (!(radius != 0) || !float.IsFinite(radius)) throw context.Error(plugin.Element, $"radius {radius} must be a non-zero number");
            // A negative radius mirrors the sphere (Mitsuba scales it by the radius): inside out, like a mirroring to_world.
            bool mirrored = radius < 0;
            radius = MathF.Abs(radius);
            Matrix4x4 m = plugin.Transform("to_world");
            // Mitsuba's radius is the length to_world gives the x axis.
            float scale = new Vector3(m.M11, m.M12, m.M13).Length();
            if (!(scale > 0))
                throw context.Error(plugin.Element, "a sphere's to_world shrinks its x axis to nothing (degenerate sphere)");
            // The renderer squares the radius, and a distant centre makes its hit distances overflow.
            Vector3 placed = Vector3.Transform(center, m);
            if (!(radius * scale <= MitsubaLimits.MaxMagnitude) || !MitsubaLimits.WithinMagnitude(placed))
                throw context.Error(plugin.Element, $"a sphere of radius {radius * scale:G3} at {placed} (after to_world) is larger or farther than {MitsubaLimits.MaxMagnitude:G3}: its hit distances would overflow a float");
            if (!MitsubaTransform.IsRotationTimes(m, scale, 1e-4f))
                context.Warn(plugin.Element, $"a sphere's to_world should only scale uniformly, rotate and translate; as Mitsuba does, the sphere keeps the radius along its x axis ({radius * scale:G5})");
            // As in Mitsuba, a mirroring to_world turns the sphere inside out, and flip_normals turns it back.
            return new PathTracing.Sphere(placed, radius * scale, inward: FlipNormals(plugin) ^ (m.GetDeterminant() < 0) ^ mirrored);
        }

        /// <summary>Triangles of the fan a disk becomes.</summary>
        private const int DiskSegments = 256;

        /// <summary>
        /// Mitsuba's disk, the unit disk of the xy-plane facing +z moved by <c>to_world</c>, as a fan of
        /// <see cref="DiskSegments"/> flat triangles. Their corners lie a little outside the circle, so that the fan's
        /// area, and a disk light's power, is the disk's exactly; its outline is off the circle by less than 1e-4 of the
        /// radius. As a light it is one light, its triangles picked by their area (<see cref="Scene.RandomPointOnLight"/>).
        /// </summary>
        private Shape Disk(MitsubaPlugin plugin)
        {
            Matrix4x4 toWorld = plugin.Transform("to_world");
            // Only the disk's own plane matters (a flattened z, as a rectangle allows, leaves the disk a disk).
            float spread = Vector3.Cross(Vector3.TransformNormal(Vector3.UnitX, toWorld), Vector3.TransformNormal(Vector3.UnitY, toWorld)).Length();
            if (!(spread > 0) || !float.IsFinite(spread))
                throw context.Error(plugin.Element, "a disk's to_world flattens it to a line or a point (degenerate disk)");
            double step = 2 * Math.PI / DiskSegments;
            double ring = Math.Sqrt(Math.PI / (DiskSegments / 2.0 * Math.Sin(step)));
            var positions = new Vector3[DiskSegments + 1];
            var indices = new int[3 * DiskSegments];
            for (int k = 0; k < DiskSegments; k++)
            {
                positions[k + 1] = new Vector3((float)(ring * Math.Cos(k * step)), (float)(ring * Math.Sin(k * step)), 0);
                (indices[3 * k], indices[3 * k + 1], indices[3 * k + 2]) = (0, k + 1, (k + 1) % DiskSegments + 1);
            }
            Mesh disk = new Mesh(positions, indices, null, faceNormals: true, plugin.Id ?? "disk").Transformed(toWorld);
            return FlipNormals(plugin) ? disk.Flipped() : disk;
        }

        private Shape ObjMesh(MitsubaPlugin plugin)
        {
            string filename = plugin.String("filename") ?? throw context.Error(plugin.Element, "an obj shape needs <string name=\"filename\">");
            bool faceNormals = plugin.Boolean("face_normals", false);
            plugin.Boolean("flip_tex_coords", true); // Texture coordinates are not used, so their orientation does not matter.
            Matrix4x4 toWorld = plugin.Transform("to_world");
            float determinant = toWorld.GetDeterminant();
            // Normals move by the inverse transpose, which a flattening transform does not have.
            if (!(MathF.Abs(determinant) > 0) || !float.IsFinite(determinant))
                throw context.Error(plugin.Element, "an obj's to_world must be invertible (it flattens the mesh)");
            // For an included file, failing its own folder, beside the scene (where Mitsuba looks).
            string file = FindFile(plugin.Element, filename, "OBJ", orBesideScene: true);
            // Placed as it is read, as Mitsuba does (see ObjLoader.Load): the same file under another to_world is read again.
            if (!meshes.TryGetValue((file, faceNormals, toWorld), out Mesh? placed))
            {
                placed = ObjLoader.Load(file, faceNormals, toWorld, context.Warnings);
                meshes[(file, faceNormals, toWorld)] = placed;
            }
            return FlipNormals(plugin) ? placed.Flipped() : placed;
        }
    }
}
