using System.Numerics;
using PathTracing.Kernels;
using PathTracing.Rendering;
using Xunit;

namespace PathTracing.Tests.Scenes;

public sealed partial class MitsubaLoaderTests
{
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

    /// <summary>
    /// Without a fov, Mitsuba takes a focal length (50 mm unless given) of a lens on 35 mm film, 36 x 24 mm,
    /// and the angle it sets spans the film's diagonal; a file that gives both is refused, as Mitsuba refuses it.
    /// </summary>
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
}
