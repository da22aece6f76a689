using System.Numerics;
using static PathTracing.Scenes.Transforms;

namespace PathTracing.Scenes.BuiltIn;

/// <summary>
/// Slide 11's glossy reflection in the lecture's room: four metal spheres from polished to rough (GGX alpha 0.02, 0.1, 0.3
/// and 0.6), in which the ceiling light's highlight spreads and dims as the metal roughens, before a rough silver panel on the
/// back wall that blurs what it reflects. Made for 640x360.
/// </summary>
public static class Glossy
{
    /// <summary>The spheres' roughness, left to right.</summary>
    public static readonly float[] Roughness = [0.02f, 0.1f, 0.3f, 0.6f];

    public static Scene Create()
    {
        var scene = new Scene("glossy")
        {
            Camera = new Camera(new Vector3(0, 1.5f, 5.2f), new Vector3(0, 0.8f, 0), Vector3.UnitY, 62, FovAxis.X),
            DefaultWidth = 640,
            DefaultHeight = 360,
            DefaultSamplesPerPixel = 64,
            DefaultKernel = "pathtracer.nee",
        };
        Lecture.AddRoom(scene);
        Vector3[] tints = [new(0.95f, 0.93f, 0.88f), new(0.95f, 0.75f, 0.35f), new(0.95f, 0.6f, 0.5f), new(0.6f, 0.75f, 0.95f)];
        for (int i = 0; i < Roughness.Length; i++)
            scene.Add(new Sphere(new Vector3(-2.25f + 1.5f * i, 0.6f, 0), 0.6f), Material.Glossy(tints[i], Roughness[i], $"metal {Roughness[i]}"), $"metal sphere {i + 1}");
        scene.Add(Rectangle.FromTransform(Scale(2.4f, 0.9f, 1) * Translate(0, 1.6f, -2.98f)), Material.Glossy(new Vector3(0.9f), 0.15f, "rough silver"), "rough silver panel");
        Lecture.AddLight(scene);
        return scene;
    }
}
