using System.Numerics;
using PathTracing.Kernels;
using PathTracing.Rendering;
using Xunit;

namespace PathTracing.Tests.Scenes;

/// <summary>Motion blur in scene files: Mitsuba's sensor shutter, and this project's own velocity of a shape (docs/SCENE-FILES.md).</summary>
public sealed partial class MitsubaLoaderTests
{
    [Fact]
    public void The_sensor_reads_Mitsubas_shutter_open_and_close_both_0_unless_given()
    {
        Assert.Equal(new Shutter(0, 0), Load("""<sensor type="perspective"><float name="fov" value="40"/></sensor>""").Camera.Shutter);
        Scene open = Load("""
            <sensor type="perspective"><float name="fov" value="40"/>
              <float name="shutter_open" value="0.25"/><float name="shutter_close" value="1.5"/></sensor>
            """);
        Assert.Empty(open.Warnings);
        Assert.Equal(new Shutter(0.25f, 1.5f), open.Camera.Shutter);
        Fails("""
            <sensor type="perspective"><float name="fov" value="40"/>
              <float name="shutter_open" value="2"/><float name="shutter_close" value="1"/></sensor>
            """, 3, "shutter_close 1 is before shutter_open 2");
    }

    /// <summary>
    /// A shape's <c>&lt;vector name="velocity"&gt;</c> makes it a <see cref="Moving"/> one, rendered as the same scene built in C#
    /// renders (the same bytes); a zero velocity leaves it still; an emitter may not move; a malformed velocity names its line.
    /// </summary>
    [Fact]
    public void A_shapes_velocity_moves_it_during_the_shutter_as_Moving_does()
    {
        Scene file = Load($"""
            <sensor type="perspective"><float name="fov" value="40"/>
              <float name="shutter_close" value="1"/>
              <transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
              <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/><rfilter type="box"/></film></sensor>
            <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
            <shape type="sphere"><float name="radius" value="0.5"/><point name="center" x="-1" y="0" z="0"/>
              <vector name="velocity" x="2" y="0" z="0"/></shape>
            <shape type="cube"><vector name="velocity" value="0"/><transform name="to_world"><scale value="0.2"/><translate z="-2"/></transform></shape>
            """);
        Assert.Empty(file.Warnings);
        var moving = Assert.IsType<Moving>(file.Objects[0].Shape);
        Assert.Equal(new Vector3(2, 0, 0), moving.Velocity);
        Assert.IsType<Box>(file.Objects[1].Shape);
        var built = new Scene("built") { Camera = file.Camera, Environment = Vector3.One };
        built.Add(new Moving(new Sphere(new Vector3(-1, 0, 0), 0.5f), new Vector3(2, 0, 0)), file.Objects[0].Material);
        built.Add(file.Objects[1].Shape, file.Objects[1].Material);
        Assert.Equal(FrameRenderer.Render(KernelRegistry.Create("pathtracer", built), built.Camera, 16, 16, 8, seed: 4).ToImage().Pixels,
            FrameRenderer.Render(KernelRegistry.Create("pathtracer", file), file.Camera, 16, 16, 8, seed: 4).ToImage().Pixels);

        Fails("""
            <shape type="rectangle"><emitter type="area"><rgb name="radiance" value="1"/></emitter>
              <vector name="velocity" x="1" y="0" z="0"/></shape>
            """, 3, "a shape with an area emitter cannot move");
        Fails("""<shape type="sphere"><vector name="velocity" x="1" y="zero" z="0"/></shape>""", 2, "velocity");
    }
}
