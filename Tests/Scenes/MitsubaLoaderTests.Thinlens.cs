using System.Numerics;
using Xunit;

namespace PathTracing.Tests.Scenes;

public sealed partial class MitsubaLoaderTests
{
    /// <summary>
    /// Mitsuba's <c>thinlens</c>: everything <c>perspective</c> takes, and a lens of <c>aperture_radius</c> focused at
    /// <c>focus_distance</c> along the view direction (src/sensors/thinlens.cpp; the focus from ProjectiveCamera in sensor.cpp).
    /// </summary>
    [Fact]
    public void A_thinlens_sensor_gives_the_camera_its_aperture_and_focus_and_all_that_perspective_gives()
    {
        Scene scene = Load("""
            <sensor type="thinlens"><float name="fov" value="30"/><string name="fov_axis" value="y"/>
              <float name="aperture_radius" value="0.25"/><float name="focus_distance" value="3.5"/><float name="near_clip" value="0.5"/>
              <transform name="to_world"><lookat origin="0, 1, 4" target="0, 1, 0" up="0, 1, 0"/></transform>
              <film type="hdrfilm"><integer name="width" value="40"/><integer name="height" value="30"/><rfilter type="box"/></film>
            </sensor>
            """);
        Assert.Empty(scene.Warnings);
        Camera camera = scene.Camera;
        Assert.Equal((0.25f, 3.5f), (camera.ApertureRadius, camera.FocusDistance));
        Assert.Equal((30f, FovAxis.Y, 0.5f, 1e4f), (camera.FovDegrees, camera.Axis, camera.NearClip, camera.FarClip));
        Assert.True(camera.Filter.IsBox);
        Near(new Vector3(0, 1, 4), camera.Position);
        // The window's moves keep the lens.
        Camera moved = camera.Moved(Vector3.UnitZ).Turned(10, 5);
        Assert.Equal((0.25f, 3.5f), (moved.ApertureRadius, moved.FocusDistance));
        // A perspective sensor is a pinhole.
        Assert.Equal(0f, Load("""<sensor type="perspective"><float name="fov" value="40"/></sensor>""").Camera.ApertureRadius);
    }

    /// <summary>
    /// Mitsuba's defaults: focus_distance is the far clipping plane's distance (10,000 unless far_clip says otherwise);
    /// aperture_radius has none (Mitsuba stops: the property "has not been specified"), and 0 is a pinhole with a warning.
    /// </summary>
    [Fact]
    public void A_thinlens_focuses_at_the_far_clip_unless_told_and_needs_an_aperture_radius()
    {
        Camera byDefault = Load("""<sensor type="thinlens"><float name="aperture_radius" value="0.1"/></sensor>""").Camera;
        Assert.Equal((0.1f, 1e4f), (byDefault.ApertureRadius, byDefault.FocusDistance));
        Assert.Equal(46.793f, byDefault.FovDegrees, 1e-3f); // perspective's default too: a 50 mm lens on the diagonal
        Camera nearer = Load("""<sensor type="thinlens"><float name="aperture_radius" value="0.1"/><float name="far_clip" value="50"/></sensor>""").Camera;
        Assert.Equal(50f, nearer.FocusDistance);

        Scene pinhole = Load("""<sensor type="thinlens"><float name="aperture_radius" value="0"/><float name="focus_distance" value="2"/></sensor>""");
        Assert.Equal(0f, pinhole.Camera.ApertureRadius);
        Assert.Contains("aperture_radius 0 is a pinhole", Assert.Single(pinhole.Warnings));

        Fails("""<sensor type="thinlens"><float name="focus_distance" value="2"/></sensor>""", 2, "needs an aperture_radius");
        Fails("""
            <sensor type="thinlens">
              <float name="aperture_radius" value="-0.5"/></sensor>
            """, 3, "aperture_radius -0.5 must be a finite distance of 0 or more");
        Fails("""
            <sensor type="thinlens"><float name="aperture_radius" value="0.5"/>
              <float name="focus_distance" value="0"/></sensor>
            """, 3, "focus_distance 0 must be a positive finite distance");
        Fails("""<sensor type="thinlens"><float name="aperture_radius" value="0.5"/><float name="focus_distance" value="-2"/></sensor>""", 2,
            "focus_distance -2 must be a positive finite distance");
        Fails("""<sensor type="orthographic"/>""", 2, "expected type \"perspective\", \"thinlens\"");
    }
}
