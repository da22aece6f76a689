using System.Numerics;
using static PathTracing.Scenes.Transforms;

namespace PathTracing.Scenes.BuiltIn;

/// <summary>
/// The lecture's demo: a closed room with a floor, coloured walls and a light in the ceiling, and three
/// spheres side by side: diffuse (slide 31), mirror (slide 37) and glass (slide 38). Made for 640x360.
/// </summary>
public static class Lecture
{
    public static Scene Create()
    {
        var scene = new Scene("lecture")
        {
            Camera = new Camera(new Vector3(0, 1.5f, 5.2f), new Vector3(0, 0.9f, 0), Vector3.UnitY, 62, FovAxis.X),
            DefaultWidth = 640,
            DefaultHeight = 360,
            DefaultSamplesPerPixel = 64,
            DefaultKernel = "pathtracer",
        };
        AddRoom(scene);
        scene.Add(new Sphere(new Vector3(-1.75f, 0.7f, 0.2f), 0.7f), Material.Diffuse(new Vector3(0.85f, 0.6f, 0.15f), "orange"), "diffuse sphere");
        scene.Add(new Sphere(new Vector3(0, 0.7f, -0.9f), 0.7f), Material.Mirror(new Vector3(0.95f, 0.95f, 0.95f)), "mirror sphere");
        scene.Add(new Sphere(new Vector3(1.75f, 0.7f, 0.4f), 0.7f), Material.Glass(1.5f), "glass sphere");
        scene.Add(new Box(Scale(0.45f, 0.3f, 0.45f) * RotateY(30) * Translate(1.9f, 0.3f, -2.0f)), Material.PartialMirror(new Vector3(0.9f, 0.8f, 0.3f), 0.5f, "half mirror"), "half-mirror block");
        AddLight(scene);
        return scene;
    }

    /// <summary>The room: a floor, a ceiling, a white back and front wall, a red wall on the left and a blue one on the right.</summary>
    public static void AddRoom(Scene scene)
    {
        Material white = Material.Diffuse(new Vector3(0.75f, 0.74f, 0.72f), "white");
        scene.Add(new Rectangle(new Vector3(-3.5f, 0, 6), new Vector3(7, 0, 0), new Vector3(0, 0, -9)), Material.Diffuse(new Vector3(0.6f, 0.58f, 0.55f), "floor"), "floor");
        scene.Add(new Rectangle(new Vector3(-3.5f, 3, -3), new Vector3(7, 0, 0), new Vector3(0, 0, 9)), white, "ceiling");
        scene.Add(new Rectangle(new Vector3(-3.5f, 0, -3), new Vector3(7, 0, 0), new Vector3(0, 3, 0)), white, "back wall");
        scene.Add(new Rectangle(new Vector3(3.5f, 0, 6), new Vector3(-7, 0, 0), new Vector3(0, 3, 0)), white, "front wall");
        scene.Add(new Rectangle(new Vector3(-3.5f, 0, 6), new Vector3(0, 0, -9), new Vector3(0, 3, 0)), Material.Diffuse(new Vector3(0.7f, 0.15f, 0.1f), "red"), "left wall");
        scene.Add(new Rectangle(new Vector3(3.5f, 0, -3), new Vector3(0, 0, 9), new Vector3(0, 3, 0)), Material.Diffuse(new Vector3(0.12f, 0.3f, 0.65f), "blue"), "right wall");
    }

    /// <summary>The room's light: a rectangle in the ceiling.</summary>
    public static void AddLight(Scene scene) =>
        scene.Add(Rectangle.FromTransform(Scale(1.4f, 0.9f, 1) * RotateX(90) * Translate(0, 2.99f, 0.8f)), Material.Light(new Vector3(7, 6.6f, 6)), "light");
}
