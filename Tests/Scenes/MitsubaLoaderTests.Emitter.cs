using System.Numerics;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Tests.Rendering;
using Xunit;

namespace PathTracing.Tests.Scenes;

public sealed partial class MitsubaLoaderTests
{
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
}
