using System.Numerics;

namespace PathTracing.Scenes.BuiltIn;

/// <summary>
/// The white furnace of <c>furnace.xml</c>: a diffuse sphere of albedo 0.5 under a uniform environment
/// of radiance 1. Every pixel on the sphere converges to exactly 0.5 and every other pixel to 1: a test
/// that a kernel neither creates nor loses energy.
/// </summary>
public static class Furnace
{
    public const float Albedo = 0.5f;

    public static Scene Create()
    {
        var scene = new Scene("furnace")
        {
            Camera = new Camera(new Vector3(0, 0, 5), Vector3.Zero, Vector3.UnitY, 30, FovAxis.X),
            Environment = Vector3.One,
            DefaultWidth = 64,
            DefaultHeight = 64,
            DefaultSamplesPerPixel = 64,
            DefaultKernel = "pathtracer",
        };
        scene.Add(new Sphere(Vector3.Zero, 1), new Material { albedo = new Vector3(Albedo), TwoSided = false, Name = "grey" }, "sphere");
        return scene;
    }
}
