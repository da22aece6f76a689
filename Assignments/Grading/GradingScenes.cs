using System.Numerics;

namespace PathTracing.Assignments.Grading;

/// <summary>
/// The small purpose-made scenes the graders render, each chosen because what a correct kernel converges
/// to in it is known exactly: a furnace (the answer is the albedo), a floor under rectangular lights (an
/// integral computed by quadrature), a mirror facing a light (the tint times the light), a glass slab in
/// front of a light (the Fresnel transmission of two interfaces), a white box under a white sky (1).
/// </summary>
public static class GradingScenes
{
    /// <summary>A coloured albedo, so that a kernel ignoring it, or mixing channels, shows.</summary>
    public static readonly Vector3 FurnaceAlbedo = new(0.8f, 0.5f, 0.2f);

    /// <summary>
    /// A diffuse sphere of albedo <see cref="FurnaceAlbedo"/> under a uniform sky of radiance 1: a convex
    /// object sees only the sky, so direct light and full path tracing both converge to exactly the albedo
    /// on the sphere and to 1 beside it.
    /// </summary>
    public static Scene TintedFurnace()
    {
        var scene = new Scene("tinted furnace")
        {
            Camera = new Camera(new Vector3(0, 0, 5), Vector3.Zero, Vector3.UnitY, 30),
            Environment = Vector3.One,
        };
        scene.Add(new Sphere(Vector3.Zero, 1), new Material { albedo = FurnaceAlbedo, TwoSided = false, Name = "tinted" }, "sphere");
        return scene;
    }

    public static readonly Vector3 FloorAlbedo = new(0.7f, 0.6f, 0.5f);

    /// <summary>A scene of a diffuse floor and rectangular lights, with the lights listed for <see cref="DirectLightIntegral"/>.</summary>
    public sealed record LitScene(Scene Scene, IReadOnlyList<QuadLight> Lights, bool HasOccluder = false);

    /// <summary>One 1 x 1 light facing down at height 1.5 over the origin.</summary>
    public static QuadLight OverheadLight => new(new Vector3(-0.5f, 1.5f, -0.5f), Vector3.UnitX, Vector3.UnitZ, new Vector3(10, 8, 6));

    /// <summary>A 1 x 1 light and a smaller, bluer, lower 0.6 x 0.6 light: slide 22's lightCount is 2.</summary>
    public static QuadLight[] TwoLights =>
    [
        new(new Vector3(-1.5f, 1.5f, -0.5f), Vector3.UnitX, Vector3.UnitZ, new Vector3(10, 8, 6)),
        new(new Vector3(0.9f, 1.2f, -0.8f), 0.6f * Vector3.UnitX, 0.6f * Vector3.UnitZ, new Vector3(4, 6, 12)),
    ];

    /// <summary>A 1 x 1 light standing on the floor's left, facing +x: cos(theta_i) and cos(theta_o) differ everywhere.</summary>
    public static QuadLight WallLight => new(new Vector3(-1.5f, 0.3f, -0.5f), Vector3.UnitY, Vector3.UnitZ, new Vector3(9, 9, 9));

    /// <summary>A 12 x 12 diffuse floor at y = 0 under <paramref name="lights"/>, seen from above; the sky is black.</summary>
    /// <param name="occluder">Adds a flat 1.2 x 1.2 box between the overhead light and the floor: an umbra of about 1.3 x 1.3 around the origin.</param>
    public static LitScene Floor(IReadOnlyList<QuadLight> lights, bool occluder = false)
    {
        var scene = new Scene("lit floor")
        {
            Camera = new Camera(new Vector3(0, 3, 3.5f), new Vector3(0, 0, -0.2f), Vector3.UnitY, 60),
        };
        scene.Add(new Rectangle(new Vector3(-6, 0, 6), new Vector3(12, 0, 0), new Vector3(0, 0, -12)), Material.Diffuse(FloorAlbedo, "floor"), "floor");
        for (int i = 0; i < lights.Count; i++) scene.Add(lights[i].Shape, Material.Light(lights[i].Emittance), $"light {i}");
        if (occluder)
            scene.Add(Box.FromCorners(new Vector3(-0.6f, 0.5f, -0.6f), new Vector3(0.6f, 0.55f, 0.6f)), Material.Diffuse(new Vector3(0.5f), "occluder"), "occluder");
        return new LitScene(scene, lights, occluder);
    }

    /// <summary>An open 2 x 2 box (floor and four walls 0.6 high) and a sphere, every surface white (albedo 1), under a white sky.</summary>
    /// <remarks>
    /// The white furnace of slide 36's particle view: no surface absorbs, so every path ends in the sky and
    /// every pixel converges to exactly 1, however many bounces the box's corners take.
    /// </remarks>
    public static Scene WhiteOpenBox()
    {
        var scene = new Scene("white open box")
        {
            Camera = new Camera(new Vector3(0, 2.6f, 2.6f), new Vector3(0, 0.3f, 0), Vector3.UnitY, 45),
            Environment = Vector3.One,
        };
        Material white = Material.Diffuse(Vector3.One, "white");
        scene.Add(new Rectangle(new Vector3(-1, 0, 1), new Vector3(2, 0, 0), new Vector3(0, 0, -2)), white, "floor");
        scene.Add(new Rectangle(new Vector3(-1, 0, -1), new Vector3(2, 0, 0), new Vector3(0, 0.6f, 0)), white, "back wall");
        scene.Add(new Rectangle(new Vector3(-1, 0, 1), new Vector3(2, 0, 0), new Vector3(0, 0.6f, 0)), white, "front wall");
        scene.Add(new Rectangle(new Vector3(-1, 0, -1), new Vector3(0, 0, 2), new Vector3(0, 0.6f, 0)), white, "left wall");
        scene.Add(new Rectangle(new Vector3(1, 0, -1), new Vector3(0, 0, 2), new Vector3(0, 0.6f, 0)), white, "right wall");
        scene.Add(new Sphere(new Vector3(0.3f, 0.35f, -0.2f), 0.35f), white, "sphere");
        return scene;
    }

    /// <summary>
    /// A Cornell-like box (white floor, ceiling and back wall, red and green side walls, a white block) lit by a
    /// light that covers most of the ceiling, so that paths find it often: colour bleeding and many bounces,
    /// with little enough noise that a few hundred samples per probe compare two kernels well.
    /// </summary>
    public static Scene BrightBox()
    {
        var scene = new Scene("bright box")
        {
            Camera = new Camera(new Vector3(0, 1, 3.4f), new Vector3(0, 0.9f, 0), Vector3.UnitY, 45),
        };
        Material white = Material.Diffuse(new Vector3(0.75f), "white");
        scene.Add(new Rectangle(new Vector3(-1, 0, 1), new Vector3(2, 0, 0), new Vector3(0, 0, -2)), white, "floor");
        scene.Add(new Rectangle(new Vector3(-1, 2, -1), new Vector3(2, 0, 0), new Vector3(0, 0, 2)), white, "ceiling");
        scene.Add(new Rectangle(new Vector3(-1, 0, -1), new Vector3(2, 0, 0), new Vector3(0, 2, 0)), white, "back wall");
        scene.Add(new Rectangle(new Vector3(-1, 0, 1), new Vector3(0, 0, -2), new Vector3(0, 2, 0)), Material.Diffuse(new Vector3(0.75f, 0.2f, 0.15f), "red"), "left wall");
        scene.Add(new Rectangle(new Vector3(1, 0, -1), new Vector3(0, 0, 2), new Vector3(0, 2, 0)), Material.Diffuse(new Vector3(0.2f, 0.7f, 0.2f), "green"), "right wall");
        scene.Add(Box.FromCorners(new Vector3(-0.6f, 0, -0.6f), new Vector3(-0.05f, 1.1f, -0.1f)), white, "block");
        scene.Add(new Rectangle(new Vector3(-0.7f, 1.99f, -0.7f), new Vector3(1.4f, 0, 0), new Vector3(0, 0, 1.4f)), Material.Light(new Vector3(3)), "light");
        return scene;
    }

    /// <summary>The tint of the graders' mirrors: a mirror that keeps more red than blue (slide 37's red mirror).</summary>
    public static readonly Vector3 MirrorTint = new(0.9f, 0.6f, 0.3f);

    /// <summary>
    /// A 2 x 2 tinted mirror at the origin, turned 45 degrees so that it sends the camera's rays to a large
    /// light at x = 3: every mirror pixel converges to exactly tint * light.
    /// </summary>
    public static LitScene MirrorFacingLight()
    {
        var scene = new Scene("mirror facing a light")
        {
            Camera = new Camera(new Vector3(0, 0, 5), Vector3.Zero, Vector3.UnitY, 20),
        };
        Vector3 u = 2 * Vector3.Normalize(new Vector3(1, 0, -1)), v = new(0, 2, 0);
        scene.Add(new Rectangle(-(u + v) / 2, u, v), Material.Mirror(MirrorTint), "mirror");
        var light = new QuadLight(new Vector3(3, -6, -6), new Vector3(0, 0, 12), new Vector3(0, 12, 0), new Vector3(5, 5, 5));
        scene.Add(light.Shape, Material.Light(light.Emittance), "light");
        return new LitScene(scene, [light]);
    }

    /// <summary>A tinted mirror sphere under a white sky: it reflects only sky, so it converges to the tint.</summary>
    public static Scene MirrorSphereUnderSky() => SphereUnderSky("mirror", Material.Mirror(MirrorTint));

    /// <summary>
    /// A white sphere that is a mirror for half of the paths and diffuse for the other half, under a white sky: it reflects all
    /// the light it gets, either way, so every pixel converges to exactly 1.
    /// </summary>
    public static Scene HalfMirrorSphereUnderSky() => SphereUnderSky("half mirror", Material.PartialMirror(Vector3.One, HalfMirrorReflectivity, "white half mirror"));

    /// <summary>The probability that the half mirror reflects as a mirror (slide 37: "only half reflective").</summary>
    public const float HalfMirrorReflectivity = 0.5f;
    public static readonly Vector3 HalfMirrorAlbedo = new(0.8f, 0.7f, 0.6f);

    /// <summary>
    /// A half-reflective floor under a 3 x 2.5 light that the camera sees in its mirror image: half of each
    /// pixel's value is the mirrored light (tinted), half the diffuse direct light, both known exactly.
    /// </summary>
    public static LitScene HalfMirrorFloor()
    {
        var scene = new Scene("half mirror floor")
        {
            Camera = new Camera(new Vector3(0, 1, 2), Vector3.Zero, Vector3.UnitY, 40),
        };
        scene.Add(new Rectangle(new Vector3(-6, 0, 6), new Vector3(12, 0, 0), new Vector3(0, 0, -12)),
            Material.PartialMirror(HalfMirrorAlbedo, HalfMirrorReflectivity, "half mirror"), "floor");
        var light = new QuadLight(new Vector3(-1.5f, 1.5f, -4), new Vector3(3, 0, 0), new Vector3(0, 0, 2.5f), new Vector3(6, 6, 6));
        scene.Add(light.Shape, Material.Light(light.Emittance), "light");
        return new LitScene(scene, [light]);
    }

    public const float GlassIor = 1.5f;

    /// <summary>
    /// A 6 x 6 glass slab, 0.3 thick, turned <paramref name="degrees"/> about the vertical, between the camera
    /// and a light. Light reaches the camera only through both faces: with reflectance R at each face
    /// (Fresnel; the same from either side) the paths that cross, after any number of inner reflections,
    /// carry (1 - R)^2 (1 + R^2 + R^4 + ...) = (1 - R) / (1 + R) of the light. Reflected light misses the light.
    /// </summary>
    public static LitScene GlassSlab(float degrees)
    {
        var scene = new Scene($"glass slab at {degrees} degrees")
        {
            Camera = new Camera(new Vector3(0, 0, 5), Vector3.Zero, Vector3.UnitY, 10),
        };
        scene.Add(new Box(Matrix4x4.CreateScale(3, 3, 0.15f) * Matrix4x4.CreateRotationY(degrees * MathF.PI / 180)), Material.Glass(GlassIor), "slab");
        var light = new QuadLight(new Vector3(-3, -3, -4), new Vector3(6, 0, 0), new Vector3(0, 6, 0), new Vector3(4, 5, 6));
        scene.Add(light.Shape, Material.Light(light.Emittance), "light");
        return new LitScene(scene, [light]);
    }

    /// <summary>The warm light beside the glass prism, which the camera sees only by total internal reflection.</summary>
    public static readonly Vector3 PrismLight = new(6, 5, 3);

    /// <summary>
    /// A right-angled glass prism (ior 1.5) that turns the camera's view by 90 degrees, as a periscope's does: a camera ray
    /// enters the face towards the camera head on, meets the long face (the hypotenuse) inside the glass at 45 degrees, past
    /// the critical angle (asin(1 / 1.5) = 41.8 degrees), is reflected totally, and leaves through the side face head on, to
    /// a light beside the prism. Behind the prism there is nothing (a black background): a path that does not reflect
    /// totally at the long face brings no light. The camera's field is narrow (2.5 degrees), so every pixel's path meets
    /// the long face past the critical angle (at 43 to 47 degrees).
    /// </summary>
    public static LitScene GlassPrism()
    {
        var scene = new Scene("glass prism")
        {
            Camera = new Camera(new Vector3(0, 0, 9), Vector3.Zero, Vector3.UnitY, 5),
        };
        // The cross-section in x and z: the face towards the camera at z = 1, the side face at x = 1, the long face x + z = 0.
        Vector3[] section = [new(-1, 0, 1), new(1, 0, 1), new(1, 0, -1)];
        scene.Add(Prism(section, 1), Material.Glass(GlassIor, "prism glass"), "prism");
        var light = new QuadLight(new Vector3(3, -2, 2), new Vector3(0, 4, 0), new Vector3(0, 0, -4), PrismLight);
        scene.Add(light.Shape, Material.Light(light.Emittance), "light beside the prism");
        return new LitScene(scene, [light]);
    }

    /// <summary>A closed prism: the polygon <paramref name="section"/> (in the plane y = 0) from y = -h to y = h, every face facing out.</summary>
    private static Mesh Prism(Vector3[] section, float h)
    {
        int n = section.Length;
        var positions = section.Select(p => p - h * Vector3.UnitY).Concat(section.Select(p => p + h * Vector3.UnitY)).ToArray();
        var triangles = new List<(int, int, int)>();
        for (int i = 1; i + 1 < n; i++) triangles.AddRange([(0, i, i + 1), (n, n + i, n + i + 1)]);
        for (int i = 0; i < n; i++)
        {
            int j = (i + 1) % n;
            triangles.AddRange([(i, j, n + j), (i, n + j, n + i)]);
        }
        Vector3 centre = positions.Aggregate(Vector3.Zero, (a, b) => a + b) / positions.Length;
        var indices = new List<int>();
        foreach ((int a, int b, int c) in triangles)
        {
            Vector3 normal = Vector3.Cross(positions[b] - positions[a], positions[c] - positions[a]);
            bool outward = Vector3.Dot(normal, (positions[a] + positions[b] + positions[c]) / 3 - centre) > 0;
            indices.AddRange(outward ? [a, b, c] : [a, c, b]);
        }
        return new Mesh(positions, indices, name: "prism");
    }

    /// <summary>A clear glass sphere under a white sky: glass absorbs nothing, so every pixel converges to 1.</summary>
    public static Scene GlassSphereUnderSky() => SphereUnderSky("glass", Material.Glass(GlassIor));

    /// <summary>A unit sphere of <paramref name="material"/> under a sky of radiance 1, seen from 5 units away.</summary>
    private static Scene SphereUnderSky(string kind, Material material)
    {
        var scene = new Scene($"{kind} sphere under the sky")
        {
            Camera = new Camera(new Vector3(0, 0, 5), Vector3.Zero, Vector3.UnitY, 30),
            Environment = Vector3.One,
        };
        scene.Add(new Sphere(Vector3.Zero, 1), material, $"{kind} sphere");
        return scene;
    }

    /// <summary>The Cornell box with a tinted mirror sphere and a half mirror added: for the invariant checks of Exercise 5.</summary>
    public static Scene CornellWithMirrors()
    {
        Scene scene = Scenes.BuiltIn.Cornell.Create();
        scene.Add(new Sphere(new Vector3(0.45f, 0.85f, 0.3f), 0.2f), Material.Mirror(MirrorTint), "mirror sphere");
        scene.Add(new Sphere(new Vector3(-0.45f, 1.5f, 0.2f), 0.2f), Material.PartialMirror(HalfMirrorAlbedo, 0.5f), "half mirror sphere");
        return scene;
    }

    /// <summary>The primary rays through the centres of a <paramref name="width"/> x <paramref name="height"/> grid over the scene's camera.</summary>
    public static IEnumerable<Ray> PixelCentres(Scene scene, int width, int height) => Pixels(scene, width, height).Select(p => p.Ray);

    /// <summary>
    /// The pixels of a <paramref name="width"/> x <paramref name="height"/> image of the scene, row by row from the top: each
    /// with the primary ray through its centre, where that ray hits, and what it sees, for messages.
    /// </summary>
    public static IEnumerable<Pixel> Pixels(Scene scene, int width, int height)
    {
        scene.Prepare();
        CameraView view = scene.Camera.ForImage(width, height);
        for (int y = 0; y < height; y++)
        {
            for (int x = 0; x < width; x++)
            {
                Ray ray = view.Generate(x + 0.5f, y + 0.5f);
                Ray hit = Traced(scene, ray);
                string sees = !hit.Hit ? (scene.HasEnvironment ? "the sky" : "nothing (the black background)")
                    : $"the {scene.Objects[hit.objIdx].Name}{(hit.BackFacing ? " from behind" : "")}";
                yield return new Pixel(ray, hit, x, y, width, height, sees);
            }
        }
    }

    /// <summary>The ray after <see cref="Scene.Intersect"/>: where it hits, if anywhere.</summary>
    public static Ray Traced(Scene scene, Ray ray)
    {
        scene.Prepare().Intersect(ref ray);
        return ray;
    }
}

/// <summary>A pixel of a grading image: its primary ray, that ray after <see cref="Scene.Intersect"/>, and what it sees.</summary>
public readonly record struct Pixel(Ray Ray, Ray Hit, int X, int Y, int Width, int Height, string Sees)
{
    /// <summary>"pixel (3, 5) of 12 x 12 (from the top left), which sees the floor".</summary>
    public override string ToString() => $"pixel ({X}, {Y}) of {Width} x {Height} (from the top left), which sees {Sees}";
}
