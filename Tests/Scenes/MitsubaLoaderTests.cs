using System.Numerics;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Scenes;
using PathTracing.Scenes.Mitsuba;
using PathTracing.Tests.Rendering;
using Xunit;
using static PathTracing.Scenes.Transforms;

namespace PathTracing.Tests.Scenes;

/// <summary>Each element of the Mitsuba subset, and each way a file can be wrong: one error naming the file and the line.</summary>
public sealed class MitsubaLoaderTests : IDisposable
{
    private readonly SceneFiles.TempFolder folder = new();

    public void Dispose() => folder.Dispose();

    private const string Camera = """
        <sensor type="perspective"><float name="fov" value="40"/>
          <transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
          <film type="hdrfilm"><integer name="width" value="32"/><integer name="height" value="24"/></film>
        </sensor>
        """;

    private string Write(string body, string name = "scene.xml") => folder.Write(name, $"<scene version=\"3.0.0\">\n{body}\n</scene>\n");

    private Scene Load(string body) => SceneLibrary.Load(Write(body));

    /// <summary>Loading fails with one SceneLoadException naming the file, <paramref name="line"/> (of the whole file: the body starts on line 2) and <paramref name="problem"/>.</summary>
    private SceneLoadException Fails(string body, int line, string problem)
    {
        string file = Write(body);
        var e = Assert.Throws<SceneLoadException>(() => SceneLibrary.Load(file));
        Assert.Equal(file, e.File);
        Assert.Equal(line, e.Line);
        Assert.Contains(problem, e.Message);
        Assert.StartsWith($"{file}:{line}: ", e.Message);
        return e;
    }

    private static SceneObject Only(Scene scene) => Assert.Single(scene.Objects);

    private static void Near(Vector3 expected, Vector3 actual, float tolerance = 1e-5f) =>
        Assert.True(Vector3.Distance(expected, actual) <= tolerance, $"expected {expected}, got {actual}");

    [Fact]
    public void Integrators_map_to_the_kernels_that_estimate_the_same_thing()
    {
        Assert.Equal("pathtracer", Load("""<integrator type="path"><integer name="max_depth" value="-1"/></integrator>""").DefaultKernel);
        Assert.Equal("method2", Load("""<integrator type="direct"/>""").DefaultKernel);
        Assert.Equal(-1, Load("""<integrator type="path"/>""").MaxDepth);
        Scene limited = Load("""<integrator type="path"><integer name="max_depth" value="5"/></integrator>""");
        Assert.Equal(5, limited.MaxDepth);
        Assert.DoesNotContain(limited.Warnings, w => w.Contains("max_depth"));
        // volpath without media (this loader takes none) is the path tracer, depth limit and all.
        // max_depth 0 allows no path: black even where a light fills the view, in both path tracers (as in Mitsuba).
        Scene none = Load("""
            <integrator type="path"><integer name="max_depth" value="0"/></integrator>
            <shape type="rectangle"><transform name="to_world"><scale value="50"/></transform><emitter type="area"/></shape>
            """);
        foreach (string kernel in new[] { "pathtracer", "pathtracer.iterative", "pathtracer.nee" })
            Assert.Equal(Vector3.Zero, FrameRenderer.Render(KernelRegistry.Create(kernel, none), none.Camera, 4, 4, 2).Average(2, 2));
        Scene volpath = Load("""<integrator type="volpath"><integer name="max_depth" value="7"/></integrator>""");
        Assert.Equal(("pathtracer", 7), (volpath.DefaultKernel, volpath.MaxDepth));
        Assert.DoesNotContain(Load("""<integrator type="path"><boolean name="hide_emitters" value="false"/></integrator>""").Warnings, w => w.Contains("hide_emitters"));

        Fails("""<integrator type="ptracer"/>""", 2, "<integrator type=\"ptracer\"> is not supported");
    }

    [Fact]
    public void Sensor_film_and_sampler_give_the_camera_image_size_and_sample_count()
    {
        Scene scene = Load("""
            <sensor type="perspective"><float name="fov" value="39.3"/><string name="fov_axis" value="y"/>
              <transform name="to_world"><lookat origin="0, 1, 3.9" target="0, 1, 0" up="0, 1, 0"/></transform>
              <sampler type="independent"><integer name="sample_count" value="17"/></sampler>
              <film type="hdrfilm"><integer name="width" value="123"/><integer name="height" value="45"/><rfilter type="box"/></film>
            </sensor>
            """);
        Assert.Empty(scene.Warnings);
        Assert.Equal((123, 45, 17), (scene.DefaultWidth, scene.DefaultHeight, scene.DefaultSamplesPerPixel));
        Assert.Equal(39.3f, scene.Camera.FovDegrees);
        Assert.Equal(FovAxis.Y, scene.Camera.Axis);
        Near(new Vector3(0, 1, 3.9f), scene.Camera.Position);
        Near(-Vector3.UnitZ, scene.Camera.Forward);
        Near(Vector3.UnitX, scene.Camera.Right);
    }

    [Theory]
    [InlineData("x", FovAxis.X)]
    [InlineData("y", FovAxis.Y)]
    [InlineData("diagonal", FovAxis.Diagonal)]
    [InlineData("smaller", FovAxis.Smaller)]
    [InlineData("larger", FovAxis.Larger)]
    public void Fov_axis_names_map_to_FovAxis(string name, FovAxis axis) =>
        Assert.Equal(axis, Load($"""<sensor type="perspective"><float name="fov" value="45"/><string name="fov_axis" value="{name}"/></sensor>""").Camera.Axis);

    /// <summary>
    /// Without a fov, Mitsuba takes a focal length (50 mm unless given) of a lens on 35 mm film, 36 x 24 mm,
    /// and the angle it sets spans the film's diagonal; a file that gives both is refused, as Mitsuba refuses it.
    /// </summary>
    /// <summary>
    /// Mitsuba's clipping planes: 0.01 and 10,000 along the view direction unless the sensor sets near_clip and far_clip, so
    /// a wall 20,000 away is not seen and the environment is; near_clip must be positive and below far_clip.
    /// </summary>
    [Fact]
    public void The_sensor_clips_as_Mitsubas_does_by_default_and_as_told()
    {
        Camera byDefault = Load("""<sensor type="perspective"><float name="fov" value="40"/></sensor>""").Camera;
        Assert.Equal((1e-2f, 1e4f), (byDefault.NearClip, byDefault.FarClip));
        Camera told = Load("""<sensor type="perspective"><float name="fov" value="40"/><float name="near_clip" value="2"/><float name="far_clip" value="5"/></sensor>""").Camera;
        Assert.Equal((2f, 5f), (told.NearClip, told.FarClip));
        Scene far = Load("""
            <sensor type="perspective"><float name="fov" value="20"/>
              <film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/><rfilter type="box"/></film></sensor>
            <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
            <shape type="rectangle"><transform name="to_world"><scale value="50000"/><translate z="20000"/></transform>
              <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf></bsdf></shape>
            """);
        Assert.Equal(Vector3.One, FrameRenderer.Render(KernelRegistry.Create("pathtracer", far), far.Camera, 4, 4, 4, seed: 1).Average(2, 2));
        Fails("""<sensor type="perspective"><float name="fov" value="40"/><float name="near_clip" value="0"/></sensor>""", 2, "near_clip 0 must be a positive distance");
        Fails("""
            <sensor type="perspective"><float name="fov" value="40"/>
              <float name="far_clip" value="0.001"/></sensor>
            """, 3, "must be less than far_clip");
    }

    [Fact]
    public void Without_a_fov_the_focal_length_sets_the_diagonal_angle_as_Mitsuba_does()
    {
        static float Diagonal(double millimetres) => (float)(2 * Math.Atan(Math.Sqrt(36 * 36 + 24 * 24) / (2 * millimetres)) * 180 / Math.PI);
        Camera byDefault = Load("""<sensor type="perspective"/>""").Camera;
        Assert.Equal(FovAxis.Diagonal, byDefault.Axis);
        Assert.Equal(46.793f, byDefault.FovDegrees, 1e-3f); // 2 atan(43.27 / 100): a 50 mm lens
        Assert.Equal(Diagonal(28), Load("""<sensor type="perspective"><string name="focal_length" value="28mm"/></sensor>""").Camera.FovDegrees);
        Assert.Equal(Diagonal(85), Load("""<sensor type="perspective"><string name="focal_length" value="85"/></sensor>""").Camera.FovDegrees);
        Fails("""<sensor type="perspective"><float name="fov" value="40"/><string name="focal_length" value="50mm"/></sensor>""", 2, "not both");
        Fails("""<sensor type="perspective"><string name="fov_axis" value="y"/></sensor>""", 2, "fov_axis needs a fov");
        // What would move or crop the image is refused, not warned about, at the property's line.
        Fails("""
            <sensor type="perspective">
              <float name="principal_point_offset_y" value="0.1"/></sensor>
            """, 3, "principal_point_offset_y is not supported");
        Fails("""
            <sensor type="perspective"><film type="hdrfilm">
              <integer name="crop_width" value="10"/></film></sensor>
            """, 3, "crop_width is not supported");
        Fails("""<sensor type="perspective"><string name="focal_length" value="wide"/></sensor>""", 2, "\"wide\" is not a length in millimetres");
        Fails("""<sensor type="perspective"><string name="focal_length" value="-5mm"/></sensor>""", 2, "is not a length in millimetres");
    }

    [Fact]
    public void Harmless_unsupported_things_warn_and_loading_goes_on()
    {
        Scene scene = Load("""
            <sensor type="perspective"><string name="something_unknown" value="1"/>
              <film type="hdrfilm"><string name="pixel_format" value="Luminance"/><rfilter type="mitchell"/></film>
              <sampler type="stratified"><integer name="sample_count" value="8"/></sampler>
            </sensor>
            <shape type="sphere" colour="red"/>
            """);
        // Mitsuba's stratified sampler rounds its count up to a square: 8 becomes 9.
        Assert.Equal(9, scene.DefaultSamplesPerPixel);
        Assert.Contains(scene.Warnings, w => w.Contains("something_unknown") && w.Contains(":2:"));
        Assert.Contains(scene.Warnings, w => w.Contains("pixel_format \"luminance\"") && w.Contains(":3:"));
        Assert.Contains(scene.Warnings, w => w.Contains("rfilter \"mitchell\"") && w.Contains("Gaussian"));
        Assert.Contains(scene.Warnings, w => w.Contains("sampler \"stratified\"") && w.Contains("9 a pixel"));
        Assert.Contains(scene.Warnings, w => w.Contains("attribute 'colour'") && w.Contains(":6:"));
        Assert.Single(scene.Objects);
    }

    [Fact]
    public void The_film_s_rfilter_sets_the_camera_s_pixel_filter_a_Gaussian_unless_told_otherwise()
    {
        static PixelFilter FilterOf(Scene scene) => scene.Camera.Filter;
        string Sensor(string film) => $"""<sensor type="perspective"><float name="fov" value="40"/>{film}</sensor>""";
        // Mitsuba's default, with no rfilter and with no film at all: a Gaussian of standard deviation 0.5 (radius 2).
        foreach (string body in new[] { Sensor("""<film type="hdrfilm"/>"""), Sensor("") })
        {
            PixelFilter filter = FilterOf(Load(body));
            Assert.False(filter.IsBox);
            Assert.Equal(2f, filter.Radius);
            Assert.Contains("gaussian", filter.Name);
        }
        Assert.True(FilterOf(Load(Sensor("""<film type="hdrfilm"><rfilter type="box"/></film>"""))).IsBox);
        Assert.Equal(1f, FilterOf(Load(Sensor("""<film type="hdrfilm"><rfilter type="gaussian"><float name="stddev" value="0.25"/></rfilter></film>"""))).Radius);
        PixelFilter tent = FilterOf(Load(Sensor("""<film type="hdrfilm"><rfilter type="tent"><float name="radius" value="1.5"/></rfilter></film>""")));
        Assert.Equal((1.5f, "tent (radius 1.5)"), (tent.Radius, tent.Name));
        Assert.Equal(1f, FilterOf(Load(Sensor("""<film type="hdrfilm"><rfilter type="tent"/></film>"""))).Radius);
        Assert.False(FilterOf(Load(Sensor("""<film type="hdrfilm"/>"""))).SampleBorder);
        Scene border = Load(Sensor("""<film type="hdrfilm"><boolean name="sample_border" value="true"/></film>"""));
        Assert.True(FilterOf(border).SampleBorder);
        Assert.DoesNotContain(border.Warnings, w => w.Contains("sample_border"));
        // The filter survives the window's camera moves.
        Assert.Same(FilterOf(border), border.Camera.Moved(Vector3.UnitX).Turned(10, 5).Filter);
        Fails(Sensor("""
            <film type="hdrfilm">
            <rfilter type="gaussian"><float name="stddev" value="-1"/></rfilter></film>
            """), 3, "standard deviation -1 must be positive");
    }

    /// <summary>
    /// A light with a bsdf reflects, as in Mitsuba (its Cornell box's light refs the white bsdf): a wide lit plane of
    /// radiance 2 and reflectance 0.5 under a sky of radiance 1 reflects 0.5 x 1 and looks 2.5 in every kernel. The
    /// image's mean is within 5 standard errors of 2.5 (the standard error from the per-pixel variance); without the
    /// reflection it is 2, hundreds of standard errors off.
    /// </summary>
    [Theory]
    [InlineData("method1")]
    [InlineData("method2")]
    [InlineData("pathtracer")]
    [InlineData("pathtracer.iterative")]
    [InlineData("pathtracer.nee")]
    public void A_light_with_a_bsdf_also_reflects_as_the_bsdf_does(string kernel)
    {
        Scene scene = Load("""
            <sensor type="perspective"><float name="fov" value="30"/>
              <transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
              <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/><rfilter type="box"/></film>
            </sensor>
            <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
            <shape type="rectangle">
              <transform name="to_world"><scale value="100"/></transform>
              <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
              <emitter type="area"><rgb name="radiance" value="2"/></emitter>
            </shape>
            """);
        Assert.DoesNotContain(scene.Warnings, w => w.Contains("bsdf"));
        Accumulator image = FrameRenderer.Render(KernelRegistry.Create(kernel, scene), scene.Camera, 16, 16, 256, seed: 3);
        (double mean, double error) = PooledMean.Of(image, 0);
        Assert.True(Math.Abs(mean - 2.5) <= 5 * error + 1e-6, $"{kernel}: mean {mean:F4}, expected 2.5 (standard error {error:F5})");
    }

    [Fact]
    public void A_mirroring_sensor_transform_mirrors_the_image_as_Mitsuba_draws_it()
    {
        Camera CameraOf(string steps) => Load($"""
            <sensor type="perspective"><float name="fov" value="40"/>
              <transform name="to_world">{steps}<lookat origin="1, 2, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
              <film type="hdrfilm"><integer name="width" value="40"/><integer name="height" value="30"/></film></sensor>
            """).Camera;
        Camera plain = CameraOf(""), mirrored = CameraOf("""<scale x="-1"/>"""), upsideDown = CameraOf("""<scale y="-1"/>""");
        Assert.Equal((false, true, true), (plain.Mirrored, mirrored.Mirrored, upsideDown.Mirrored));
        CameraView p = plain.ForImage(40, 30), m = mirrored.ForImage(40, 30), u = upsideDown.ForImage(40, 30);
        foreach ((float x, float y) in new[] { (0.5f, 0.5f), (10.25f, 20f), (39f, 7f) })
        {
            // Left and right swapped; and a flipped y only turns the image upside down, as in Mitsuba.
            Near(p.Generate(40 - x, y).D, m.Generate(x, y).D);
            Near(p.Generate(x, 30 - y).D, u.Generate(x, y).D);
        }
        Assert.True(mirrored.Moved(Vector3.UnitX).Turned(5, 0).Mirrored);
        // The window's moves follow the image: "right" moves and turns towards what the image shows on its right.
        Vector3 imageRight = m.Generate(39.5f, 15).D - m.Generate(0.5f, 15).D;
        Assert.True(Vector3.Dot(mirrored.Moved(Vector3.UnitX).Position - mirrored.Position, imageRight) > 0);
        Assert.True(Vector3.Dot(mirrored.Turned(10, 0).Forward - mirrored.Forward, imageRight) > 0);
        Vector3 plainRight = p.Generate(39.5f, 15).D - p.Generate(0.5f, 15).D;
        Assert.True(Vector3.Dot(plain.Turned(10, 0).Forward - plain.Forward, plainRight) > 0);
    }

    /// <summary>
    /// Mitsuba's disk (the unit disk of the xy-plane facing +z) as a fan of triangles with the disk's area exactly,
    /// and as a light: a floor of albedo 0.5 one unit below a facing disk light of radius 0.5 and radiance 1 is lit
    /// with irradiance pi R^2 / (h^2 + R^2) below its centre, so it looks 0.5 x 0.25 / 1.25 = 0.1 there under Method 2
    /// (within 5 standard errors of the 40,000-sample mean, from its own variance; the pixel sees a patch of floor
    /// 0.01 wide, across which the light changes by less than 1e-5).
    /// </summary>
    [Fact]
    public void A_disk_is_Mitsubas_unit_disk_and_lights_as_one()
    {
        static (double Area, Vector3 Normal, float MaxRadius) Measure(Mesh m)
        {
            double area = 0;
            Vector3 normal = Vector3.Zero;
            float radius = 0;
            for (int t = 0; t < m.TriangleCount; t++)
            {
                Vector3 a = m.Positions[m.Indices[3 * t]], b = m.Positions[m.Indices[3 * t + 1]], c = m.Positions[m.Indices[3 * t + 2]];
                Vector3 n = Vector3.Cross(b - a, c - a);
                area += n.Length() / 2;
                normal += n;
                radius = MathF.Max(radius, MathF.Max(Vector3.Distance(b, m.Positions[m.Indices[0]]), Vector3.Distance(c, m.Positions[m.Indices[0]])));
            }
            return (area, Vector3.Normalize(normal), radius);
        }
        var unit = Measure(Assert.IsType<Mesh>(Only(Load("""<shape type="disk"/>""")).Shape));
        Assert.Equal(Math.PI, unit.Area, 1e-5);
        Near(Vector3.UnitZ, unit.Normal);
        Assert.InRange(unit.MaxRadius, 1f, 1.0001f);
        var moved = Measure(Assert.IsType<Mesh>(Only(Load("""
            <shape type="disk"><boolean name="flip_normals" value="true"/>
              <transform name="to_world"><scale value="2"/><rotate x="1" angle="90"/></transform></shape>
            """)).Shape));
        Assert.Equal(4 * Math.PI, moved.Area, 1e-4);
        Near(Vector3.UnitY, moved.Normal); // +z turned to -y by the rotation, then flipped
        Scene scene = Load("""
            <sensor type="perspective"><float name="fov" value="0.2"/>
              <transform name="to_world"><lookat origin="0, 0.9, 1.5" target="0, 0, 0" up="0, 1, 0"/></transform>
              <film type="hdrfilm"><integer name="width" value="1"/><integer name="height" value="1"/><rfilter type="box"/></film>
            </sensor>
            <shape type="rectangle"><transform name="to_world"><rotate x="1" angle="-90"/><scale value="10"/></transform>
              <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>
            <shape type="disk"><transform name="to_world"><scale value="0.5"/><rotate x="1" angle="90"/><translate y="1"/></transform>
              <emitter type="area"><rgb name="radiance" value="1"/></emitter></shape>
            """);
        Accumulator image = FrameRenderer.Render(KernelRegistry.Create("method2", scene), scene.Camera, 1, 1, 40_000, seed: 2);
        double mean = image.Average(0, 0).X, error = Math.Sqrt(image.VarianceOfMean(0, 0).X);
        Assert.True(Math.Abs(mean - 0.1) <= 5 * error, $"floor under the disk light: {mean:F5}, expected 0.1 (standard error {error:F5})");
    }

    /// <summary>
    /// hide_emitters, as in Mitsuba: camera rays pass through the lights, while the lights and the sky still light the
    /// rest; where they leave the scene, both integrators show black (Mitsuba's path integrator returns 0 for a ray that
    /// has met no surface, path.cpp's valid_ray). A white-furnace sphere of albedo 0.5 under a sky of 1 keeps its 0.5 (the
    /// mean over its pixels within 5 standard errors) on a background of exactly 0; a light filling the view
    /// behind which there is nothing comes out exactly 0, where it was its own radiance.
    /// </summary>
    [Theory]
    [InlineData("path", "pathtracer")]
    [InlineData("direct", "method2")]
    public void Hidden_emitters_are_not_seen_by_the_camera_but_still_light_the_scene(string integrator, string kernel)
    {
        Scene Scene(bool hide, string content) => Load($"""
            <integrator type="{integrator}"><boolean name="hide_emitters" value="{(hide ? "true" : "false")}"/></integrator>
            <sensor type="perspective"><float name="fov" value="30"/>
              <transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
              <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/><rfilter type="box"/></film>
            </sensor>
            {content}
            """);
        const string Furnace = """
            <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
            <shape type="sphere"><float name="radius" value="0.8"/><bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>
            """;
        const string Wall = """
            <emitter type="constant"><rgb name="radiance" value="0.25"/></emitter>
            <shape type="rectangle"><transform name="to_world"><scale value="20"/></transform>
              <emitter type="area"><rgb name="radiance" value="3"/></emitter></shape>
            """;
        Accumulator Render(Scene scene, int spp) => FrameRenderer.Render(KernelRegistry.Create(kernel, scene), scene.Camera, 16, 16, spp, seed: 5);
        Scene hidden = Scene(true, Furnace);
        Assert.True(hidden.HideEmitters);
        Accumulator image = Render(hidden, 512);
        var view = hidden.Camera.ForImage(16, 16);
        double sum = 0, variance = 0;
        int sphere = 0;
        for (int y = 0; y < 16; y++)
            for (int x = 0; x < 16; x++)
            {
                // Pixels whose whole square sees the sphere, and pixels whose whole square misses it.
                int corners = 0;
                foreach ((float dx, float dy) in new[] { (0f, 0f), (1f, 0f), (0f, 1f), (1f, 1f) })
                {
                    Ray r = view.Generate(x + dx, y + dy);
                    hidden.Intersect(ref r);
                    if (r.Hit) corners++;
                }
                if (corners == 0) Assert.Equal(Vector3.Zero, image.Average(x, y));
                if (corners < 4) continue;
                sum += image.Average(x, y).X;
                variance += image.VarianceOfMean(x, y).X;
                sphere++;
            }
        Assert.True(sphere > 20, $"only {sphere} pixels see the sphere alone");
        double mean = sum / sphere, error = Math.Sqrt(variance) / sphere;
        Assert.True(Math.Abs(mean - 0.5) <= 5 * error, $"{kernel}: the sphere is {mean:F4}, expected 0.5 (standard error {error:F4})");
        Assert.Equal(Vector3.One, Render(Scene(false, Furnace), 4).Average(0, 0));
        // A light filling the view, nothing behind it: the camera sees through it, into black (not the sky).
        Assert.Equal(Vector3.Zero, Render(Scene(true, Wall), 4).Average(8, 8));
        Assert.Equal(new Vector3(3), Render(Scene(false, Wall), 4).Average(8, 8));
    }

    [Fact]
    public void An_include_puts_the_included_scene_s_children_in_its_place()
    {
        Directory.CreateDirectory(Path.Combine(folder.Path, "parts"));
        folder.Write("parts/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        // An included file's paths are relative to it: its own include and its OBJ, both in parts/.
        folder.Write("parts/shapes.xml", """
            <scene version="3.0.0">
              <bsdf type="diffuse" id="red"><rgb name="reflectance" value="0.8, 0.1, 0.1"/></bsdf>
              <include filename="more.xml"/>
            </scene>
            """);
        folder.Write("parts/more.xml", """
            <scene version="3.0.0">
              <shape type="obj"><string name="filename" value="tri.obj"/><ref id="red"/></shape>
            </scene>
            """);
        Scene scene = Load("""
            <shape type="sphere"/>
            <include filename="parts/shapes.xml"/>
            <shape type="sphere"><ref id="red"/></shape>
            """);
        Assert.Equal(3, scene.Objects.Count);
        Assert.IsType<Mesh>(scene.Objects[1].Shape);
        Assert.Same(scene.Objects[1].Material, scene.Objects[2].Material);
        // An error inside an included file names that file and its line; a missing one names the include.
        string bad = folder.Write("parts/bad.xml", "<scene version=\"3.0.0\">\n\n  <shape type=\"teapot\"/>\n</scene>\n");
        var e = Assert.Throws<SceneLoadException>(() => Load("""<include filename="parts/bad.xml"/>"""));
        Assert.Equal((bad, 3), (e.File, e.Line));
        // An OBJ an included file names is looked for beside it, then beside the scene (where Mitsuba looks).
        folder.Write("beside.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        folder.Write("parts/uses.xml", """<scene version="3.0.0"><shape type="obj"><string name="filename" value="beside.obj"/></shape></scene>""");
        Assert.IsType<Mesh>(Only(Load("""<include filename="parts/uses.xml"/>""")).Shape);
        // An included file's version is checked as the scene's is; an id used in two files names both.
        folder.Write("parts/old.xml", """<scene version="0.5.0"/>""");
        Assert.Contains("version \"0.5.0\"", Assert.Throws<SceneLoadException>(() => Load("""<include filename="parts/old.xml"/>""")).Message);
        string twice = folder.Write("parts/twice.xml", """<scene version="3.0.0"><bsdf type="diffuse" id="red"/></scene>""");
        var clash = Assert.Throws<SceneLoadException>(() => Load("""<include filename="parts/shapes.xml"/><include filename="parts/twice.xml"/>"""));
        Assert.Contains("of " + Path.Combine(folder.Path, "parts", "shapes.xml"), clash.Message);
        Assert.Equal(twice, clash.File);
        Fails("""<include filename="parts/none.xml"/>""", 2, "included file \"parts/none.xml\" not found");
        folder.Write("loop.xml", "<scene version=\"3.0.0\"><include filename=\"loop.xml\"/></scene>");
        Assert.Contains("include itself", Assert.Throws<SceneLoadException>(() => SceneLibrary.Load(Path.Combine(folder.Path, "loop.xml"))).Message);
    }

    [Fact]
    public void Valid_Mitsuba_spellings_are_read_as_Mitsuba_reads_them()
    {
        // Version 2 files load unchanged.
        Assert.Single(SceneLibrary.Load(folder.Write("v2.xml", "<scene version=\"2.1.0\"><shape type=\"sphere\"/></scene>")).Objects);
        // fov_axis and medium names in any case; the whole table of media.
        Scene upper = Load("""<sensor type="perspective"><float name="fov" value="40"/><string name="fov_axis" value="Y"/></sensor>""");
        Assert.Equal(FovAxis.Y, upper.Camera.Axis);
        float Ior(string medium) => Only(Load($"""<shape type="sphere"><bsdf type="dielectric"><string name="int_ior" value="{medium}"/></bsdf></shape>""")).Material.Ior;
        Assert.Equal(1.5046f / 1.000277f, Ior("BK7"), 1e-6f);
        Assert.Equal(1.470f / 1.000277f, Ior("pyrex"), 1e-6f);
        Assert.Equal(1.458f / 1.000277f, Ior("Fused Quartz"), 1e-6f);
        // A constant spectrum on a reflectance is grey; on an emitter it is the sRGB colour of a flat spectrum, as in
        // Mitsuba's RGB modes (xyz_to_srgb(1, 1, 1)); an <integer> is a grey too.
        Assert.Equal(new Vector3(0.25f), Only(Load("""<shape type="sphere"><bsdf type="diffuse"><spectrum name="reflectance" value="0.25"/></bsdf></shape>""")).Material.albedo);
        Assert.Equal(Vector3.One, Only(Load("""<shape type="sphere"><bsdf type="diffuse"><integer name="reflectance" value="1"/></bsdf></shape>""")).Material.albedo);
        Vector3 pink = new(1.204794f, 0.948291f, 0.908916f);
        Near(5 * pink, Only(Load("""<shape type="sphere"><emitter type="area"><spectrum name="radiance" value="5"/></emitter></shape>""")).Material.emittance, 1e-5f);
        Near(2 * pink, Load("""<emitter type="constant"><spectrum name="radiance" value="2"/></emitter>""").Environment, 1e-5f);
        Near(new Vector3(5), Only(Load("""<shape type="sphere"><emitter type="area"><rgb name="radiance" value="5"/></emitter></shape>""")).Material.emittance);
        // A sensor without a film or a sampler has Mitsuba's: 768 x 576, 4 samples per pixel.
        Scene bare = Load("""<sensor type="perspective"><float name="fov" value="40"/></sensor>""");
        Assert.Equal((768, 576, 4), (bare.DefaultWidth, bare.DefaultHeight, bare.DefaultSamplesPerPixel));
        // A crop window that is the whole film crops nothing.
        Scene whole = Load("""
            <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="40"/><integer name="height" value="30"/>
              <integer name="crop_offset_x" value="0"/><integer name="crop_width" value="40"/><integer name="crop_height" value="30"/></film></sensor>
            """);
        Assert.Equal(40, whole.DefaultWidth);
    }

    [Fact]
    public void Diffuse_conductor_and_dielectric_become_one_sided_diffuse_mirror_and_glass()
    {
        Scene scene = Load("""
            <shape type="sphere"><bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.2, 0.3"/></bsdf></shape>
            <shape type="sphere"><bsdf type="diffuse"/></shape>
            <shape type="sphere"><bsdf type="conductor"><string name="material" value="none"/><rgb name="specular_reflectance" value="0.9, 0.3, 0.3"/></bsdf></shape>
            <shape type="sphere"><bsdf type="dielectric"><float name="int_ior" value="1.5"/><float name="ext_ior" value="1.25"/></bsdf></shape>
            <shape type="sphere"><bsdf type="dielectric"><string name="int_ior" value="water"/><string name="ext_ior" value="vacuum"/></bsdf></shape>
            <shape type="sphere"><bsdf type="diffuse"><float name="reflectance" value="0.25"/></bsdf></shape>
            """);
        Material[] m = scene.Objects.Select(o => o.Material).ToArray();
        Assert.Equal(new Vector3(0.1f, 0.2f, 0.3f), m[0].albedo);
        Assert.False(m[0].TwoSided);
        Assert.Equal(new Vector3(0.5f), m[1].albedo);
        Assert.True(m[2].isMirror);
        Assert.False(m[2].TwoSided);
        Assert.Equal(new Vector3(0.9f, 0.3f, 0.3f), m[2].albedo);
        Assert.Equal(1f, m[3].Refractivity);
        Assert.Equal(1.2f, m[3].Ior, 1e-6f);
        Assert.Equal(1.333f, m[4].Ior, 1e-6f);
        Assert.Equal(new Vector3(0.25f), m[5].albedo);
        Assert.Equal(new Vector3(0.75f), Only(Load("""<shape type="sphere"><bsdf type="diffuse"><spectrum name="reflectance" value="0.75"/></bsdf></shape>""")).Material.albedo);
        // Glass has one tint for reflection and refraction alike; a Fresnel conductor (eta, k) is not the mirror drawn here.
        Assert.Equal(new Vector3(0.9f, 0.8f, 0.7f), Only(Load("""
            <shape type="sphere"><bsdf type="dielectric"><rgb name="specular_reflectance" value="0.9, 0.8, 0.7"/>
              <rgb name="specular_transmittance" value="0.9, 0.8, 0.7"/></bsdf></shape>
            """)).Material.albedo);
        Fails("""
            <shape type="sphere"><bsdf type="dielectric">
              <rgb name="specular_transmittance" value="0.5"/></bsdf></shape>
            """, 3, "specular_reflectance and specular_transmittance differ");
        Fails("""
            <shape type="sphere"><bsdf type="conductor">
              <rgb name="k" value="0.2, 0.9, 1.1"/></bsdf></shape>
            """, 3, "a conductor's k is not supported");
        Assert.Equal(new Vector3(1, 2, 3), Assert.IsType<Sphere>(Only(Load("""<shape type="sphere"><vector name="center" value="1, 2, 3"/></shape>""")).Shape).Center);
        Fails("""<shape type="sphere"><bsdf type="conductor"><string name="material" value="Au"/></bsdf></shape>""", 2, "conductor material \"Au\"");
        Fails("""<shape type="sphere"><bsdf type="plastic"/></shape>""", 2, "<bsdf type=\"plastic\"> is not supported");
        Fails("""<shape type="sphere"><bsdf type="diffuse"><rgb name="reflectance" value="-1, 0, 0"/></bsdf></shape>""", 2, "must lie in [0, 1]");
    }

    [Fact]
    public void Twosided_makes_the_wrapped_bsdf_reflect_on_both_sides_and_refs_share_one_material()
    {
        Scene scene = Load("""
            <bsdf type="twosided" id="both"><bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.4, 0.8"/></bsdf></bsdf>
            <shape type="sphere"><ref id="both"/></shape>
            <shape type="cube"><ref name="bsdf" id="both"/></shape>
            """);
        Assert.True(scene.Objects[0].Material.TwoSided);
        Assert.Equal(new Vector3(0.2f, 0.4f, 0.8f), scene.Objects[0].Material.albedo);
        Assert.Same(scene.Objects[0].Material, scene.Objects[1].Material);
        Fails("""<bsdf type="twosided" id="loop"><ref id="loop"/></bsdf>""", 2, "contains itself");
        Fails("""<bsdf type="twosided"></bsdf>""", 2, "one nested <bsdf> (both sides) or two (front, back), found 0");
    }

    /// <summary>
    /// Mitsuba's twosided with two BSDFs: the first is the front, the second the back. A rectangle of albedo 0.8 in front
    /// and 0.2 behind, alone under a sky of 1, shows each side as its albedo (a plane sees only the sky): within 4 standard
    /// errors of the pooled mean over the image, from the front and from behind. A rectangle's back with one BSDF is the same as its front.
    /// </summary>
    [Fact]
    public void Twosided_with_two_bsdfs_has_the_first_in_front_and_the_second_behind()
    {
        Scene Seen(float z) => Load($$"""
            <sensor type="perspective"><float name="fov" value="20"/>
              <transform name="to_world"><lookat origin="0, 0, {{z}}" target="0, 0, 0" up="0, 1, 0"/></transform>
              <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/><rfilter type="box"/></film></sensor>
            <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
            <shape type="rectangle"><transform name="to_world"><scale value="10"/></transform>
              <bsdf type="twosided">
                <bsdf type="diffuse"><rgb name="reflectance" value="0.8"/></bsdf>
                <bsdf type="diffuse"><rgb name="reflectance" value="0.2"/></bsdf>
              </bsdf></shape>
            """);
        foreach ((float z, float albedo) in new[] { (5f, 0.8f), (-5f, 0.2f) })
        {
            Scene scene = Seen(z);
            Assert.Equal((0.8f, 0.2f), (scene.Objects[0].Material.albedo.X, scene.Objects[0].Material.Back!.albedo.X));
            foreach (string kernel in new[] { "pathtracer", "method2" })
            {
                Accumulator image = FrameRenderer.Render(KernelRegistry.Create(kernel, scene), scene.Camera, 8, 8, 256, seed: 2);
                (double mean, double error) = PooledMean.Of(image, 0);
                double z4 = (mean - albedo) / error;
                Assert.True(Math.Abs(z4) < 4, $"{kernel}, seen from z = {z}: {mean:F4}, expected {albedo} ({z4:F1} standard errors)");
            }
        }
        Assert.Null(Only(Load("""<shape type="rectangle"><bsdf type="twosided"><bsdf type="diffuse"/></bsdf></shape>""")).Material.Back);
        Fails("""
            <shape type="rectangle"><bsdf type="twosided"><bsdf type="diffuse"/>
              <bsdf type="dielectric"/></bsdf></shape>
            """, 3, "a twosided cannot wrap a dielectric");
        Fails("""<bsdf type="twosided"><bsdf type="diffuse"/><bsdf type="diffuse"/><bsdf type="diffuse"/></bsdf>""", 2, "found 3");
    }

    [Fact]
    public void Shapes_are_Mitsubas_rectangle_cube_and_sphere_moved_by_to_world()
    {
        Scene scene = Load("""
            <shape type="rectangle"><transform name="to_world"><scale x="0.25" y="0.2"/><rotate x="1" angle="90"/><translate y="1.99"/></transform></shape>
            <shape type="cube"><transform name="to_world"><scale value="0.3"/><rotate y="1" angle="-18"/><translate x="0.35" y="0.3" z="0.35"/></transform></shape>
            <shape type="sphere"><point name="center" x="1" y="2" z="3"/><float name="radius" value="0.5"/>
              <transform name="to_world"><scale value="2"/><rotate z="1" angle="30"/><translate x="1"/></transform></shape>
            <shape type="rectangle"><boolean name="flip_normals" value="true"/></shape>
            """);
        var rectangle = Assert.IsType<Rectangle>(scene.Objects[0].Shape);
        Rectangle expected = Rectangle.FromTransform(Scale(0.25f, 0.2f, 1) * RotateX(90) * Translate(0, 1.99f, 0));
        Near(expected.Corner, rectangle.Corner);
        Near(expected.U, rectangle.U);
        Near(expected.V, rectangle.V);
        Near(-Vector3.UnitY, rectangle.Normal);
        var box = Assert.IsType<Box>(scene.Objects[1].Shape);
        Assert.Equal(Scale(0.3f) * RotateY(-18) * Translate(0.35f, 0.3f, 0.35f), box.ToWorld);
        var sphere = Assert.IsType<Sphere>(scene.Objects[2].Shape);
        Near(Vector3.Transform(new Vector3(1, 2, 3), Scale(2) * RotateZ(30) * Translate(1, 0, 0)), sphere.Center);
        Assert.Equal(1f, sphere.Radius, 1e-6f);
        Near(-Vector3.UnitZ, Assert.IsType<Rectangle>(scene.Objects[3].Shape).Normal);
        Assert.Equal(new Vector3(0.5f), scene.Objects[0].Material.albedo); // Mitsuba's default BSDF
        // A to_world that is not a similarity: a warning, and Mitsuba 3.9.1's sphere, the radius along to_world's x axis
        // about the moved centre. Here x is scaled 3 times (radius 0.5 * 3), and the centre (1, 0, 0) goes to (3, 0, 0),
        // turned a quarter about z to (0, 3, 0), moved up to (0, 4, 0).
        Scene stretched = Load("""
            <shape type="sphere"><point name="center" x="1" y="0" z="0"/><float name="radius" value="0.5"/>
              <transform name="to_world"><scale x="3"/><rotate z="1" angle="90"/><translate y="1"/></transform></shape>
            """);
        var ellipsoid = Assert.IsType<PathTracing.Sphere>(Only(stretched).Shape);
        Near(new Vector3(0, 4, 0), ellipsoid.Center);
        Assert.Equal(1.5f, ellipsoid.Radius, 1e-5f);
        Assert.False(ellipsoid.Inward);
        Assert.Contains(stretched.Warnings, w => w.Contains(":2: warning: a sphere's to_world should only scale uniformly"));
        Assert.DoesNotContain(scene.Warnings, w => w.Contains("sphere"));
        Fails("""<shape type="cylinder"/>""", 2, "<shape type=\"cylinder\"> is not supported");
        Fails("""<shape type="rectangle"><transform name="to_world"><scale x="0"/></transform></shape>""", 2, "degenerate");
        Fails("""<shape type="sphere"><float name="radius" value="0"/></shape>""", 2, "radius 0 must be a non-zero number");
        // A negative radius mirrors the sphere, as in Mitsuba: inside out, unless flip_normals turns it back.
        var negative = Assert.IsType<PathTracing.Sphere>(Only(Load("""<shape type="sphere"><float name="radius" value="-2"/></shape>""")).Shape);
        Assert.Equal((2f, true), (negative.Radius, negative.Inward));
        var back = Assert.IsType<PathTracing.Sphere>(Only(Load("""<shape type="sphere"><float name="radius" value="-2"/><boolean name="flip_normals" value="true"/></shape>""")).Shape);
        Assert.False(back.Inward);
        Near(new Vector3(3), Assert.IsType<PathTracing.Sphere>(Only(Load("""<shape type="sphere"><point name="center" value="3"/></shape>""")).Shape).Center);
    }

    /// <summary>
    /// flip_normals turns every kind of shape around: seen from its centre, a flipped cube, sphere or closed
    /// mesh shows its front (Mitsuba's one-sided surfaces and lights work only on that side), an unflipped
    /// one its back; a flipped mesh's vertex normals turn with it.
    /// </summary>
    [Fact]
    public void Flip_normals_turns_cubes_spheres_and_meshes_around()
    {
        // A tetrahedron around (0, 0, 0), wound to face out, with outward vertex normals.
        folder.Write("tetra.obj", """
            v 1 1 1
            v 1 -1 -1
            v -1 1 -1
            v -1 -1 1
            vn 1 1 1
            vn 1 -1 -1
            vn -1 1 -1
            vn -1 -1 1
            f 1//1 2//2 3//3
            f 1//1 4//4 2//2
            f 1//1 3//3 4//4
            f 2//2 4//4 3//3
            """);
        foreach (bool flip in new[] { false, true })
        {
            string f = $"""<boolean name="flip_normals" value="{(flip ? "true" : "false")}"/>""";
            // As in Mitsuba, a mirroring to_world leaves a cube's front outside (the mesh's winding is turned back),
            // but turns a sphere inside out (its radius comes out negative); flip_normals turns either around.
            const string MirrorCube = """<transform name="to_world"><scale x="-1"/><translate y="30"/></transform>""";
            const string MirrorSphere = """<transform name="to_world"><scale value="-1"/><translate y="30"/></transform>""";
            Scene scene = Load($"""
                <shape type="cube">{f}</shape>
                <shape type="sphere"><point name="center" x="10" y="0" z="0"/>{f}</shape>
                <shape type="obj"><string name="filename" value="tetra.obj"/><transform name="to_world"><translate x="20"/></transform>{f}</shape>
                <shape type="cube">{f}{MirrorCube}</shape>
                <shape type="sphere"><point name="center" x="-10" y="0" z="0"/>{f}{MirrorSphere}</shape>
                """).Prepare();
            foreach (var (centre, name) in new[] { (Vector3.Zero, "cube"), (new Vector3(10, 0, 0), "sphere"), (new Vector3(20, 0, 0), "obj"),
                (new Vector3(0, 30, 0), "mirrored cube"), (new Vector3(10, 30, 0), "mirrored sphere") })
            {
                var rng = new Rng(3);
                for (int i = 0; i < 50; i++)
                {
                    Vector3 D = RTTools.UniformSphere(ref rng);
                    var ray = new Ray(centre, D);
                    scene.Intersect(ref ray);
                    Assert.True(ray.Hit, $"{name}: a ray from the centre must hit");
                    bool frontInside = flip ^ (name == "mirrored sphere");
                    Assert.True(ray.BackFacing != frontInside, $"{name}, flip_normals {flip}: hit its {(ray.BackFacing ? "back" : "front")} from inside");
                    // The mesh's interpolated shading normal turned with it (were it left alone, the one the kernels
                    // see would point away from the ray; for the flat shapes it faces the ray whatever happens).
                    if (name == "obj") Assert.True(Vector3.Dot(ray.N, D) < 0, $"{name}: normal {ray.N} does not face the ray {D}");
                }
            }
            Mesh mesh = Assert.IsType<Mesh>(scene.Objects[2].Shape);
            Assert.Equal(flip ? -1 : 1, MathF.Sign(Vector3.Dot(mesh.Normals![0], new Vector3(1, 1, 1))));
        }
    }

    /// <summary>
    /// A camera inside a sphere light of radiance 1: flipped, the light shines in and every pixel is exactly
    /// 1 (each camera ray meets its front); unflipped, the camera sees only its back, which is dark. Light
    /// sampling on the flipped sphere gives normals that point to the centre.
    /// </summary>
    [Fact]
    public void A_flipped_sphere_light_shines_inward()
    {
        foreach (bool flip in new[] { false, true })
        {
            Scene scene = Load($"""
                <sensor type="perspective"><float name="fov" value="60"/>
                  <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="6"/></film></sensor>
                <shape type="sphere"><float name="radius" value="10"/><boolean name="flip_normals" value="{(flip ? "true" : "false")}"/>
                  <emitter type="area"><rgb name="radiance" value="1"/></emitter></shape>
                """);
            Accumulator image = FrameRenderer.Render(KernelRegistry.Create("pathtracer", scene), scene.Camera, 8, 6, 4);
            for (int y = 0; y < 6; y++)
                for (int x = 0; x < 8; x++)
                    Assert.Equal(flip ? Vector3.One : Vector3.Zero, image.Average(x, y));
            var rng = new Rng(5);
            for (int i = 0; i < 20; i++)
            {
                LightPoint light = scene.Prepare().RandomPointOnLight(ref rng);
                Assert.Equal(flip ? -1 : 1, MathF.Sign(Vector3.Dot(light.lightNormal, light.P)));
            }
        }
    }

    [Fact]
    public void Transform_elements_apply_in_document_order()
    {
        Matrix4x4 Of(string steps) => Assert.IsType<Box>(Only(Load($"""<shape type="cube"><transform name="to_world">{steps}</transform></shape>""")).Shape).ToWorld;
        Assert.Equal(Scale(2) * Translate(1, 0, 0), Of("""<scale value="2"/><translate x="1"/>"""));
        Assert.Equal(Translate(1, 0, 0) * Scale(2), Of("""<translate x="1"/><scale value="2"/>"""));
        Assert.Equal(Scale(1, 2, 3), Of("""<scale value="1, 2, 3"/>"""));
        Assert.Equal(Scale(1, 2, 1), Of("""<scale y="2"/>"""));
        Assert.Equal(Translate(1, 2, 3), Of("""<translate value="1 2 3"/>"""));
        Assert.Equal(Rotate(Vector3.UnitY, 30), Of("""<rotate y="1" angle="30"/>"""));
        Assert.Equal(Rotate(Vector3.UnitZ, -45), Of("""<rotate value="0 0 1" angle="-45"/>"""));
        // Mitsuba does not normalise the axis: Rodrigues' formula on (1, 1, 0) at 90 degrees, worked by hand (for
        // column vectors: cos I + (1 - cos) a a^T + sin [a]x), scales and shears as Mitsuba's does.
        Matrix4x4 raw = Of("""<rotate x="1" y="1" angle="90"/>""");
        Near(new Vector3(1, 1, -1), Vector3.TransformNormal(Vector3.UnitX, raw));
        Near(new Vector3(1, 1, 1), Vector3.TransformNormal(Vector3.UnitY, raw));
        Near(new Vector3(1, -1, 0), Vector3.TransformNormal(Vector3.UnitZ, raw));
        // ... with a warning, as Mitsuba's normals then differ from the ones here; a unit axis gets none.
        Assert.Contains(Load("""<shape type="cube"><transform name="to_world"><rotate x="1" y="1" angle="90"/></transform></shape>""").Warnings,
            w => w.Contains("axis of length 1.414") && w.Contains(":2:"));
        Assert.DoesNotContain(Load("""<shape type="cube"><transform name="to_world"><rotate x="0.6" y="0.8" angle="90"/></transform></shape>""").Warnings,
            w => w.Contains("<rotate>"));
        // One value for all three axes, on translate and rotate as on scale.
        Assert.Equal(Translate(2, 2, 2), Of("""<translate value="2"/>"""));
        // Nine numbers: the linear part only.
        Assert.Equal(Scale(2, 3, 4), Of("""<matrix value="2 0 0  0 3 0  0 0 4"/>"""));
        // Mitsuba's matrix is row-major for column vectors: its last column is the translation.
        Assert.Equal(Scale(2, 3, 4) * Translate(5, 6, 7), Of("""<matrix value="2 0 0 5  0 3 0 6  0 0 4 7  0 0 0 1"/>"""));
        Matrix4x4 look = Of("""<lookat origin="1, 2, 3" target="1, 2, 0" up="0, 1, 0"/>""");
        Near(new Vector3(1, 2, 3), Vector3.Transform(Vector3.Zero, look));
        Near(-Vector3.UnitZ, Vector3.TransformNormal(Vector3.UnitZ, look));
        Near(Vector3.UnitY, Vector3.TransformNormal(Vector3.UnitY, look));
        Near(-Vector3.UnitX, Vector3.TransformNormal(Vector3.UnitX, look)); // +x is the camera's left
        // Without an up (or with a zero one), Mitsuba takes the first axis of its basis around the view direction n
        // (Duff et al. 2017): (1 + s a x^2, s b, -s x) with s the sign of z, a = -1 / (s + z), b = a x y. Worked by hand:
        // looking down -z that is +x, along +x it is -z, and along (2, 3, 6) / 7 it is (0.956044, -0.065934, -0.285714).
        Near(Vector3.UnitX, Vector3.TransformNormal(Vector3.UnitY, Of("""<lookat origin="1, 2, 3" target="1, 2, 0"/>""")));
        Near(-Vector3.UnitZ, Vector3.TransformNormal(Vector3.UnitY, Of("""<lookat origin="0, 0, 0" target="5, 0, 0" up="0, 0, 0"/>""")));
        Near(-Vector3.UnitZ, Vector3.TransformNormal(Vector3.UnitY, Of("""<lookat origin="0, 0, 0" target="5, 0, 0" up=""/>""")));
        Near(new Vector3(0.956044f, -0.065934f, -0.285714f), Vector3.TransformNormal(Vector3.UnitY, Of("""<lookat origin="0, 0, 0" target="2, 3, 6"/>""")));
        // A view direction whose z is -0 counts as negative, as Mitsuba's sign does: up +z, not -z.
        Near(Vector3.UnitZ, Vector3.TransformNormal(Vector3.UnitY, Of("""<lookat origin="0, 0, 0" target="1, 0, -0"/>""")));
        Fails("""<shape type="cube"><transform name="to_world"><shear value="1"/></transform></shape>""", 2, "unknown transform element <shear>");
        Fails("""<shape type="cube"><transform name="to_world"><rotate x="1"/></transform></shape>""", 2, "needs an 'angle'");
        Fails("""<shape type="cube"><transform name="to_world"><rotate angle="10"/></transform></shape>""", 2, "non-zero axis");
        Fails("""<shape type="cube"><transform name="to_world"><matrix value="1 2 3"/></transform></shape>""", 2, "16 numbers");
        Fails("""<shape type="cube"><transform name="to_world"><lookat origin="0,0,0" target="0,1,0" up="0,1,0"/></transform></shape>""", 2, "parallel");
    }

    [Fact]
    public void Emitters_make_area_lights_and_the_environment()
    {
        Scene scene = Load(Camera + """
            <shape type="rectangle"><bsdf type="diffuse"><rgb name="reflectance" value="0, 0, 0"/></bsdf>
              <emitter type="area"><rgb name="radiance" value="17, 12, 4"/></emitter></shape>
            <emitter type="constant"><rgb name="radiance" value="0.5, 1, 2"/></emitter>
            """);
        Assert.Empty(scene.Warnings);
        Assert.Equal(new Vector3(17, 12, 4), Only(scene).Material.emittance);
        Assert.Equal(new Vector3(0.5f, 1, 2), scene.Environment);
        // A light with a bsdf reflects as it (see A_light_with_a_bsdf_also_reflects_as_the_bsdf_does); without one, nothing.
        Material lit = Only(Load("""<shape type="sphere"><bsdf type="diffuse"/><emitter type="area"><rgb name="radiance" value="1"/></emitter></shape>""")).Material;
        Assert.Equal((Vector3.One, new Vector3(0.5f), false), (lit.emittance, lit.albedo, lit.TwoSided));
        Assert.False(Only(Load("""<shape type="sphere"><emitter type="area"/></shape>""")).Material.Reflects);
        // An area emitter defined outside the shapes, with an id, lights the shape that refs it, as in Mitsuba; a second
        // shape that refs it is an error, as Mitsuba attaches an emitter to one shape; one without an id is attached to
        // nothing and emits nothing (a warning).
        Scene shared = Load("""
            <emitter type="area" id="lamp"><rgb name="radiance" value="3"/></emitter>
            <shape type="rectangle"><ref id="lamp"/></shape>
            <emitter type="area" id="lamp2"><rgb name="radiance" value="2"/></emitter>
            <shape type="sphere"><bsdf type="diffuse"/><ref id="lamp2"/></shape>
            """);
        Assert.Equal((new Vector3(3), new Vector3(2)), (shared.Objects[0].Material.emittance, shared.Objects[1].Material.emittance));
        Assert.Equal(new Vector3(0.5f), shared.Objects[1].Material.albedo);
        Assert.DoesNotContain(shared.Warnings, w => w.Contains("emitter"));
        Fails("""
            <emitter type="area" id="lamp"><rgb name="radiance" value="3"/></emitter>
            <shape type="rectangle"><ref id="lamp"/></shape>
            <shape type="sphere"><bsdf type="diffuse"/><ref id="lamp"/></shape>
            """, 4, "this area emitter is already the emitter of the shape on line 3; an emitter belongs to one shape");
        Fails("""<emitter type="area" id="unused"><rgb name="radiance" value="-3"/></emitter>""", 2, "must be finite and not negative");
        Scene loose = Load("""<emitter type="area"><rgb name="radiance" value="1"/></emitter>""");
        Assert.Contains(loose.Warnings, w => w.Contains(":2: warning: an area emitter outside any shape"));
        Assert.Equal(Vector3.Zero, loose.Environment);
        // Mitsuba's area light emits 1 unless told.
        Assert.Equal(Vector3.One, Only(Load("""<shape type="sphere"><emitter type="area"/></shape>""")).Material.emittance);
        Fails("""<emitter type="point"/>""", 2, "<emitter type=\"point\"> is not supported");
    }

    [Fact]
    public void Defaults_are_substituted_for_dollar_names()
    {
        Scene scene = Load("""
            <default name="spp" value="32"/><default name="res" value="48"/>
            <sensor type="perspective"><sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
              <film type="hdrfilm"><integer name="width" value="$res"/><integer name="height" value="$res"/></film></sensor>
            """);
        Assert.Equal((48, 48, 32), (scene.DefaultWidth, scene.DefaultHeight, scene.DefaultSamplesPerPixel));
        Fails("""<shape type="sphere"><float name="radius" value="$nothing"/></shape>""", 2, "'$nothing'");
        // A name given twice keeps its first value, as in Mitsuba, with a warning.
        Scene twice = Load("""<default name="r" value="3"/><default name="r" value="2"/><shape type="sphere"><float name="radius" value="$r"/></shape>""");
        Assert.Equal(3f, Assert.IsType<PathTracing.Sphere>(Only(twice).Shape).Radius);
        Assert.Contains(twice.Warnings, w => w.Contains("given twice") && w.Contains(":2:"));
        // As in Mitsuba: a default's value may use an earlier default, and a <default> may stand inside an object.
        Scene chained = Load("""<default name="a" value="0.25"/><default name="r" value="$a"/><shape type="sphere"><float name="radius" value="$r"/></shape>""");
        Assert.Equal(0.25f, Assert.IsType<PathTracing.Sphere>(Only(chained).Shape).Radius);
        Scene nested = Load("""<shape type="sphere"><default name="r" value="0.5"/><float name="radius" value="$r"/></shape>""");
        Assert.Equal(0.5f, Assert.IsType<PathTracing.Sphere>(Only(nested).Shape).Radius);
        // A film, sampler or rfilter outside the sensor that nothing refs has no effect in Mitsuba: a warning here, not an error.
        Scene stray = Load("""<film type="hdrfilm"><integer name="width" value="8"/></film><sampler type="independent" id="s"/><rfilter type="box"/>""");
        Assert.Equal(3, stray.Warnings.Count(w => w.Contains("directly inside <scene> that nothing <ref>s has no effect")));
        // Defaults nested ten-fold, nine deep, would expand to 10^10 characters: an error at the first attribute too long, not a hang.
        string nestedTenfold = "<default name=\"a0\" value=\"1111111111\"/>\n" + string.Concat(Enumerable.Range(1, 8).Select(i =>
            $"<default name=\"a{i}\" value=\"{string.Concat(Enumerable.Repeat($"$a{i - 1}", 10))}\"/>\n"));
        Fails(nestedTenfold, 6, "expands to more than 65,536 characters");
    }

    /// <summary>What Mitsuba 3.9.1 keeps one of, a second is an error here as there (a scene may have several sensors, and renders the first).</summary>
    [Fact]
    public void A_second_film_sampler_rfilter_integrator_or_environment_is_an_error()
    {
        Fails("""
            <sensor type="perspective"><film type="hdrfilm"/>
              <film type="hdrfilm"/></sensor>
            """, 3, "a second <film> inside <sensor type=\"perspective\"> (the first is on line 2)");
        Fails("""<sensor type="perspective"><sampler type="independent"/><sampler type="independent"/></sensor>""", 2, "a second <sampler>");
        Fails("""<sensor type="perspective"><film type="hdrfilm"><rfilter type="box"/><rfilter type="tent"/></film></sensor>""", 2, "a second <rfilter>");
        Fails("""
            <integrator type="path"/>
            <integrator type="direct"/>
            """, 3, "a second <integrator> (the first is on line 2)");
        Fails("""
            <emitter type="constant"/>
            <emitter type="constant"><rgb name="radiance" value="0.5"/></emitter>
            """, 3, "a second environment emitter");
        // The first may be in an included file, which the message then names.
        string part = folder.Write("part.xml", "<scene version=\"3.0.0\">\n\n<integrator type=\"path\"/>\n</scene>\n");
        Fails("""
            <include filename="part.xml"/>
            <integrator type="direct"/>
            """, 3, $"(the first is on line 3 of {part})");
        // One of each, a ref'd one among them, is fine.
        Scene scene = Load("""
            <rfilter type="tent" id="t"/>
            <sensor type="perspective"><film type="hdrfilm"><ref id="t"/></film><sampler type="independent"/></sensor>
            <emitter type="constant"><rgb name="radiance" value="0.5"/></emitter>
            """);
        Assert.Equal((1f, "tent (radius 1)"), (scene.Camera.Filter.Radius, scene.Camera.Filter.Name));
        Assert.Equal(new Vector3(0.5f), scene.Environment);
        Assert.Empty(scene.Warnings);
    }

    /// <summary>
    /// Mitsuba's stratifying samplers round sample_count up to fill their grids (the default samples per pixel here), its film
    /// drops any filter half a pixel wide as the box, and an rfilter or sampler it does not have is an unknown plugin.
    /// </summary>
    [Fact]
    public void Samplers_round_their_counts_and_filters_half_a_pixel_wide_are_the_box_as_in_Mitsuba()
    {
        int Count(string type) => Load($"""<sensor type="perspective"><sampler type="{type}"><integer name="sample_count" value="10"/></sampler></sensor>""").DefaultSamplesPerPixel;
        Assert.Equal((10, 16, 12, 25, 16), (Count("independent"), Count("stratified"), Count("multijitter"), Count("orthogonal"), Count("ldsampler")));
        Assert.Equal(49, Load("""<sensor type="perspective"><sampler type="orthogonal"><integer name="sample_count" value="26"/></sampler></sensor>""").DefaultSamplesPerPixel);
        Assert.Equal(64, Load("""<sensor type="perspective"><sampler type="ldsampler"><integer name="sample_count" value="17"/></sampler></sensor>""").DefaultSamplesPerPixel);
        PixelFilter Filter(string rfilter) => Load($"""<sensor type="perspective"><film type="hdrfilm">{rfilter}</film></sensor>""").Camera.Filter;
        Assert.True(Filter("""<rfilter type="tent"><float name="radius" value="0.5"/></rfilter>""").IsBox);
        Assert.True(Filter("""<rfilter type="gaussian"><float name="stddev" value="0.125"/></rfilter>""").IsBox);
        Assert.False(Filter("""<rfilter type="gaussian"><float name="stddev" value="0.126"/></rfilter>""").IsBox);
        Fails("""<sensor type="perspective"><film type="hdrfilm"><rfilter type="bogus"/></film></sensor>""", 2, "<rfilter type=\"bogus\"> is not supported");
        Fails("""<sensor type="perspective"><sampler type="bogus"/></sensor>""", 2, "<sampler type=\"bogus\"> is not supported");
    }

    /// <summary>The film's formats are checked as Mitsuba checks them; the image is RGB whatever they say.</summary>
    [Fact]
    public void Film_formats_Mitsuba_does_not_know_are_errors()
    {
        Assert.Empty(Load("""<sensor type="perspective"><film type="hdrfilm"><string name="pixel_format" value="RGB"/><string name="file_format" value="pfm"/><string name="component_format" value="float32"/></film></sensor>""").Warnings);
        Assert.Contains(Load("""<sensor type="perspective"><film type="hdrfilm"><string name="pixel_format" value="xyz"/></film></sensor>""").Warnings, w => w.Contains("the image is RGB"));
        Fails("""<sensor type="perspective"><film type="hdrfilm"><string name="pixel_format" value="rgbx"/></film></sensor>""", 2, "pixel_format \"rgbx\" is not one of");
        Fails("""<sensor type="perspective"><film type="hdrfilm"><string name="file_format" value="png"/></film></sensor>""", 2, "file_format \"png\"");
        Fails("""<sensor type="perspective"><film type="hdrfilm"><string name="component_format" value="half"/></film></sensor>""", 2, "component_format \"half\"");
    }

    /// <summary>
    /// Mitsuba refuses a camera to_world that scales (it would change nothing here, so the file is wrong), a reflectance given as
    /// an <c>rgb</c> outside [0, 1] (a surface that gives back more light than it gets), glass inside a twosided, and an area
    /// emitter with a to_world of its own.
    /// </summary>
    [Fact]
    public void What_Mitsuba_refuses_is_refused()
    {
        Fails("""
            <sensor type="perspective"><transform name="to_world">
              <scale value="2"/><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform></sensor>
            """, 2, "not scale or shear");
        Fails("""<sensor type="perspective"><transform name="to_world"><scale y="3"/></transform></sensor>""", 2, "not scale or shear");
        Assert.True(Load("""<sensor type="perspective"><transform name="to_world"><scale x="-1"/><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform></sensor>""").Camera.Mirrored);
        Fails("""<shape type="sphere"><bsdf type="diffuse"><rgb name="reflectance" value="1.5, 0.2, 0.2"/></bsdf></shape>""", 2, "must lie in [0, 1]");
        Fails("""<shape type="sphere"><bsdf type="conductor"><rgb name="specular_reflectance" value="2"/></bsdf></shape>""", 2, "must lie in [0, 1]");
        // However it is written: a <float> or a <spectrum> above 1 is refused as an <rgb> is (one check for all).
        Fails("""<shape type="sphere"><bsdf type="diffuse"><float name="reflectance" value="1.5"/></bsdf></shape>""", 2, "must lie in [0, 1]");
        Assert.Equal(new Vector3(5), Only(Load("""<shape type="sphere"><emitter type="area"><rgb name="radiance" value="5"/></emitter></shape>""")).Material.emittance);
        Fails("""<shape type="sphere"><bsdf type="twosided"><bsdf type="dielectric"/></bsdf></shape>""", 2, "a twosided cannot wrap a dielectric");
        Fails("""<shape type="sphere"><bsdf type="twosided"><boolean name="allow_transmission" value="true"/><bsdf type="dielectric"/></bsdf></shape>""", 2, "allow_transmission is not supported");
        Scene allowed = Load("""<shape type="sphere"><bsdf type="twosided"><boolean name="allow_transmission" value="true"/><bsdf type="diffuse"/></bsdf></shape>""");
        Assert.True(Only(allowed).Material.TwoSided);
        Assert.DoesNotContain(allowed.Warnings, w => w.Contains("allow_transmission"));
        Fails("""
            <shape type="sphere"><emitter type="area">
              <transform name="to_world"><translate x="1"/></transform></emitter></shape>
            """, 3, "a to_world of its own is not allowed");
    }

    [Fact]
    public void Properties_must_be_well_formed_numbers_of_the_right_kind()
    {
        Fails("""<shape type="sphere"><float name="radius" value="abc"/></shape>""", 2, "radius");
        Fails("""<shape type="sphere"><float name="radius" value="NaN"/></shape>""", 2, "not a finite number");
        Fails("""<shape type="sphere"><point name="center" x="1" y="Infinity" z="0"/></shape>""", 2, "not a finite number");
        // Mitsuba's parser needs all three of a point's x, y and z (or a value): a missing one is not 0.
        Fails("""<shape type="sphere"><point name="center" x="1" y="2"/></shape>""", 2, "'z' is missing");
        Assert.Equal(new Vector3(3), Assert.IsType<PathTracing.Sphere>(Only(Load("""<shape type="sphere"><point name="center" value="3"/></shape>""")).Shape).Center);
        Fails("""<shape type="sphere"><string name="radius" value="1"/></shape>""", 2, "must be <float> or <integer>");
        Fails("""<shape type="sphere"><float name="radius" value="1"/><float name="radius" value="2"/></shape>""", 2, "given twice");
        Fails("""<shape type="sphere"><float name="radius"/></shape>""", 2, "needs a 'value'");
        Fails("""<shape type="sphere"><float value="1"/></shape>""", 2, "needs a 'name'");
        Fails("""<sensor type="perspective"><film type="hdrfilm"><integer name="width" value="1.5"/></film></sensor>""", 2, "not an integer");
        Fails("""<shape type="obj"><string name="filename" value="a.obj"/><boolean name="face_normals" value="yes"/></shape>""", 2, "not a boolean");
        Fails("""<shape type="sphere"><bsdf type="diffuse"><rgb name="reflectance" value="1, 2"/></bsdf></shape>""", 2, "one or three numbers");
        Fails("""<shape type="sphere"><colour name="c" value="1"/></shape>""", 2, "unknown element <colour>");
    }

    [Fact]
    public void Images_and_sample_counts_are_capped_so_a_bad_file_cannot_stall()
    {
        Fails("""<sensor type="perspective"><film type="hdrfilm"><integer name="width" value="100000"/></film></sensor>""", 2, $"between 1 and {MitsubaLoader.MaxFilmSize}");
        Fails("""<sensor type="perspective"><film type="hdrfilm"><integer name="height" value="0"/></film></sensor>""", 2, "height 0");
        Fails("""<sensor type="perspective"><sampler type="independent"><integer name="sample_count" value="2000000000"/></sampler></sensor>""", 2, "sample_count");
        Fails("""<sensor type="perspective"><float name="fov" value="180"/></sensor>""", 2, "fov 180");
    }

    [Fact]
    public void Refs_and_ids_must_name_one_object_of_the_right_kind()
    {
        Fails("""<shape type="sphere"><ref id="missing"/></shape>""", 2, "<ref id=\"missing\"> names nothing");
        Fails("""<bsdf type="diffuse" id="a"/>""" + "\n" + """<bsdf type="diffuse" id="a"/>""", 3, "id 'a' is already used by the <bsdf> on line 2");
        Fails("""<emitter type="constant" id="sky"><rgb name="radiance" value="1"/></emitter>""" + "\n" + """<shape type="sphere"><bsdf type="twosided"><ref id="sky"/></bsdf></shape>""",
            3, "cannot be inside <bsdf type=\"twosided\">");
        Fails("""<shape type="sphere"><sensor type="perspective"/></shape>""", 2, "a <sensor> cannot be inside <shape");
    }

    [Fact]
    public void Broken_xml_and_foreign_files_name_the_line()
    {
        string file = folder.Write("broken.xml", "<scene version=\"3.0.0\">\n  <shape type=\"sphere\">\n</scene>\n");
        var e = Assert.Throws<SceneLoadException>(() => SceneLibrary.Load(file));
        Assert.Equal(3, e.Line);
        Assert.Contains("not well-formed XML", e.Message);
        Fails("""<include filename="nowhere.xml"/>""", 2, "included file \"nowhere.xml\" not found");
        string old = folder.Write("old.xml", "<scene version=\"0.6.0\"/>");
        Assert.Contains("version \"0.6.0\"", Assert.Throws<SceneLoadException>(() => SceneLibrary.Load(old)).Message);
        string notScene = folder.Write("other.xml", "<html/>");
        Assert.Contains("expected <scene>", Assert.Throws<SceneLoadException>(() => SceneLibrary.Load(notScene)).Message);
    }

    [Fact]
    public void Obj_shapes_load_relative_to_the_scene_file_and_a_missing_one_names_the_scene_line()
    {
        folder.Write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        Scene scene = Load("""
            <shape type="obj"><string name="filename" value="tri.obj"/><boolean name="face_normals" value="true"/>
              <transform name="to_world"><translate z="2"/></transform></shape>
            """);
        var mesh = Assert.IsType<Mesh>(Only(scene).Shape);
        Assert.True(mesh.FaceNormals);
        Assert.Equal(new Vector3(1, 0, 2), mesh.Positions[1]);
        Fails("""<shape type="obj"><string name="filename" value="nothing.obj"/></shape>""", 2, "OBJ file \"nothing.obj\" not found");
        Fails("""<shape type="obj"/>""", 2, "needs <string name=\"filename\">");
        Fails("""<shape type="obj"><string name="filename" value="tri.obj"/><transform name="to_world"><scale z="0"/></transform></shape>""", 2, "must be invertible");
        folder.Write("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
        var e = Assert.Throws<SceneLoadException>(() => Load("""<shape type="obj"><string name="filename" value="bad.obj"/></shape>"""));
        Assert.EndsWith("bad.obj", e.File);
        Assert.Equal(3, e.Line);
    }

    [Fact]
    public void SceneLibrary_loads_built_in_names_and_xml_files_and_refuses_anything_else()
    {
        Assert.Equal("cornell", SceneLibrary.Load("cornell").Name);
        Scene file = SceneLibrary.Load(SceneFiles.PathOf("cbox-boxes.xml"));
        Assert.Equal(SceneFiles.PathOf("cbox-boxes.xml"), file.Source);
        Assert.Empty(file.Warnings);
        Assert.Throws<SceneLoadException>(() => SceneLibrary.Load(Path.Combine(folder.Path, "none.xml")));
        Assert.Contains("expected a Mitsuba 3 scene", Assert.Throws<SceneLoadException>(() => SceneLibrary.Load(folder.Write("a.txt", "x"))).Message);
    }

    [Fact]
    public void The_shared_scene_files_load_without_warnings()
    {
        foreach (string name in new[] { "cbox-boxes.xml", "furnace.xml", "icosphere-mirror.xml" })
        {
            Scene scene = SceneFiles.Load(name);
            Assert.Empty(scene.Warnings);
            scene.Prepare();
        }
        Scene ico = SceneFiles.Load("icosphere-mirror.xml");
        Assert.Equal((240, 160, 64), (ico.DefaultWidth, ico.DefaultHeight, ico.DefaultSamplesPerPixel));
        Assert.Equal(1280 + 3 + 1, ico.Prepare().PrimitiveCount);
        Assert.Equal(1.5f, ico.Objects[3].Material.Ior);
    }
}
