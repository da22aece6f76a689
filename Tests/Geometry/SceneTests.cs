using System.Numerics;

namespace PathTracing.Tests.Geometry;

/// <summary>Scene.Intersect as slide 21 uses it, and the light sampling of slide 22.</summary>
public class SceneTests
{
    private static Scene SphereAndLight(out int sphere, out int light)
    {
        var scene = new Scene("test");
        sphere = scene.Add(new Sphere(new Vector3(0, 0, -5), 1), Material.Diffuse(new Vector3(0.5f)));
        light = scene.Add(new Rectangle(new Vector3(-1, 3, -6), new Vector3(2, 0, 0), new Vector3(0, 0, 2)), Material.Light(new Vector3(4)));
        return scene.Prepare();
    }

    [Fact]
    public void Intersect_shortens_t_to_the_nearest_hit_and_sets_objIdx_and_N()
    {
        Scene scene = SphereAndLight(out int sphere, out _);
        var ray = new Ray(Vector3.Zero, -Vector3.UnitZ, 1e34f);
        scene.Intersect(ref ray);
        Assert.Equal(sphere, ray.objIdx);
        Assert.Equal(4f, ray.t, 4);
        Assert.Equal(Vector3.UnitZ, ray.N);
        Assert.False(ray.BackFacing);
    }

    [Fact]
    public void A_miss_leaves_objIdx_at_minus_one_and_a_short_ray_misses()
    {
        Scene scene = SphereAndLight(out _, out _);
        var away = new Ray(Vector3.Zero, Vector3.UnitZ);
        scene.Intersect(ref away);
        Assert.Equal(-1, away.objIdx);
        var shortRay = new Ray(Vector3.Zero, -Vector3.UnitZ, 3.9f);
        scene.Intersect(ref shortRay);
        Assert.Equal(-1, shortRay.objIdx);
        Assert.False(scene.IsOccluded(shortRay));
        Assert.True(scene.IsOccluded(new Ray(Vector3.Zero, -Vector3.UnitZ, 4.1f)));
    }

    [Fact]
    public void From_inside_a_sphere_the_hit_is_its_back_with_N_facing_the_ray()
    {
        Scene scene = SphereAndLight(out _, out _);
        var ray = new Ray(new Vector3(0, 0, -5), Vector3.UnitX);
        scene.Intersect(ref ray);
        Assert.True(ray.BackFacing);
        Assert.Equal(-Vector3.UnitX, ray.N);
        Assert.Equal(1f, ray.t, 5);
    }

    /// <summary>
    /// On a smooth mesh the side a ray meets is its interpolated normal's, as Mitsuba's shading frame decides it: a ray
    /// meeting a triangle's front (by its winding, +z) where the vertex normals lean so far that they face away from it is
    /// at the back, and a one-sided light shows nothing there; one meeting the triangle's back where they face it is at the front.
    /// </summary>
    [Fact]
    public void On_a_smooth_mesh_the_interpolated_normal_decides_which_side_was_hit()
    {
        Vector3 n = Vector3.Normalize(new Vector3(1, 0, 0.2f));
        var mesh = new Mesh([new(-1, -1, 0), new(1, -1, 0), new(0, 1, 0)], [0, 1, 2], [n, n, n]);
        var scene = new Scene("leaning normals");
        int light = scene.Add(mesh, Material.Light(new Vector3(3)));
        scene.Prepare();
        foreach ((Vector3 origin, bool back) in new[] { (new Vector3(-1, 0, 1), true), (new Vector3(1, 0, 1), false), (new Vector3(1, 0, -1), false) })
        {
            var ray = new Ray(origin, Vector3.Normalize(-origin));
            scene.Intersect(ref ray);
            Assert.Equal(light, ray.objIdx);
            Assert.Equal(back, ray.BackFacing);
            Assert.True(Vector3.Distance(back ? -n : n, ray.N) < 1e-5f, $"N {ray.N} is the interpolated normal, turned to face the ray");
            Assert.Equal(back ? Vector3.Zero : new Vector3(3), scene.Emittance(ray));
        }
    }

    [Fact]
    public void An_infinite_plane_is_hit_from_either_side_and_missed_by_parallel_rays()
    {
        var scene = new Scene("plane");
        int floor = scene.Add(new Plane(Vector3.UnitY, 1), Material.Diffuse(new Vector3(0.5f)));
        scene.Prepare();
        var down = new Ray(new Vector3(3, 2, -7), -Vector3.UnitY);
        scene.Intersect(ref down);
        Assert.Equal(floor, down.objIdx);
        Assert.Equal(3f, down.t, 5);
        Assert.False(down.BackFacing);
        var up = new Ray(new Vector3(0, -4, 0), Vector3.UnitY);
        scene.Intersect(ref up);
        Assert.True(up.BackFacing);
        Assert.Equal(3f, up.t, 5);
        var parallel = new Ray(new Vector3(0, 2, 0), Vector3.UnitX);
        scene.Intersect(ref parallel);
        Assert.Equal(-1, parallel.objIdx);
        Assert.True(scene.IsOccluded(new Ray(new Vector3(0, 2, 0), -Vector3.UnitY, 3.5f)));
        Assert.False(scene.IsOccluded(new Ray(new Vector3(0, 2, 0), -Vector3.UnitY, 2.5f)));
        Assert.False(scene.IsOccluded(parallel with { t = 100 }));
    }

    [Fact]
    public void A_light_emits_only_from_its_front()
    {
        Scene scene = SphereAndLight(out _, out int light);
        var up = new Ray(new Vector3(0, 0, -5.5f) + new Vector3(0, 1.5f, 0), Vector3.UnitY);
        scene.Intersect(ref up);
        Assert.Equal(light, up.objIdx);
        Assert.Equal(new Vector3(4), scene.Emittance(up));
        var down = new Ray(new Vector3(0, 5, -5.5f), -Vector3.UnitY);
        scene.Intersect(ref down);
        Assert.Equal(light, down.objIdx);
        Assert.Equal(Vector3.Zero, scene.Emittance(down));
    }

    [Fact]
    public void RandomPointOnLight_is_uniform_over_the_lights_area()
    {
        Scene scene = SphereAndLight(out _, out int light);
        Assert.Equal(1, scene.lightCount);
        var rng = new Rng(8UL);
        const int n = 40_000;
        var counts = new int[4];
        for (int i = 0; i < n; i++)
        {
            LightPoint q = scene.RandomPointOnLight(ref rng);
            Assert.Equal(light, q.objIdx);
            Assert.Equal(4f, q.LIGHTAREA, 5);
            Assert.Equal(-Vector3.UnitY, q.lightNormal);
            Assert.Equal(3f, q.P.Y, 5);
            Assert.InRange(q.P.X, -1f, 1f);
            Assert.InRange(q.P.Z, -6f, -4f);
            counts[(q.P.X < 0 ? 0 : 1) + (q.P.Z < -5 ? 0 : 2)]++;
        }
        // Each quarter holds a quarter of the points: binomial standard deviation sqrt(n * 3/16); 5 of them.
        foreach (int c in counts) Assert.InRange(c, n / 4 - 5 * Math.Sqrt(n * 3.0 / 16), n / 4 + 5 * Math.Sqrt(n * 3.0 / 16));
    }

    /// <summary>
    /// A mesh is one light, as one shape is one emitter in Mitsuba, and its points are uniform over its whole area: a
    /// square light beside a mesh of two triangles of areas 0.5 and 1.5 gives <c>lightCount</c> 2, the mesh's points
    /// have LIGHTAREA 2 and fall on the larger triangle three times in four (a binomial count within 5 standard
    /// deviations), and the density a ray that meets the mesh reports (<see cref="Scene.LightPdf(in Ray)"/>) is that of the whole.
    /// Picking each triangle as a light of its own, as before, gave lightCount 3 and the triangles half the points each.
    /// </summary>
    [Fact]
    public void A_mesh_is_one_light_sampled_over_its_whole_area()
    {
        var scene = new Scene("mesh light");
        scene.Add(new Rectangle(new Vector3(5, 0, 0), Vector3.UnitX, Vector3.UnitY), Material.Light(Vector3.One));
        // two triangles in z = 0 facing +z: (0,0)-(1,0)-(0,1), area 0.5, and (1,0)-(1,3)-(0,1), area 1.5
        int mesh = scene.Add(new Mesh([Vector3.Zero, Vector3.UnitX, Vector3.UnitY, new Vector3(1, 3, 0)], [0, 1, 2, 1, 3, 2]), Material.Light(Vector3.One));
        scene.Prepare();
        Assert.Equal(2, scene.lightCount);
        var rng = new Rng(10UL);
        const int n = 40_000;
        int onMesh = 0, onLarger = 0;
        for (int i = 0; i < n; i++)
        {
            LightPoint q = scene.RandomPointOnLight(ref rng);
            if (q.objIdx != mesh) continue;
            onMesh++;
            Assert.Equal(2f, q.LIGHTAREA, 5);
            if (q.P.X + q.P.Y > 1) onLarger++;
        }
        Assert.InRange(onMesh, n / 2 - 5 * Math.Sqrt(n / 4.0), n / 2 + 5 * Math.Sqrt(n / 4.0));
        Assert.InRange(onLarger, 0.75 * onMesh - 5 * Math.Sqrt(onMesh * 3 / 16.0), 0.75 * onMesh + 5 * Math.Sqrt(onMesh * 3 / 16.0));
        // A ray straight down the z axis onto the small triangle, from a distance of 2: dist^2 / (lightCount * area * cos) = 4 / (2 * 2 * 1).
        var ray = new Ray(new Vector3(0.2f, 0.2f, 2), -Vector3.UnitZ);
        scene.Intersect(ref ray);
        Assert.Equal(mesh, ray.objIdx);
        Assert.Equal(1f, scene.LightPdf(ray), 5);
    }

    [Fact]
    public void Triangle_lights_are_sampled_uniformly()
    {
        var scene = new Scene("triangle light");
        scene.Add(new Triangle(Vector3.Zero, Vector3.UnitX, Vector3.UnitY), Material.Light(Vector3.One));
        scene.Prepare();
        var rng = new Rng(9UL);
        const int n = 40_000;
        int nearCorner = 0;
        Vector3 sum = Vector3.Zero;
        for (int i = 0; i < n; i++)
        {
            LightPoint q = scene.RandomPointOnLight(ref rng);
            Assert.True(q.P.X >= -1e-6f && q.P.Y >= -1e-6f && q.P.X + q.P.Y <= 1 + 1e-6f, $"{q.P} is outside the triangle");
            Assert.Equal(0.5f, q.LIGHTAREA, 6);
            if (q.P.X + q.P.Y < 0.5f) nearCorner++;
            sum += q.P;
        }
        // The triangle's corner part with x + y < 1/2 has a quarter of its area; the mean point is the centroid.
        Assert.InRange(nearCorner, n / 4 - 5 * Math.Sqrt(n * 3.0 / 16), n / 4 + 5 * Math.Sqrt(n * 3.0 / 16));
        Assert.True(Vector3.Distance(sum / n, new Vector3(1 / 3f, 1 / 3f, 0)) < 0.01f);
    }

    [Fact]
    public void Invalid_materials_and_shapes_are_refused_when_added_or_built()
    {
        var scene = new Scene("bad");
        Assert.Throws<ArgumentException>(() => scene.Add(new Sphere(Vector3.Zero, 1), new Material { albedo = new Vector3(float.NaN) }));
        Assert.Throws<ArgumentException>(() => scene.Add(new Sphere(Vector3.Zero, 1), new Material { Reflectivity = 0.7f, Refractivity = 0.7f }));
        scene.Add(new Sphere(Vector3.Zero, -1), Material.Diffuse(Vector3.One));
        Assert.Throws<ArgumentException>(() => scene.Prepare());
    }
}
