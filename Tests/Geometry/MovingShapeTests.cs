using System.Numerics;

namespace PathTracing.Tests.Geometry;

/// <summary>A <see cref="Moving"/> shape is met where it is at the ray's time: its place at time 0 moved by time * velocity.</summary>
public class MovingShapeTests
{
    /// <summary>A still sphere in front, at z = -5, and one that starts above it and moves down by 2 per unit of time.</summary>
    private static Scene Falling(out int still, out int falling)
    {
        var scene = new Scene("falling");
        still = scene.Add(new Sphere(new Vector3(0, 0, -8), 1), Material.Diffuse(new Vector3(0.5f)), "still");
        falling = scene.Add(new Moving(new Sphere(new Vector3(0, 2, -5), 1), new Vector3(0, -2, 0)), Material.Diffuse(new Vector3(0.5f)), "falling");
        return scene.Prepare();
    }

    [Fact]
    public void A_ray_meets_a_moving_sphere_where_it_is_at_the_rays_time()
    {
        Scene scene = Falling(out int still, out int falling);
        Assert.True(scene.HasMotion);
        // At time 0 the falling sphere is above the ray, which goes on to the still one.
        var early = new Ray(Vector3.Zero, -Vector3.UnitZ) { Time = 0 };
        scene.Intersect(ref early);
        Assert.Equal((still, 7f), (early.objIdx, early.t));
        // At time 1 it has come down onto the ray: hit at distance 4, its normal from its centre then, (0, 0, -5).
        var late = new Ray(Vector3.Zero, -Vector3.UnitZ) { Time = 1 };
        scene.Intersect(ref late);
        Assert.Equal(falling, late.objIdx);
        Assert.Equal(4f, late.t, 5);
        Assert.Equal(Vector3.UnitZ, late.N);
        Assert.Equal(-1, late.PrimIdx);
        // Half way it is above the ray's line by 1: it just touches it (centre (0, 1, -5)); a ray 0.1 lower passes under it.
        var under = new Ray(new Vector3(0, -0.1f, 0), -Vector3.UnitZ) { Time = 0.5f };
        scene.Intersect(ref under);
        Assert.Equal(still, under.objIdx);
    }

    [Fact]
    public void Shadow_rays_are_blocked_by_a_moving_shape_only_while_it_is_in_the_way()
    {
        Scene scene = Falling(out _, out _);
        Assert.False(scene.IsOccluded(new Ray(Vector3.Zero, -Vector3.UnitZ, 6) { Time = 0 }));
        Assert.True(scene.IsOccluded(new Ray(Vector3.Zero, -Vector3.UnitZ, 6) { Time = 1 }));
        Assert.False(scene.IsOccluded(new Ray(Vector3.Zero, -Vector3.UnitZ, 6) { Time = 2 }));
        // A shape that is nearer than the moving one, still, hides it: the nearest of both geometries wins.
        var box = new Scene("box in front");
        int front = box.Add(Box.FromCorners(new Vector3(-0.5f, -0.5f, -2.5f), new Vector3(0.5f, 0.5f, -1.5f)), Material.Diffuse(new Vector3(0.5f)));
        box.Add(new Moving(new Sphere(new Vector3(0, 0, -5), 1), Vector3.UnitX), Material.Diffuse(new Vector3(0.5f)));
        var ray = new Ray(Vector3.Zero, -Vector3.UnitZ) { Time = 0 };
        box.Prepare().Intersect(ref ray);
        Assert.Equal((front, 1.5f), (ray.objIdx, ray.t));
    }

    [Fact]
    public void Moving_boxes_and_meshes_move_as_a_whole()
    {
        var scene = new Scene("moving box");
        int box = scene.Add(new Moving(Box.FromCorners(new Vector3(-3, -0.5f, -5), new Vector3(-2, 0.5f, -4)), new Vector3(2.5f, 0, 0)), Material.Diffuse(new Vector3(0.5f)));
        Mesh triangle = new([new(-1, -1, -3), new(1, -1, -3), new(0, 1, -3)], [0, 1, 2]);
        int mesh = scene.Add(new Moving(triangle, new Vector3(0, 10, 0)), Material.Diffuse(new Vector3(0.5f)));
        scene.Prepare();
        var atOne = new Ray(Vector3.Zero, -Vector3.UnitZ) { Time = 1 };
        scene.Intersect(ref atOne);
        Assert.Equal((box, 4f), (atOne.objIdx, atOne.t));
        var atZero = new Ray(Vector3.Zero, -Vector3.UnitZ) { Time = 0 };
        scene.Intersect(ref atZero);
        Assert.Equal((mesh, 3f), (atZero.objIdx, atZero.t));
        Assert.Equal(7, scene.PrimitiveCount);
    }

    [Fact]
    public void A_scene_without_moving_shapes_has_no_motion()
    {
        var scene = new Scene("still");
        scene.Add(new Sphere(Vector3.Zero, 1), Material.Diffuse(new Vector3(0.5f)));
        Assert.False(scene.HasMotion);
    }

    [Fact]
    public void Moving_lights_planes_and_shapes_inside_moving_shapes_are_refused()
    {
        var light = new Scene("moving light");
        light.Add(new Moving(new Sphere(Vector3.Zero, 1), Vector3.UnitX), Material.Light(Vector3.One), "lamp");
        Assert.Contains("'lamp' is a light that moves", Assert.Throws<InvalidOperationException>(() => light.Prepare()).Message);
        // each refused where a scene is prepared, as a C# scene meets it, not only by Validate
        Assert.Contains("an infinite plane cannot move", Refused(new Moving(new Plane(Vector3.UnitY, 0), Vector3.UnitX)).Message);
        Assert.Contains("inside another", Refused(new Moving(new Moving(new Sphere(Vector3.Zero, 1), Vector3.UnitX), Vector3.UnitX)).Message);
        Assert.Contains("velocity", Refused(new Moving(new Sphere(Vector3.Zero, 1), new Vector3(float.NaN, 0, 0))).Message);
        Assert.Contains("velocity", Assert.Throws<ArgumentException>(() => new Moving(new Sphere(Vector3.Zero, 1), new Vector3(float.NaN, 0, 0)).Validate()).Message);
    }

    private static Exception Refused(Shape shape)
    {
        var scene = new Scene("refused");
        scene.Add(shape, Material.Diffuse(Vector3.One), "it");
        return Assert.ThrowsAny<Exception>(() => scene.Prepare());
    }

    [Fact]
    public void The_shutter_closes_no_earlier_than_it_opens_and_draws_its_times_inside()
    {
        Assert.Contains("before it opens", Assert.Throws<ArgumentException>(() => new Shutter(1, 0.5f)).Message);
        Assert.Throws<ArgumentException>(() => new Shutter(0, float.PositiveInfinity));
        Assert.Equal(0f, new Camera(Vector3.Zero, -Vector3.UnitZ, Vector3.UnitY, 40).Shutter.Length);
        var rng = new Rng(1, 2, 3);
        Assert.Equal(3f, Shutter.Instant(3).SampleTime(ref rng));
        Assert.Equal(new Rng(1, 2, 3).RandomFloat(), rng.RandomFloat()); // an instant draws no random number
        Camera moved = new Camera(Vector3.Zero, -Vector3.UnitZ, Vector3.UnitY, 40) { Shutter = new Shutter(1, 2) }.Moved(Vector3.UnitX).Turned(5, 0);
        Assert.Equal(new Shutter(1, 2), moved.Shutter);
    }
}
