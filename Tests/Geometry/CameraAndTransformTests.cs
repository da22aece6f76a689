using System.Numerics;
using PathTracing.Scenes;
using static PathTracing.Scenes.Transforms;

namespace PathTracing.Tests.Geometry;

/// <summary>The conventions the Mitsuba references depend on: the perspective camera, rotations, rectangles and cubes.</summary>
public class CameraAndTransformTests
{
    private static readonly Camera LookingDownMinusZ = new(Vector3.Zero, -Vector3.UnitZ, Vector3.UnitY, 90, FovAxis.X);

    [Fact]
    public void The_image_centre_looks_at_the_target_and_x_runs_right_y_runs_down()
    {
        CameraView view = LookingDownMinusZ.ForImage(200, 100);
        AssertClose(-Vector3.UnitZ, view.Generate(100, 50).D);
        Assert.True(view.Generate(199, 50).D.X > 0, "the right edge looks right");
        Assert.True(view.Generate(100, 0).D.Y > 0, "the top row looks up");
    }

    /// <summary>
    /// Clipping planes are distances along the view direction, as Mitsuba's perspective sensor has them: every ray,
    /// straight ahead or at the image's corner, starts where it crosses the near plane and ends where it crosses the far one.
    /// Without them a ray starts at the camera and has no end.
    /// </summary>
    [Fact]
    public void A_camera_ray_runs_from_the_near_clipping_plane_to_the_far_one()
    {
        var clipped = new Camera(Vector3.Zero, -Vector3.UnitZ, Vector3.UnitY, 90, FovAxis.X) { NearClip = 0.5f, FarClip = 20 };
        CameraView view = clipped.ForImage(200, 100);
        foreach ((float x, float y) in new[] { (100f, 50f), (0f, 0f), (200f, 100f), (37f, 81f) })
        {
            Ray ray = view.Generate(x, y);
            Assert.Equal(-0.5f, ray.O.Z, 5);
            Assert.Equal(-20f, (ray.O + ray.t * ray.D).Z, 3);
            AssertClose(LookingDownMinusZ.ForImage(200, 100).Generate(x, y).D, ray.D);
        }
        Ray plain = LookingDownMinusZ.ForImage(200, 100).Generate(0, 0);
        Assert.Equal((Vector3.Zero, Ray.NoLimit), (plain.O, plain.t));
        // The window's moves keep the planes.
        Assert.Equal((0.5f, 20f), (clipped.Moved(Vector3.UnitX).NearClip, clipped.Turned(10, 5).FarClip));
    }

    [Theory]
    [InlineData(FovAxis.X, 90, 200, 100, 45, 26.5651)]
    [InlineData(FovAxis.Y, 60, 200, 100, 49.1066, 30)]
    [InlineData(FovAxis.Smaller, 60, 200, 100, 49.1066, 30)]
    [InlineData(FovAxis.Larger, 90, 200, 100, 45, 26.5651)]
    public void The_field_of_view_spans_the_named_axis(FovAxis axis, float fov, int w, int h, double halfX, double halfY)
    {
        var camera = new Camera(Vector3.Zero, -Vector3.UnitZ, Vector3.UnitY, fov, axis);
        CameraView view = camera.ForImage(w, h);
        double ax = Math.Atan2(view.Generate(w, h / 2f).D.X, -view.Generate(w, h / 2f).D.Z) * 180 / Math.PI;
        double ay = Math.Atan2(view.Generate(w / 2f, 0).D.Y, -view.Generate(w / 2f, 0).D.Z) * 180 / Math.PI;
        Assert.InRange(ax, halfX - 1e-3, halfX + 1e-3);
        Assert.InRange(ay, halfY - 1e-3, halfY + 1e-3);
    }

    [Fact]
    public void Rotations_are_right_handed_as_in_Mitsuba()
    {
        AssertClose(Vector3.UnitX, Vector3.TransformNormal(Vector3.UnitZ, RotateY(90)));
        AssertClose(Vector3.UnitZ, Vector3.TransformNormal(Vector3.UnitY, RotateX(90)));
        AssertClose(Vector3.UnitY, Vector3.TransformNormal(Vector3.UnitX, RotateZ(90)));
    }

    [Fact]
    public void Transforms_apply_in_the_order_they_are_written()
    {
        // Scale, then rotate, then translate: (1, 0, 0) -> (2, 0, 0) -> (0, 0, -2) -> (0, 5, -2).
        AssertClose(new Vector3(0, 5, -2), Vector3.Transform(Vector3.UnitX, Scale(2) * RotateY(90) * Translate(0, 5, 0)));
    }

    [Fact]
    public void A_rectangle_faces_plus_z_moved_by_its_transform()
    {
        Rectangle floor = Rectangle.FromTransform(RotateX(-90));
        AssertClose(Vector3.UnitY, floor.Normal);
        Rectangle mirrored = Rectangle.FromTransform(Scale(1, 1, -1));
        AssertClose(-Vector3.UnitZ, mirrored.Normal);
        Rectangle light = Rectangle.FromTransform(Scale(0.25f, 0.2f, 1) * RotateX(90) * Translate(0, 1.99f, 0));
        AssertClose(-Vector3.UnitY, light.Normal);
        Assert.Equal(0.2f, Vector3.Cross(light.U, light.V).Length(), 5);
    }

    [Fact]
    public void A_box_faces_outward_on_every_side()
    {
        var scene = new Scene("box");
        scene.Add(new Box(Scale(0.5f) * RotateY(30) * Translate(1, 2, 3)), Material.Diffuse(Vector3.One));
        scene.Prepare();
        var center = new Vector3(1, 2, 3);
        var rng = new Rng(3UL);
        for (int i = 0; i < 200; i++)
        {
            Vector3 d = RTTools.UniformSphere(ref rng);
            var ray = new Ray(center + 5 * d, -d);
            scene.Intersect(ref ray);
            Assert.True(ray.Hit);
            Assert.False(ray.BackFacing, "seen from outside, the front of a face");
            var inside = new Ray(center, d);
            scene.Intersect(ref inside);
            Assert.True(inside.BackFacing, "seen from inside, the back of a face");
            Assert.InRange(inside.t, 0.5f - 1e-4f, 0.5f * MathF.Sqrt(3) + 1e-4f);
        }
    }

    private static void AssertClose(Vector3 expected, Vector3 actual) =>
        Assert.True(Vector3.Distance(expected, actual) < 1e-5f, $"expected {expected}, got {actual}");
}
