using System.Numerics;
using System.Runtime.CompilerServices;
using PathTracing.Acceleration;

namespace PathTracing;

/// <summary>One object of a scene: a shape and its material. Its index in <see cref="Scene.Objects"/> is its <c>objIdx</c>.</summary>
public sealed record SceneObject(Shape Shape, Material Material, string Name);

/// <summary>
/// The slides' <c>Scene</c>: objects, lights and a camera, with <see cref="Intersect"/> (the nearest
/// hit, through a BVH), <see cref="IsOccluded"/> (any hit, for shadow rays) and
/// <see cref="RandomPointOnLight"/> for Method 2. Add objects, then the first kernel built on the
/// scene calls <see cref="Prepare"/>; after that the scene is read-only and safe to share between threads.
/// </summary>
public sealed class Scene
{
    private readonly List<SceneObject> objects = new();
    private readonly object prepareLock = new();
    private volatile bool prepared;

    private Bvh bvh = null!;
    private PrimitiveInfo[] infos = [];
    private Vector3[] cornerNormals = [];
    private (Vector3 N, float d, int objIdx, int material)[] planes = [];
    private Material[] materials = [];
    // The lights: each object whose material emits is one light, however many primitives it has (a mesh, a box, a
    // disk), as in Mitsuba. Light i's primitives are lightPrimitives[lightStart[i] .. lightStart[i + 1]), with their areas
    // added up along the way in lightRunningArea (a light of one primitive never reads it).
    private int[] lightStart = [0];
    private int[] lightPrimitives = [];
    private double[] lightRunningArea = [];
    private float[] lightAreas = [];
    /// <summary>Per object, the whole area of the light it is (0 for an object that does not emit): for <see cref="LightPdf(in Ray)"/>.</summary>
    private float[] objectLightArea = [];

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
    /// -1 (the default) is no limit.
    /// A limit makes the image darker than the full solution (biased), as it does in Mitsuba.
    /// </summary>
    public int MaxDepth { get; set; } = -1;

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
    /// How many area lights the scene has (slide 22's <c>lightCount</c>): the objects whose material emits. A mesh, a box
    /// or a disk is one light, as one shape is one emitter in Mitsuba.
    /// </summary>
    public int lightCount => lightAreas.Length;

    /// <summary>
    /// Mitsuba's <c>hide_emitters</c>: the camera sees neither the lights nor the environment. Its rays pass through
    /// the lights in front of them, and those that then leave the scene see black; the lights and the environment
    /// still light everything else. The frame renderer applies it (<see cref="PastLights"/>) before a kernel gets the
    /// camera's ray.
    /// </summary>
    public bool HideEmitters { get; set; }

    /// <summary>
    /// For <see cref="HideEmitters"/>: moves a camera ray past the lights it meets before anything else (as Mitsuba
    /// skips them), and returns false when the camera sees black along it: when it then leaves the scene, or passes
    /// more lights than any real scene stacks up.
    /// </summary>
    public bool PastLights(ref Ray ray)
    {
        Prepare();
        for (int passed = 0; passed < 1000; passed++)
        {
            Ray probe = new(ray.O, ray.D, ray.t);
            Intersect(ref probe);
            if (!probe.Hit) return false;
            if (!materials[probe.objIdx].isLight) return true;
            Vector3 I = probe.I;
            float epsilon = RTTools.EpsilonAt(I);
            ray = new Ray(I + epsilon * ray.D, ray.D, ray.t - probe.t - epsilon);
        }
        return false;
    }

    /// <summary>True when an environment gives light to rays that leave the scene.</summary>
    public bool HasEnvironment => Environment != Vector3.Zero;

    /// <summary>Number of primitives (triangles, quads, spheres) in the BVH.</summary>
    public int PrimitiveCount => bvh?.Primitives.Length ?? 0;

    /// <summary>The BVH over the primitives, for tests that look at how it stores them.</summary>
    internal Bvh Accelerator => bvh;

    /// <summary>Builds the BVH and the light list. Idempotent and thread-safe; kernels call it when they are made.</summary>
    public Scene Prepare()
    {
        if (prepared) return this;
        lock (prepareLock)
        {
            if (prepared) return this;
            var sink = new PrimitiveSink();
            materials = new Material[objects.Count];
            for (int i = 0; i < objects.Count; i++)
            {
                sink.ObjIdx = i;
                sink.Material = i;
                materials[i] = objects[i].Material;
                objects[i].Shape.AppendTo(sink);
            }
            bvh = new Bvh(System.Runtime.InteropServices.CollectionsMarshal.AsSpan(sink.Primitives));
            infos = new PrimitiveInfo[bvh.Primitives.Length];
            for (int i = 0; i < infos.Length; i++) infos[i] = sink.Infos[bvh.Order[i]] with { Kind = bvh.Primitives[i].Kind };
            cornerNormals = sink.CornerNormals.ToArray();
            planes = sink.Planes.ToArray();
            foreach (var plane in planes)
                if (materials[plane.material].isLight)
                    throw new InvalidOperationException($"scene '{Name}': an infinite plane cannot be a light (it has no finite area to sample)");
            GatherLights();
            prepared = true;
        }
        return this;
    }

    /// <summary>
    /// Finds the nearest surface along <paramref name="ray"/> closer than <c>ray.t</c>: shortens <c>t</c>
    /// to it and sets <c>objIdx</c>, <c>N</c> (facing the ray) and <c>backFacing</c>. <c>objIdx</c> stays
    /// <c>-1</c> when nothing is hit (slide 21's <c>Scene.Intersect(ray)</c>).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public void Intersect(ref Ray ray)
    {
        RayCounter.Add();
        int planeHit = -1;
        for (int i = 0; i < planes.Length; i++)
        {
            float t = PlaneDistance(i, in ray);
            if (t > 0 && t < ray.t)
            {
                ray.t = t;
                planeHit = i;
            }
        }
        if (bvh.Intersect(ref ray))
        {
            ref PrimitiveInfo info = ref infos[ray.PrimIdx];
            ray.objIdx = info.ObjIdx;
            Vector3 geometric = GeometricNormal(ray.PrimIdx, ray.I);
            Vector3 shading = geometric;
            // Where the corners have normals (a smooth mesh), the side that was hit is the interpolated normal's side, as
            // in Mitsuba, whose one-sided materials and lights answer by the shading frame: near a coarse mesh's outline
            // a ray can meet a triangle's front where its interpolated normal faces away, and Mitsuba shows black there.
            if (info.CornerNormals >= 0) shading = InterpolatedNormal(info.CornerNormals, ray.u, ray.v);
            SetNormal(ref ray, shading);
        }
        else if (planeHit >= 0)
        {
            ray.objIdx = planes[planeHit].objIdx;
            ray.PrimIdx = -1;
            SetNormal(ref ray, planes[planeHit].N);
        }
    }

    /// <summary>The outward normal of primitive <paramref name="prim"/> (BVH order) at its point <paramref name="I"/>: its own plane's, or a sphere's radius.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private Vector3 GeometricNormal(int prim, Vector3 I)
    {
        ref PrimitiveInfo info = ref infos[prim];
        return info.Kind == PrimitiveKind.Sphere
            ? (info.Inward ? -1 : 1) * Vector3.Normalize(I - bvh.Primitives[prim].A)
            : info.Normal;
    }

    /// <summary>
    /// A smooth mesh triangle's normal at barycentrics (<paramref name="u"/>, <paramref name="v"/>) (the weights of its edges E1 and
    /// E2, as the intersection test gives them), interpolated from its corners' normals, which start at <paramref name="corners"/>.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private Vector3 InterpolatedNormal(int corners, float u, float v) =>
        Vector3.Normalize((1 - u - v) * cornerNormals[corners] + u * cornerNormals[corners + 1] + v * cornerNormals[corners + 2]);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void SetNormal(ref Ray ray, Vector3 shading)
    {
        // The normal the kernels see faces the ray, and backFacing says whether it had to be turned round for that.
        // Written out: Vector3.Dot compiles to dpps, whose latency is most of this method's on the machines measured.
        ray.BackFacing = shading.X * ray.D.X + shading.Y * ray.D.Y + shading.Z * ray.D.Z > 0;
        ray.N = ray.BackFacing ? -shading : shading;
    }

    /// <summary>True when something lies on the ray closer than <c>ray.t</c>: the shadow-ray test, which stops at the first hit.</summary>
    public bool IsOccluded(in Ray ray)
    {
        RayCounter.Add();
        for (int i = 0; i < planes.Length; i++)
        {
            float t = PlaneDistance(i, in ray);
            if (t > 0 && t < ray.t) return true;
        }
        return bvh.IsOccluded(ray.O, ray.D, ray.t);
    }

    /// <summary>Distance along the ray to infinite plane <paramref name="i"/>; NaN or infinite when the ray runs parallel to it.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private float PlaneDistance(int i, in Ray ray) =>
        -(Vector3.Dot(planes[i].N, ray.O) + planes[i].d) / Vector3.Dot(planes[i].N, ray.D);

    /// <summary>The material of the object a ray hit, on the side it hit: its <see cref="Material.Back"/> behind, where it has one (the ray must have hit something).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public Material GetMaterial(in Ray ray)
    {
        // The front's material first and the back's only where there is one: then the load waits for objIdx only, not
        // also for backFacing, which waits for the normal (an index by both was 3% slower on cornell's path tracer).
        Material material = materials[ray.objIdx];
        return material.Back is not null && ray.BackFacing ? material.Back : material;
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

    /// <summary>
    /// The lights (<see cref="lightCount"/>) and their areas, from the primitives in BVH order: the lights in the order of
    /// their first primitives (so that a scene whose lights are one primitive each numbers them as when each primitive
    /// was a light, and renders the same bytes), each light's primitives in that order, their areas added up in double
    /// precision (a light of a million triangles loses nothing to rounding, nor does picking among them, see
    /// <see cref="UniformDouble"/>).
    /// </summary>
    private void GatherLights()
    {
        var byObject = new List<int>?[objects.Count];
        for (int i = 0; i < infos.Length; i++)
            if (materials[infos[i].Material].isLight) (byObject[infos[i].ObjIdx] ??= []).Add(i);
        var start = new List<int> { 0 };
        var primitives = new List<int>();
        var running = new List<double>();
        var areas = new List<float>();
        objectLightArea = new float[objects.Count];
        // (an object's primitives are its own material's: Prepare gives each object the material of its own index)
        var order = Enumerable.Range(0, objects.Count).Where(o => byObject[o] != null).OrderBy(o => byObject[o]![0]);
        foreach (int o in order)
        {
            List<int> own = byObject[o]!;
            double area = 0;
            foreach (int prim in own)
            {
                area += bvh.Primitives[prim].Area;
                primitives.Add(prim);
                running.Add(area);
            }
            start.Add(primitives.Count);
            areas.Add((float)area);
            objectLightArea[o] = (float)area;
        }
        lightStart = start.ToArray();
        lightPrimitives = primitives.ToArray();
        lightRunningArea = running.ToArray();
        lightAreas = areas.ToArray();
    }

    /// <summary>
    /// Picks one of the <see cref="lightCount"/> lights uniformly at random and a point uniformly on
    /// its area (slide 22's <c>Scene.RandomPointOnLight()</c>). The pick has probability 1 / lightCount,
    /// which is why slide 22 multiplies by <c>lightCount</c>; the point has density 1 / LIGHTAREA.
    /// On a light of several primitives (a mesh, a box) the point falls on a primitive with the probability
    /// of its share of the area, then uniformly on it, so that it is uniform over the whole light; a light of
    /// one primitive (a rectangle, a sphere) takes no random number for that.
    /// Call only when <see cref="lightCount"/> is not zero.
    /// </summary>
    public LightPoint RandomPointOnLight(ref Rng rng)
    {
        int pick = rng.NextInt(lightAreas.Length);
        int first = lightStart[pick], count = lightStart[pick + 1] - first;
        int prim = lightPrimitives[count == 1 ? first : first + ByArea(first, count, UniformDouble(ref rng))];
        ref Primitive p = ref bvh.Primitives[prim];
        ref PrimitiveInfo info = ref infos[prim];
        float r1 = rng.RandomFloat(), r2 = rng.RandomFloat();
        Vector3 point, normal, shading;
        switch (p.Kind)
        {
            case PrimitiveKind.Sphere:
                float z = 1 - 2 * r1, s = MathF.Sqrt(MathF.Max(0, 1 - z * z));
                (float sinPhi, float cosPhi) = RTTools.SinCosOfTurns(r2);
                normal = new Vector3(s * cosPhi, s * sinPhi, z);
                point = p.A + MathF.Sqrt(p.RadiusSquared) * normal;
                if (info.Inward) normal = -normal;
                shading = normal;
                break;
            case PrimitiveKind.Quad:
                point = p.A + r1 * p.E1 + r2 * p.E2;
                shading = normal = info.Normal;
                break;
            default:
                float su = MathF.Sqrt(r1), u = su * (1 - r2), v = su * r2;
                point = p.A + u * p.E1 + v * p.E2;
                normal = info.Normal;
                shading = info.CornerNormals >= 0 ? InterpolatedNormal(info.CornerNormals, u, v) : normal;
                break;
        }
        return new LightPoint(point, normal, lightAreas[pick], materials[info.Material].emittance, info.ObjIdx, shading);
    }

    /// <summary>
    /// Of the <paramref name="count"/> primitives of a light from <paramref name="first"/> on, the one where
    /// <paramref name="u"/> (in [0, 1)) of the light's area falls: the first whose running area exceeds it, so that
    /// a primitive of no area is never picked.
    /// </summary>
    private int ByArea(int first, int count, double u)
    {
        double target = u * lightRunningArea[first + count - 1];
        int lo = 0, hi = count - 1;
        while (lo < hi)
        {
            int mid = (lo + hi) >>> 1;
            if (lightRunningArea[first + mid] > target) hi = mid;
            else lo = mid + 1;
        }
        return lo;
    }

    /// <summary>
    /// A uniform number in [0, 1) of 53 bits, from two draws: with the 24 of <see cref="Rng.RandomFloat"/> a light of ten
    /// million triangles would pick each of them in steps of 2^-24, up to 40% away from its share of the area.
    /// </summary>
    private static double UniformDouble(ref Rng rng) => (((ulong)rng.NextUInt() << 21) | (rng.NextUInt() >> 11)) * Math.ScaleB(1.0, -53);

    /// <summary>
    /// The density per unit solid angle, seen from <c>ray.O</c>, with which light sampling (<see cref="RandomPointOnLight"/>)
    /// picks the point <paramref name="ray"/> hit: 1 / lightCount for the light, 1 / LIGHTAREA (the whole light's) for the point on it, and
    /// dist^2 / cos_o from area to solid angle (slide 43's solid angle, turned round). 0 where the ray hit no light.
    /// A path tracer with multiple importance sampling weighs a path that found a light by itself against light sampling by it.
    /// </summary>
    public float LightPdf(in Ray ray)
    {
        if (!ray.Hit || ray.PrimIdx < 0 || !materials[infos[ray.PrimIdx].Material].isLight) return 0;
        float cos_o = MathF.Abs(Vector3.Dot(GeometricNormal(ray.PrimIdx, ray.I), ray.D));
        return LightPdf(ray.t, objectLightArea[infos[ray.PrimIdx].ObjIdx], cos_o);
    }

    /// <summary>
    /// The same density for a point of a light of whole area <paramref name="lightArea"/> at <paramref name="distance"/>, its
    /// cosine towards the viewer <paramref name="cos_o"/>: dist^2 / (lightCount LIGHTAREA cos_o). Light sampling weighs its
    /// own samples by this too, so that both ways of finding a light use one density.
    /// </summary>
    public float LightPdf(float distance, float lightArea, float cos_o) => distance * distance / (lightAreas.Length * lightArea * cos_o);

    public override string ToString() => Name;
}

/// <summary>
/// Counts rays traced on the current thread, for rays-per-second figures; and stops a kernel whose
/// recursion never ends (a path tracer without Russian roulette or a depth limit, in a closed room)
/// with an <see cref="InsufficientExecutionStackException"/> that says so, before the stack overflows:
/// an overflow ends the whole process, a window, a command or a grading run with it, where an exception
/// is reported (the window pauses with the message, the command line prints it, the grader fails the check).
/// </summary>
public static class RayCounter
{
    /// <summary>What <see cref="InsufficientExecutionStackException"/> says when a kernel's recursion is stopped.</summary>
    public const string EndlessRecursion =
        "the kernel's recursion went so deep that the stack is nearly used up: a path that never ends? (end it with Russian roulette or a depth limit)";

    /// <summary>
    /// How much deeper the stack may grow between two looks at how much of it is left: half the 64 KB the
    /// runtime keeps in reserve on 32-bit systems (128 KB on 64-bit ones).
    /// </summary>
    private const int StackStep = 32 * 1024;

    // Thread-static primitives, which the JIT reaches through the thread's static block directly (a struct
    // would be boxed there, a pointer chase more). markComplement is the bitwise complement of the stack address
    // below which the stack is looked at again: 0, the initial value, stands for the highest address, so a
    // thread's first ray looks and sets the mark.
    [ThreadStatic] private static long count;
    [ThreadStatic] private static nuint markComplement;

    /// <summary>Rays traced so far on the calling thread.</summary>
    public static long OnThisThread => count;

    internal static long Count => count;

    /// <summary>
    /// Counts one ray; and, each time the stack has grown by another <see cref="StackStep"/>, asks the
    /// runtime whether enough of it is left (a comparison per ray, a call per 32 KB of recursion).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static unsafe void Add()
    {
        count++;
        byte here;
        if ((nuint)(&here) < ~markComplement) LookAtTheStack((nuint)(&here));
    }

    [MethodImpl(MethodImplOptions.NoInlining)]
    private static void LookAtTheStack(nuint here)
    {
        // False when less is left than the runtime keeps in reserve (128 KB on 64-bit systems, 64 KB on 32-bit
        // ones). The last look was at most StackStep plus one recursion level's frames higher, so when it fails
        // at least the reserve less that is left: enough to throw and unwind. (A kernel whose every level took
        // tens of kilobytes of stack could step past the reserve; none written as the slides' are comes close.)
        if (!RuntimeHelpers.TryEnsureSufficientExecutionStack()) throw new InsufficientExecutionStackException(EndlessRecursion);
        markComplement = ~(here > StackStep ? here - StackStep : 0);
    }
}
