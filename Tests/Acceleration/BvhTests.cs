using System.Numerics;
using PathTracing.Acceleration;
using Xunit;

namespace PathTracing.Tests.Acceleration;

/// <summary>
/// The BVH is an acceleration only: through <see cref="Scene.Intersect"/> and <see cref="Scene.IsOccluded"/>
/// it must find exactly what a loop over every primitive finds (the same distance, bit for bit, and the same
/// object), on random triangle soups, spheres and parallelograms, for many seeds and rays of every kind:
/// from inside and outside, axis-aligned, and with finite lengths.
/// </summary>
public sealed class BvhTests
{
    /// <summary>One random shape of the scene and the primitive the brute force tests it as.</summary>
    private readonly record struct Item(Shape Shape, Primitive Primitive);

    private static Item RandomItem(ref Rng rng, int kind, float size)
    {
        Vector3 center = P(ref rng);
        switch (kind)
        {
            case 0:
                Vector3 a = center + size * P(ref rng), b = center + size * P(ref rng), c = center + size * P(ref rng);
                return new Item(new Triangle(a, b, c), Primitive.Triangle(a, b, c));
            case 1:
                float r = size * (0.05f + rng.RandomFloat());
                return new Item(new Sphere(center, r), Primitive.Sphere(center, r));
            default:
                Vector3 u = size * P(ref rng), v = size * P(ref rng);
                return new Item(new Rectangle(center, u, v), Primitive.Quad(center, u, v));
        }
    }

    private static Vector3 P(ref Rng rng) => new(2 * rng.RandomFloat() - 1, 2 * rng.RandomFloat() - 1, 2 * rng.RandomFloat() - 1);

    /// <summary>A random scene of one seed: its kind mix and size vary with the seed, so some are soups of slivers and some of big overlapping shapes.</summary>
    private static (Scene Scene, Item[] Items) RandomScene(uint seed)
    {
        var rng = new Rng(seed);
        int count = 1 + rng.NextInt(seed % 5 == 0 ? 2000 : 300);
        int mix = rng.NextInt(4); // 0-2: only that kind; 3: all kinds
        float size = seed % 3 == 0 ? 0.05f : seed % 3 == 1 ? 0.3f : 1f;
        var items = new List<Item>();
        while (items.Count < count)
        {
            Item item = RandomItem(ref rng, mix < 3 ? mix : rng.NextInt(3), size);
            try
            {
                item.Shape.Validate();
            }
            catch (ArgumentException)
            {
                continue; // a degenerate random triangle; the scene would refuse it
            }
            items.Add(item);
            // Exact copies make coincident centroids, which the builder must still split.
            if (seed % 7 == 0 && rng.NextInt(4) == 0 && items.Count < count) items.Add(item);
        }
        var scene = new Scene($"random {seed}");
        foreach (Item item in items) scene.Add(item.Shape, Material.Diffuse(Vector3.One));
        return (scene.Prepare(), items.ToArray());
    }

    private static Ray RandomRay(ref Rng rng)
    {
        Vector3 O = new(3 * rng.RandomFloat() - 1.5f, 3 * rng.RandomFloat() - 1.5f, 3 * rng.RandomFloat() - 1.5f);
        Vector3 D;
        int kind = rng.NextInt(10);
        if (kind == 0)
        {
            D = Vector3.Zero;
            D[rng.NextInt(3)] = rng.NextInt(2) == 0 ? 1 : -1; // axis-aligned: two zero components
        }
        else
        {
            float z = 1 - 2 * rng.RandomFloat(), phi = 2 * MathF.PI * rng.RandomFloat(), s = MathF.Sqrt(1 - z * z);
            D = new Vector3(s * MathF.Cos(phi), s * MathF.Sin(phi), z);
            if (kind == 1) D[rng.NextInt(3)] = 0; // one zero component
            D = Vector3.Normalize(D);
        }
        float t = rng.NextInt(4) == 0 ? 0.1f + 2 * rng.RandomFloat() : Ray.NoLimit;
        return new Ray(O, D, t);
    }

    /// <summary>The nearest hit by testing every primitive: its distance and every object at exactly that distance.</summary>
    private static (float T, List<int> Objects) BruteForce(IReadOnlyList<(int ObjIdx, Primitive Primitive)> items, in Ray ray)
    {
        float best = ray.t;
        var at = new List<int>();
        foreach ((int objIdx, Primitive primitive) in items)
        {
            float t = primitive.Intersect(ray.O, ray.D, ray.t, out _, out _);
            if (t < best)
            {
                best = t;
                at.Clear();
            }
            if (t == best && t < ray.t) at.Add(objIdx);
        }
        return (best, at);
    }

    /// <summary>The random scene's objects as the brute force tests them: each shape's index in the scene and its primitive.</summary>
    private static (int ObjIdx, Primitive Primitive)[] Numbered(Item[] items) => items.Select((item, i) => (i, item.Primitive)).ToArray();

    /// <summary>
    /// Traces <paramref name="ray"/> through the scene and asserts that it finds what the brute force finds: nothing, or
    /// a hit at the same distance on one of the objects there. Returns those objects (none on a miss).
    /// </summary>
    private static List<int> AssertFindsWhatALoopFinds(Scene scene, IReadOnlyList<(int ObjIdx, Primitive Primitive)> items, Ray ray, string what) =>
        AssertFindsWhatALoopFinds(scene, items, ray, what, out _);

    private static List<int> AssertFindsWhatALoopFinds(Scene scene, IReadOnlyList<(int ObjIdx, Primitive Primitive)> items, Ray ray, string what, out Ray traced)
    {
        (float t, List<int> objects) = BruteForce(items, ray);
        traced = ray;
        scene.Intersect(ref traced);
        if (objects.Count == 0)
        {
            Assert.False(traced.Hit, $"{what}: the BVH hit object {traced.objIdx} at {traced.t}; brute force hits nothing");
            return objects;
        }
        Assert.True(traced.Hit, $"{what}: the BVH missed object {objects[0]} at {t}");
        Assert.True(traced.t == t, $"{what}: the BVH hit object {traced.objIdx} at {traced.t}; brute force object {objects[0]} at {t}");
        Assert.Contains(traced.objIdx, objects);
        return objects;
    }

    [Fact]
    public void Nearest_hits_are_exactly_those_of_a_loop_over_all_primitives()
    {
        int hits = 0, rays = 0;
        for (uint seed = 1; seed <= 150; seed++)
        {
            (Scene scene, Item[] items) = RandomScene(seed);
            var numbered = Numbered(items);
            var rng = new Rng(seed * 7919u);
            for (int r = 0; r < 200; r++, rays++)
            {
                Ray ray = RandomRay(ref rng);
                if (AssertFindsWhatALoopFinds(scene, numbered, ray, $"seed {seed}, ray {r} ({ray.O} -> {ray.D}, t {ray.t})").Count > 0) hits++;
            }
        }
        Assert.True(hits > rays / 4, $"only {hits} of {rays} rays hit anything");
    }

    [Fact]
    public void Shadow_rays_are_occluded_exactly_when_a_loop_finds_a_hit_nearer_than_their_length()
    {
        int occluded = 0, rays = 0;
        for (uint seed = 1; seed <= 150; seed++)
        {
            (Scene scene, Item[] items) = RandomScene(seed);
            var numbered = Numbered(items);
            var rng = new Rng(seed * 104729u);
            for (int r = 0; r < 200; r++, rays++)
            {
                Ray ray = RandomRay(ref rng);
                (float t, List<int> objects) = BruteForce(numbered, ray);
                string what = $"seed {seed}, ray {r} ({ray.O} -> {ray.D}, t {ray.t})";
                Assert.True(scene.IsOccluded(ray) == objects.Count > 0, $"{what}: IsOccluded {scene.IsOccluded(ray)}, brute force {objects.Count > 0}");
                if (objects.Count == 0) continue;
                occluded++;
                // The nearest hit itself is not nearer than its own distance; just beyond it, it is.
                Ray upTo = new(ray.O, ray.D, t);
                Assert.False(scene.IsOccluded(upTo), $"{what}: occluded before the nearest hit at {t}");
                Ray beyond = new(ray.O, ray.D, MathF.BitIncrement(t));
                Assert.True(scene.IsOccluded(beyond), $"{what}: not occluded just past the nearest hit at {t}");
            }
        }
        Assert.True(occluded > rays / 4, $"only {occluded} of {rays} rays were occluded");
    }

    /// <summary>
    /// Meshes among spheres and rectangles: the meshes' triangles share corners, so the BVH stores them in indexed
    /// leaves where the processor has AVX-512 (see <see cref="IndexedLeaf"/>), and <see cref="Scene.Intersect"/> must still
    /// name the object a loop over every primitive finds, at the same distance, through the leaves' own order.
    /// </summary>
    [Fact]
    public void Scenes_with_meshes_find_the_objects_a_loop_finds()
    {
        int hits = 0, meshHits = 0, normalsChecked = 0, rays = 0;
        for (uint seed = 1; seed <= 12; seed++)
        {
            var rng = new Rng(seed * 31337u);
            var scene = new Scene($"meshes {seed}");
            var items = new List<(int ObjIdx, Primitive Primitive)>();
            // Per item of a mesh, its triangle's corner normals (none for face normals); absent for the other shapes.
            var triangles = new Dictionary<int, Vector3[]?>();
            var meshObjects = new HashSet<int>();
            for (int m = 0; m < 3; m++)
            {
                Mesh mesh = BumpyMesh(ref rng, 8 + rng.NextInt(20), faceNormals: m == 2);
                int objIdx = scene.Add(mesh, Material.Diffuse(Vector3.One));
                meshObjects.Add(objIdx);
                for (int t = 0; t < mesh.TriangleCount; t++)
                {
                    int[] corner = [mesh.Indices[3 * t], mesh.Indices[3 * t + 1], mesh.Indices[3 * t + 2]];
                    triangles[items.Count] = mesh.FaceNormals ? null : corner.Select(i => mesh.Normals![i]).ToArray();
                    items.Add((objIdx, Primitive.Triangle(mesh.Positions[corner[0]], mesh.Positions[corner[1]], mesh.Positions[corner[2]])));
                }
            }
            for (int i = 0; i < 60; i++)
            {
                Item item = RandomItem(ref rng, 1 + i % 2, 0.2f);
                items.Add((scene.Add(item.Shape, Material.Diffuse(Vector3.One)), item.Primitive));
            }
            scene.Prepare();
            if (IndexedLeaf.IsSupported)
                Assert.True(scene.Accelerator.IndexedLeafCount > 0, $"seed {seed}: the meshes got no indexed leaves");
            for (int r = 0; r < 400; r++, rays++)
            {
                Ray ray = RandomRay(ref rng);
                string what = $"seed {seed}, ray {r} ({ray.O} -> {ray.D}, t {ray.t})";
                List<int> objects = AssertFindsWhatALoopFinds(scene, items, ray, what, out Ray traced);
                if (objects.Count == 0) continue;
                hits++;
                if (!meshObjects.Contains(objects[0])) continue;
                meshHits++;
                // Where one mesh triangle alone is nearest, the scene reports its normal, from the hit's u, v: a hit on
                // another triangle of the same mesh (a wrong index in the leaf order) names the right object, not this.
                int[] nearest = Enumerable.Range(0, items.Count).Where(i => items[i].Primitive.Intersect(ray.O, ray.D, ray.t, out _, out _) == traced.t).ToArray();
                if (nearest.Length != 1 || !triangles.TryGetValue(nearest[0], out Vector3[]? corners)) continue;
                Assert.True(traced.N == ExpectedNormal(items[nearest[0]].Primitive, corners, ray), $"{what}: normal {traced.N}, the triangle's is {ExpectedNormal(items[nearest[0]].Primitive, corners, ray)}");
                normalsChecked++;
            }
        }
        // 615 and 981 of the 4,800 rays with these seeds: enough that every mesh is met often.
        Assert.True(meshHits > rays / 10 && hits > rays / 6, $"{meshHits} of {rays} rays hit a mesh and {hits} anything");
        // All 615 with these seeds (a ray meets a shared edge or corner exactly only by rare chance); nine in ten must be checked.
        Assert.True(normalsChecked > meshHits * 9 / 10, $"only {normalsChecked} of {meshHits} mesh hits had one nearest triangle");
    }

    /// <summary>
    /// The normal <see cref="Scene.Intersect"/> reports for a hit on a mesh triangle, with its arithmetic: the corner normals
    /// interpolated at the hit's u, v (the flat normal without them), turned to face the ray.
    /// </summary>
    private static Vector3 ExpectedNormal(in Primitive triangle, Vector3[]? corners, in Ray ray)
    {
        triangle.Intersect(ray.O, ray.D, ray.t, out float u, out float v);
        Vector3 flat = Vector3.Cross(triangle.E1, triangle.E2);
        flat /= flat.Length();
        Vector3 shading = corners is null ? flat : Vector3.Normalize((1 - u - v) * corners[0] + u * corners[1] + v * corners[2]);
        return shading.X * ray.D.X + shading.Y * ray.D.Y + shading.Z * ray.D.Z > 0 ? -shading : shading;
    }

    /// <summary>A random bumpy grid of <paramref name="n"/> by <paramref name="n"/> quads, two triangles each, turned and placed at random in the unit cube, with a normal per vertex.</summary>
    private static Mesh BumpyMesh(ref Rng rng, int n, bool faceNormals)
    {
        Vector3 origin = P(ref rng), u = 1.5f * Vector3.Normalize(P(ref rng)), w = Vector3.Normalize(P(ref rng));
        Vector3 v = 1.5f * Vector3.Normalize(Vector3.Cross(w, u)), up = Vector3.Normalize(Vector3.Cross(u, v));
        var positions = new Vector3[(n + 1) * (n + 1)];
        var normals = new Vector3[positions.Length];
        for (int i = 0; i <= n; i++)
        {
            for (int j = 0; j <= n; j++)
            {
                float height = 0.05f * MathF.Sin(7f * i / n) * MathF.Cos(5f * j / n) + 0.002f * rng.RandomFloat();
                positions[i * (n + 1) + j] = origin + (i / (float)n - 0.5f) * u + (j / (float)n - 0.5f) * v + height * up;
                normals[i * (n + 1) + j] = Vector3.Normalize(up + 0.2f * P(ref rng));
            }
        }
        var indices = new List<int>();
        for (int i = 0; i < n; i++)
        {
            for (int j = 0; j < n; j++)
            {
                int a = i * (n + 1) + j, b = a + 1, c = a + n + 1, d = c + 1;
                indices.AddRange([a, c, b, b, c, d]);
            }
        }
        return new Mesh(positions, indices, normals, faceNormals);
    }

    [Fact]
    public void The_tree_keeps_every_primitive_once_and_each_node_bounds_its_primitives()
    {
        for (uint seed = 1; seed <= 40; seed++)
        {
            (_, Item[] items) = RandomScene(seed);
            var bvh = new Bvh(items.Select(i => i.Primitive).ToArray());
            Assert.Equal(Enumerable.Range(0, items.Length), bvh.Order.Order());
            Assert.True(bvh.Depth < Bvh.StackSize - 1);
            var seen = new int[items.Length];
            Check(bvh, 0, seen);
            Assert.All(seen, count => Assert.Equal(1, count));
        }
    }

    private static void Check(Bvh bvh, int nodeIndex, int[] seen)
    {
        BvhNode node = bvh.Nodes[nodeIndex];
        if (node.IsLeaf)
        {
            for (int i = node.LeftFirst; i < node.LeftFirst + node.Count; i++)
            {
                seen[bvh.Order[i]]++;
                bvh.Primitives[i].Bounds(out Vector3 min, out Vector3 max);
                Assert.True(Vector3.Min(min, node.Min) == node.Min && Vector3.Max(max, node.Max) == node.Max, $"node {nodeIndex} does not bound primitive {i}");
            }
            return;
        }
        foreach (int child in new[] { node.LeftFirst, node.LeftFirst + 1 })
        {
            BvhNode c = bvh.Nodes[child];
            Assert.True(Vector3.Min(c.Min, node.Min) == node.Min && Vector3.Max(c.Max, node.Max) == node.Max, $"node {nodeIndex} does not bound child {child}");
            Check(bvh, child, seen);
        }
    }
}
