using System.Numerics;
using static PathTracing.Scenes.Transforms;

namespace PathTracing.Scenes.BuiltIn;

/// <summary>
/// The Cornell-style box of <c>cbox-boxes.xml</c>, object for object, so it can be compared with that
/// file's Mitsuba references: five walls, two rotated boxes, one small rectangular light under the ceiling.
/// The materials are one-sided, as Mitsuba's <c>diffuse</c> is.
/// </summary>
public static class Cornell
{
    public static Scene Create()
    {
        var scene = new Scene("cornell")
        {
            Camera = new Camera(new Vector3(0, 1, 3.9f), new Vector3(0, 1, 0), Vector3.UnitY, 39.3f, FovAxis.X),
            DefaultWidth = 200,
            DefaultHeight = 200,
            DefaultSamplesPerPixel = 64,
            DefaultKernel = "pathtracer",
        };
        Material white = OneSided(new Vector3(0.725f, 0.71f, 0.68f), "white");
        Material red = OneSided(new Vector3(0.63f, 0.065f, 0.05f), "red");
        Material green = OneSided(new Vector3(0.14f, 0.45f, 0.091f), "green");
        scene.Add(Rectangle.FromTransform(RotateY(90) * Translate(-1, 1, 0)), red, "left wall");
        scene.Add(Rectangle.FromTransform(RotateY(-90) * Translate(1, 1, 0)), green, "right wall");
        scene.Add(Rectangle.FromTransform(Translate(0, 1, -1)), white, "back wall");
        scene.Add(Rectangle.FromTransform(RotateX(-90)), white, "floor");
        scene.Add(Rectangle.FromTransform(RotateX(90) * Translate(0, 2, 0)), white, "ceiling");
        scene.Add(new Box(Scale(0.3f, 0.6f, 0.3f) * RotateY(20) * Translate(-0.35f, 0.6f, -0.3f)), white, "tall box");
        scene.Add(new Box(Scale(0.3f) * RotateY(-18) * Translate(0.35f, 0.3f, 0.35f)), white, "short box");
        scene.Add(Rectangle.FromTransform(Scale(0.25f, 0.2f, 1) * RotateX(90) * Translate(0, 1.99f, 0)),
            Material.Light(new Vector3(17, 12, 4)), "light");
        return scene;
    }

    private static Material OneSided(Vector3 albedo, string name) => new() { albedo = albedo, TwoSided = false, Name = name };
}
