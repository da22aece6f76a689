using System.Numerics;
using PathTracing.Kernels;
using PathTracing.Rendering;
using Xunit;

namespace PathTracing.Tests.Scenes;

public sealed partial class MitsubaLoaderTests
{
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
}
