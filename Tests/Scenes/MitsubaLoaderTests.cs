using System.Numerics;
using PathTracing.Scenes;
using PathTracing.Scenes.Mitsuba;
using Xunit;
using static PathTracing.Scenes.Transforms;

namespace PathTracing.Tests.Scenes;

/// <summary>Each element of the Mitsuba subset, and each way a file can be wrong: one error naming the file and the line.</summary>
public sealed partial class MitsubaLoaderTests : IDisposable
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
