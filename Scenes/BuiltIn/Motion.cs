using System.Numerics;
using static PathTracing.Scenes.Transforms;

namespace PathTracing.Scenes.BuiltIn;

/// <summary>
/// Motion blur (slide 11): the Cornell box of <see cref="Cornell"/>, its tall box kept, with a ball that flies across the
/// room and a box that slides towards the camera while the shutter is open, from time 0 to 1. Each camera sample sees them
/// where they are at its own time, so they are smeared along their paths, and so are their shadows; a still mirror ball
/// beside them stays sharp, and shows them blurred. Window key B closes the shutter (the still picture at time 0) and opens it again.
/// </summary>
public static class Motion
{
    public static Scene Create()
    {
        var scene = new Scene("motion")
        {
            Camera = new Camera(new Vector3(0, 1, 3.9f), new Vector3(0, 1, 0), Vector3.UnitY, 39.3f, FovAxis.X) { Shutter = new Shutter(0, 1) },
            DefaultWidth = 200,
            DefaultHeight = 200,
            DefaultSamplesPerPixel = 64,
            // next event estimation: the small light's direct light without the noise that would hide the blur
            DefaultKernel = "pathtracer.nee",
        };
        Material white = Material.Diffuse(new Vector3(0.725f, 0.71f, 0.68f), "white");
        scene.Add(Rectangle.FromTransform(RotateY(90) * Translate(-1, 1, 0)), Material.Diffuse(new Vector3(0.63f, 0.065f, 0.05f), "red"), "left wall");
        scene.Add(Rectangle.FromTransform(RotateY(-90) * Translate(1, 1, 0)), Material.Diffuse(new Vector3(0.14f, 0.45f, 0.091f), "green"), "right wall");
        scene.Add(Rectangle.FromTransform(Translate(0, 1, -1)), white, "back wall");
        scene.Add(Rectangle.FromTransform(RotateX(-90)), white, "floor");
        scene.Add(Rectangle.FromTransform(RotateX(90) * Translate(0, 2, 0)), white, "ceiling");
        scene.Add(new Box(Scale(0.3f, 0.6f, 0.3f) * RotateY(20) * Translate(-0.35f, 0.6f, -0.3f)), white, "tall box");
        // At time 0 the ball is at the left, at time 1 it has flown 1.1 to the right, and a little down.
        scene.Add(new Moving(new Sphere(new Vector3(-0.6f, 1.3f, 0.2f), 0.2f), new Vector3(1.1f, -0.2f, 0)),
            Material.Diffuse(new Vector3(0.8f, 0.6f, 0.15f), "yellow"), "flying ball");
        scene.Add(new Moving(new Box(Scale(0.2f) * RotateY(-18) * Translate(0.4f, 0.2f, -0.2f)), new Vector3(-0.35f, 0, 0.3f)), white, "sliding box");
        // A mirror ball that stays still: sharp itself, it shows the others blurred, as its mirror rays carry the camera ray's time.
        scene.Add(new Sphere(new Vector3(-0.45f, 0.2f, 0.5f), 0.2f), Material.Mirror(new Vector3(0.9f)), "still mirror ball");
        scene.Add(Rectangle.FromTransform(Scale(0.25f, 0.2f, 1) * RotateX(90) * Translate(0, 1.99f, 0)),
            Material.Light(new Vector3(17, 12, 4)), "light");
        return scene;
    }
}
