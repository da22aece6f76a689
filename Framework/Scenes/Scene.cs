using System.Numerics;
using System.Runtime.CompilerServices;
using PathTracing.Acceleration;

namespace PathTracing;

/// <summary>One object of a scene: a shape and its material. Its index in <see cref="Scene.Objects"/> is its <c>objIdx</c>.</summary>
public sealed record SceneObject(Shape Shape, Material Material, string Name);

/// <summary>
/// The slides' <c>Scene</c>: objects, lights and a camera, and what a kernel asks of them: <see cref="Intersect"/> (the
/// nearest hit), <see cref="IsOccluded"/> (any hit, for shadow rays), <see cref="GetMaterial(in Ray)"/>,
/// <see cref="Emittance"/>, and for light sampling <see cref="RandomPointOnLight(ref Rng)"/>, <see cref="lightCount"/> and
/// <see cref="LightPdf(in Ray)"/>. Add objects; the first kernel built on the scene calls <see cref="Prepare"/>, after
/// which the scene is read-only and safe to share between threads.
/// </summary>
/// <remarks>The work is done by the engine behind it: a BVH (<see cref="SceneGeometry"/>) and a table of the lights (<see cref="LightTable"/>).</remarks>
public sealed class Scene
{
    private readonly List<SceneObject> objects = new();
    private readonly object prepareLock = new();
    private volatile bool prepared;
    private SceneGeometry geometry;
    private LightTable lights = null!;
    private Material[] materials = [];

    public Scene(string name) => Name = name;

    /// <summary>The scene's name, as the registry and the command line know it.</summary>
    public string Name { get; }
    public Camera Camera { get; set; } = new(new Vector3(0, 0, 5), Vector3.Zero, Vector3.UnitY, 45);
    /// <summary>Radiance arriving from every direction that misses the scene (Mitsuba's <c>constant</c> emitter); black by default.</summary>
    public Vector3 Environment { get; set; }
    public int DefaultWidth { get; set; } = 640;
    public int DefaultHeight { get; set; } = 360;
    public int DefaultSamplesPerPixel { get; set; } = 64;
    /// <summary>The kernel the scene is meant for (a scene file's integrator), or null for the registry's default.</summary>
    public string? DefaultKernel { get; set; }
    /// <summary>
    /// The longest path the path tracers follow, counted as Mitsuba's <c>max_depth</c> counts it: 1 shows only
    /// what emits light, 2 adds direct light, 3 one bounce of indirect light; 0 allows no path (a black image);
    /// -1 (the default) is no limit. A limit makes the image darker than the full solution, as it does in Mitsuba.
    /// </summary>
    public int MaxDepth { get; set; } = -1;

    /// <summary>A safety limit on bounces, far beyond any path Russian roulette lets live: it only stops paths trapped between mirrors.</summary>
    public const int BounceLimit = 128;

    /// <summary>
    /// Mitsuba's <c>hide_emitters</c>: the camera sees neither the lights nor the environment; they still light everything
    /// else. The frame renderer passes the camera's rays through the lights before a kernel gets them.
    /// </summary>
    public bool HideEmitters { get; set; }

    /// <summary>Where the scene came from (a file path or "built in"), for messages.</summary>
    public string Source { get; set; } = "built in";
    /// <summary>Things a scene file asked for that were ignored or approximated (an unknown property, a filter other than box), for the command line to print.</summary>
    public List<string> Warnings { get; } = new();

    public IReadOnlyList<SceneObject> Objects => objects;

    /// <summary>Adds an object and returns its <c>objIdx</c>.</summary>
    public int Add(Shape shape, Material material, string? name = null)
    {
        if (prepared) throw new InvalidOperationException($"scene '{Name}': objects cannot be added after rendering started");
        material.Validate();
        objects.Add(new SceneObject(shape, material, name ?? shape.ToString()));
        return objects.Count - 1;
    }

    /// <summary>
    /// Finds the nearest surface along <paramref name="ray"/> closer than <c>ray.t</c>: shortens <c>t</c> to it and sets
    /// <c>objIdx</c>, <c>N</c> (facing the ray) and <c>BackFacing</c>. <c>objIdx</c> stays <c>-1</c> when nothing is hit
    /// (slide 21's <c>Scene.Intersect(ray)</c>).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public void Intersect(ref Ray ray) => geometry.Intersect(ref ray);

    /// <summary>True when something lies on the ray closer than <c>ray.t</c>: the shadow-ray test, which stops at the first hit.</summary>
    public bool IsOccluded(in Ray ray) => geometry.IsOccluded(in ray);

    /// <summary>The material of the object a ray hit, on the side it hit: its <see cref="Material.Back"/> behind, where it has one (the ray must have hit something).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public Material GetMaterial(in Ray ray)
    {
        Material material = materials[ray.objIdx];
        return material.Back is not null && ray.BackFacing ? material.Back : material; // SPEEDTRIX: front first (docs/PERFORMANCE.md)
    }

    /// <summary>The material of object <paramref name="objIdx"/>.</summary>
    public Material GetMaterial(int objIdx) => materials[objIdx];

    /// <summary>
    /// The radiance a ray brings back from where it ended, with no further bounce: a light's emittance
    /// if it hit a light's front, the environment if it left the scene, black otherwise.
    /// </summary>
    public Vector3 Emittance(in Ray ray)
    {
        if (ray.objIdx == -1) return Environment;
        Material m = materials[ray.objIdx];
        return m.isLight && !ray.BackFacing ? m.emittance : Vector3.Zero;
    }

    /// <summary>True when an environment gives light to rays that leave the scene.</summary>
    public bool HasEnvironment => Environment != Vector3.Zero;

    /// <summary>
    /// True when a path that has bounced <paramref name="depth"/> times may bounce once more: under the scene's
    /// <see cref="MaxDepth"/> (a path of d bounces has d + 1 segments, so its next light is found at d + 2) and the
    /// <see cref="BounceLimit"/>.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public bool PathMayContinue(int depth) => depth < BounceLimit && (MaxDepth < 0 || depth + 2 <= MaxDepth);

    /// <summary>
    /// How many area lights the scene has (slide 22's <c>lightCount</c>): the objects whose material emits. A mesh, a box
    /// or a disk is one light, as one shape is one emitter in Mitsuba.
    /// </summary>
    public int lightCount => lights?.Count ?? 0;

    /// <summary>
    /// Picks one of the <see cref="lightCount"/> lights uniformly at random and a point uniformly on its area (slide 22's
    /// <c>Scene.RandomPointOnLight()</c>). The pick has probability 1 / lightCount, which is why slide 22 multiplies by
    /// <c>lightCount</c>; the point has density 1 / LIGHTAREA: on a light of several primitives (a mesh, a box) it falls on
    /// a primitive with the probability of its share of the area, then uniformly on it. Call only when <see cref="lightCount"/> is not zero.
    /// </summary>
    public LightPoint RandomPointOnLight(ref Rng rng) => lights.RandomPointOnLight(ref rng);

    /// <summary>
    /// Next event estimation's light sample for the surface point <paramref name="I"/>: a light picked as by
    /// <see cref="RandomPointOnLight(ref Rng)"/> (probability 1 / lightCount), and a point on it chosen for I. On a light that is a
    /// sphere, from outside it, the point is seen along a direction uniform in the cone the sphere subtends (pbrt's and Mitsuba's
    /// way: no point on the far side, hidden, and none crowded at the rim); on any other light, uniformly by area. Its density is
    /// <see cref="LightPdf(Vector3, in LightPoint, float, float)"/>. Call only when <see cref="lightCount"/> is not zero.
    /// </summary>
    public LightPoint RandomPointOnLight(Vector3 I, ref Rng rng) => lights.RandomPointOnLight(I, ref rng);

    /// <summary>
    /// The density per unit solid angle, seen from <c>ray.O</c>, with which next event estimation's light sampling
    /// (<see cref="RandomPointOnLight(Vector3, ref Rng)"/>) picks the point <paramref name="ray"/> hit: 1 / lightCount for the light,
    /// and for the point on it, on a sphere seen from outside 1 / (2 pi (1 - cos theta_max)), the cone's; on any other light
    /// 1 / LIGHTAREA (the whole light's) times dist^2 / cos_o from area to solid angle (slide 43's solid angle, turned round).
    /// 0 where the ray hit no light. A path tracer with multiple importance sampling weighs a path that found a light by itself
    /// against light sampling by it.
    /// </summary>
    public float LightPdf(in Ray ray) => lights.LightPdf(in ray);

    /// <summary>
    /// The same density for the point <paramref name="light"/> that <see cref="RandomPointOnLight(Vector3, ref Rng)"/> picked for
    /// <paramref name="I"/>, at <paramref name="distance"/> from it and with cosine <paramref name="cos_o"/> towards it: the one by
    /// which next event estimation divides its estimate.
    /// </summary>
    public float LightPdf(Vector3 I, in LightPoint light, float distance, float cos_o) => lights.LightPdf(I, in light, distance, cos_o);

    /// <summary>
    /// The density per unit solid angle of slide 22's light sampling (<see cref="RandomPointOnLight(ref Rng)"/>, by area) for a point
    /// of a light of whole area <paramref name="lightArea"/> at <paramref name="distance"/>, its cosine towards the viewer
    /// <paramref name="cos_o"/>: dist^2 / (lightCount LIGHTAREA cos_o), the inverse of Method 2's lightCount * solidAngle.
    /// </summary>
    public float LightPdf(float distance, float lightArea, float cos_o) => lights.LightPdf(distance, lightArea, cos_o);

    /// <summary>Number of primitives (triangles, quads, spheres) in the BVHs.</summary>
    public int PrimitiveCount => prepared ? geometry.PrimitiveCount : 0;

    /// <summary>True when a shape moves (<see cref="Moving"/>): only then does a ray's <see cref="Ray.Time"/> matter, and only then does a camera sample draw one.</summary>
    public bool HasMotion => Prepare().geometry.HasMotion;

    /// <summary>The BVH over the primitives, for tests that look at how it stores them.</summary>
    internal Bvh Accelerator => geometry.Bvh;

    /// <summary>Builds the BVH and the light table. Idempotent and thread-safe; kernels call it when they are made.</summary>
    public Scene Prepare()
    {
        if (prepared) return this;
        lock (prepareLock)
        {
            if (prepared) return this;
            materials = objects.Select(o => o.Material).ToArray();
            geometry = new SceneGeometry(objects);
            foreach (int plane in geometry.PlaneObjects)
                if (materials[plane].isLight)
                    throw new InvalidOperationException($"scene '{Name}': an infinite plane cannot be a light (it has no finite area to sample)");
            foreach (int moving in geometry.MovingObjects)
                if (materials[moving].isLight)
                    throw new InvalidOperationException($"scene '{Name}': '{objects[moving].Name}' is a light that moves, which is not supported (light sampling picks points on the lights at rest)");
            lights = new LightTable(geometry, materials);
            prepared = true;
        }
        return this;
    }

    public override string ToString() => Name;
}
