using System.Numerics;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Scenes;
using Xunit;
using static PathTracing.Scenes.Transforms;

namespace PathTracing.Tests.Scenes;

public sealed partial class MitsubaLoaderTests
{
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
}
