using System.Numerics;
using PathTracing.Imaging;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Scenes.BuiltIn;

namespace PathTracing.Tests.Kernels;

/// <summary>
/// The path tracer with next event estimation and multiple importance sampling (<see cref="NextEventPathTracer"/>) gives
/// the plain path tracer's image, with far less noise. Its agreement with Mitsuba's references is in <see cref="ReferenceTests"/>.
/// </summary>
public class NextEventTests(ITestOutputHelper output)
{
    /// <summary>
    /// The iterative path tracer (4096 spp) and this one (1024 spp) agree: |z| &lt; 5 for each of 64 blocks of the green
    /// channel (with a correct kernel the largest of 64 |z| passes 5 with probability under 1e-4). The scenes: <c>mixed</c>
    /// has every kind of light, a large dim rectangle just above the floor (the bounce finds it better than light sampling),
    /// a small bright sphere (light sampling finds it better), a glowing tetrahedron of unequal faces (a mesh light: one light,
    /// its faces picked by their area), a mirror and a glass ball (lights seen in them count in full) and a uniform sky
    /// (found only by bounces); <c>sphere</c> and <c>mesh</c> have one large light of that kind close to the floor, where
    /// both strategies count, so that a wrong density of either shifts their weights. The others each have light that only
    /// one way finds, or that must not be found: <c>glass</c> a lamp inside a glass ball and <c>mirror</c> a light that shines
    /// on the floor only by a mirror (the bounce finds both alone, after glass or a mirror, so it must count in full there);
    /// <c>back</c> a one-sided surface whose back the camera sees and the light shines on (it must stay black: no light sample
    /// there); <c>smooth</c> a light of two triangles whose corner normals lean 45 degrees (which side emits is the
    /// interpolated normal's, for light sampling as for a ray that meets it); <c>sliver</c> a light that is one triangle of
    /// edges 1.5e-10 beside a square light, under a sky (light sampling picks the sliver half the time, at a density near 1e20
    /// per steradian: the weights must not overflow, or the whole sample is lost); <c>glossy</c> rough metals (slide 11) that show
    /// a large light close by and a small bright one: a polished ball (alpha 0.05, where the bounce wins), a rough panel (0.5,
    /// where light sampling wins) and a one-sided metal seen from behind (black), under a sky.
    /// </summary>
    [Theory]
    [InlineData("mixed")]
    [InlineData("sphere")]
    [InlineData("mesh")]
    [InlineData("glass")]
    [InlineData("mirror")]
    [InlineData("back")]
    [InlineData("smooth")]
    [InlineData("sliver")]
    [InlineData("glossy")]
    public void Agrees_with_the_path_tracer_where_each_strategy_wins(string lights)
    {
        AgreesWithThePathTracer(new NextEventPathTracer(Lit(lights)), lights, "next event estimation");
    }

    /// <summary>
    /// Next event estimation without MIS (<see cref="NextEventNoMisPathTracer"/>) passes the same comparison on the same scenes: a
    /// light found by a diffuse bounce is left out, since the light sample counted it, and one found after the camera, a mirror or
    /// glass counts in full; the sky always does.
    /// </summary>
    [Theory]
    [InlineData("mixed")]
    [InlineData("sphere")]
    [InlineData("mesh")]
    [InlineData("glass")]
    [InlineData("mirror")]
    [InlineData("back")]
    [InlineData("smooth")]
    [InlineData("sliver")]
    [InlineData("glossy")]
    public void Without_MIS_it_agrees_with_the_path_tracer_too(string lights)
    {
        AgreesWithThePathTracer(new NextEventNoMisPathTracer(Lit(lights)), lights, "next event estimation without MIS");
    }

    /// <summary>The comparison both theories make: no 8x8 block more than 5 standard errors from the iterative path tracer's, on a lit scene.</summary>
    private void AgreesWithThePathTracer(IKernel kernel, string lights, string what)
    {
        double worst = Compare(kernel, out Accumulator image);
        output.WriteLine($"{lights}: largest block |z| between the iterative path tracer and {what}: {worst:F2}, mean {image.MeanRadiance():F3}");
        Assert.True(worst < 5, $"a block differs by {worst:F1} standard errors");
        Assert.True(image.MeanRadiance() > 0.03, "the scene is lit");
    }

    /// <summary>Without the weights (both strategies in full) the same comparison fails.</summary>
    [Fact]
    public void Without_its_weights_it_disagrees_with_the_path_tracer()
    {
        double broken = Compare(new NextEventWithoutMis(Lit("mixed")), out _);
        output.WriteLine($"largest block |z| without the weights: {broken:F2}");
        Assert.True(broken > 5, $"counting lights twice gives a largest block |z| of only {broken:F1}");
    }

    /// <summary>
    /// <see cref="Scene.LightPdf(in Ray)"/> is the density of next event estimation's light sampling
    /// (<see cref="Scene.RandomPointOnLight(Vector3, ref Rng)"/>), measured two ways from a point among the lights of the
    /// <c>mixed</c> scene (a rectangle, a sphere, four triangles of a mesh, and a mirror and a glass ball in the way): the solid
    /// angle of the lights' fronts in sight is 4 pi times the share of uniform directions that meet one, and it is also the mean
    /// over light samples of 1 / LightPdf for each sampled point in sight (each has density LightPdf, so each stands for that
    /// much solid angle). Both estimates are bounded, so their standard errors hold; |z| &lt; 4 at 2^20 samples each (a
    /// correct density fails it with probability 6e-5). The density the light sample is divided by,
    /// <see cref="Scene.LightPdf(Vector3, in LightPoint, float, float)"/>, is the same number. Measured: z 0.96; with the bounce given the area density for a sphere light, the two densities differ at the first sample that meets the sphere.
    /// </summary>
    [Fact]
    public void LightPdf_is_the_density_with_which_light_sampling_picks_a_direction()
    {
        Scene scene = Lit("mixed").Prepare();
        Vector3 x = new(0.1f, 1.2f, 0.2f);
        var rng = new Rng(11);
        const int n = 1 << 20;
        int hits = 0;
        for (int i = 0; i < n; i++)
        {
            var ray = new Ray(x, RTTools.UniformSphere(ref rng));
            scene.Intersect(ref ray);
            if (ray.Hit && scene.GetMaterial(ray).isLight && !ray.BackFacing) hits++;
        }
        double share = (double)hits / n;
        double byDirections = 4 * Math.PI * share, directionsError = 4 * Math.PI * Math.Sqrt(share * (1 - share) / n);
        double sum = 0, sumOfSquares = 0;
        for (int i = 0; i < n; i++)
        {
            LightPoint light = scene.RandomPointOnLight(x, ref rng);
            Vector3 L = light.P - x;
            float dist = L.Length();
            L /= dist;
            float cos_o = light.Cosine(-L);
            if (cos_o <= 0) continue;
            var ray = new Ray(x, L, dist * 1.001f);
            scene.Intersect(ref ray);
            if (ray.objIdx != light.objIdx || ray.t < dist * 0.999f) continue; // something is in the way
            Assert.Equal(scene.LightPdf(ray), scene.LightPdf(x, light, dist, cos_o), 1e-3f * scene.LightPdf(ray));
            double solidAngle = 1 / scene.LightPdf(ray);
            sum += solidAngle;
            sumOfSquares += solidAngle * solidAngle;
        }
        double bySampling = sum / n, samplingError = Math.Sqrt((sumOfSquares / n - bySampling * bySampling) / n);
        double z = (bySampling - byDirections) / Math.Sqrt(directionsError * directionsError + samplingError * samplingError);
        output.WriteLine($"solid angle of the lights in sight: {byDirections:F5} +- {directionsError:F5} by directions, {bySampling:F5} +- {samplingError:F5} by light sampling, z {z:F2}");
        Assert.True(Math.Abs(z) < 4, $"light sampling's density disagrees with the solid angle it covers: z = {z:F2}");
        Assert.True(byDirections > 0.05, "the point sees the lights");
    }

    private static double Compare(IKernel kernel, out Accumulator image)
    {
        const int size = 32;
        Accumulator paths = FrameRenderer.Render(new IterativePathTracer(kernel.Scene), kernel.Scene.Camera, size, size, 4096, seed: 7);
        image = FrameRenderer.Render(kernel, kernel.Scene.Camera, size, size, 1024, seed: 8);
        return ConvergenceTests.LargestBlockZ(paths, image);
    }

    /// <summary>
    /// The point of the kernel: at equal samples per pixel on cornell its mean squared error against Mitsuba's converged
    /// path-traced image, over the pixels that do not see the light, is a fraction of the plain path tracer's. Measured:
    /// the plain one's error is about 366 times this one's at 16 spp with these seeds (200 before it played the roulette by
    /// throughput); the assertion asks for 50, so only a real loss of the advantage fails it.
    /// </summary>
    [Fact]
    public void Has_far_lower_error_than_the_path_tracer_at_equal_samples()
    {
        Scene scene = Cornell.Create();
        double ratio = ConvergenceTests.SquaredErrorRatio(new PathTracer(scene), new NextEventPathTracer(scene), "cbox-boxes.path.pfm", 16);
        output.WriteLine($"mean squared error path tracer / next event estimation on cornell at 16 spp: {ratio:F1}");
        Assert.True(ratio > 50, $"the path tracer's squared error is only {ratio:F1} times next event estimation's");
    }

    internal static Scene Lit(string lights)
    {
        var scene = new Scene(lights + " lights")
        {
            Camera = new Camera(new Vector3(0, 3, 3), new Vector3(0, 0, 0), Vector3.UnitY, 50),
        };
        scene.Add(new Rectangle(new Vector3(-2, 0, 2), new Vector3(4, 0, 0), new Vector3(0, 0, -4)), Material.Diffuse(new Vector3(0.7f)));
        Vector3[] corners = [new(-1.2f, 0.3f, -1.2f), new(-0.4f, 0.3f, -1.1f), new(-0.9f, 0.3f, -0.5f), new(-0.85f, 0.8f, -0.95f)];
        var tetrahedron = new Mesh(corners, [0, 1, 2, 0, 3, 1, 1, 3, 2, 2, 3, 0]);
        switch (lights)
        {
            case "sphere":
                scene.Add(new Sphere(new Vector3(0.2f, 0.55f, -0.3f), 0.45f), Material.Light(new Vector3(1.5f, 1.5f, 1)));
                break;
            case "mesh":
                scene.Add(tetrahedron.Transformed(Matrix4x4.CreateScale(1.5f) * Matrix4x4.CreateTranslation(1.2f, -0.3f, 1)), Material.Light(new Vector3(2, 1, 1)));
                break;
            case "glass":
                scene.Add(new Sphere(new Vector3(0, 0.6f, 0), 0.15f), Material.Light(new Vector3(20, 20, 15)));
                scene.Add(new Sphere(new Vector3(0, 0.6f, 0), 0.4f), Material.Glass());
                break;
            case "mirror":
                // a light facing up (Cross(z, x) = +y) under a mirror ceiling over the far half (Cross(x, z) = -y), out of the camera's way
                scene.Add(new Rectangle(new Vector3(-0.4f, 0.8f, -0.4f), new Vector3(0, 0, 0.8f), new Vector3(0.8f, 0, 0)), Material.Light(new Vector3(4)));
                scene.Add(new Rectangle(new Vector3(-2, 1.6f, -2), new Vector3(4, 0, 0), new Vector3(0, 0, 2)), Material.Mirror(new Vector3(0.9f)));
                break;
            case "back":
                // a light facing down over a one-sided square whose front faces down too: the camera and the light see its back
                scene.Add(new Rectangle(new Vector3(-0.6f, 1.2f, -0.6f), new Vector3(1.2f, 0, 0), new Vector3(0, 0, 1.2f)), Material.Light(new Vector3(3)));
                scene.Add(new Rectangle(new Vector3(-0.5f, 0.5f, -0.5f), new Vector3(1, 0, 0), new Vector3(0, 0, 1)),
                    new Material { albedo = new Vector3(0.8f), TwoSided = false, Name = "one-sided" });
                break;
            case "smooth":
                // a square facing down (both triangles wound so), its corner normals leaning towards +x, and a wall on +x facing -x
                Vector3[] square = [new(-0.4f, 1, -0.4f), new(0.4f, 1, -0.4f), new(0.4f, 1, 0.4f), new(-0.4f, 1, 0.4f)];
                Vector3 lean = Vector3.Normalize(new Vector3(1, -1, 0));
                scene.Add(new Mesh(square, [0, 1, 2, 0, 2, 3], [lean, lean, lean, lean]), Material.Light(new Vector3(5)));
                scene.Add(new Rectangle(new Vector3(1, 0, -2), new Vector3(0, 0, 4), new Vector3(0, 2, 0)), Material.Diffuse(new Vector3(0.7f)));
                break;
            case "sliver":
                scene.Environment = new Vector3(0.5f);
                // facing down: a square off the middle, and a sliver at the middle, where coordinates that small are exact
                Vector3[] beside = [new(0.2f, 1, -0.4f), new(1, 1, -0.4f), new(1, 1, 0.4f), new(0.2f, 1, 0.4f)];
                scene.Add(new Mesh(beside, [0, 1, 2, 0, 2, 3]), Material.Light(new Vector3(4)));
                scene.Add(new Mesh([new(0, 1, 0), new(1.5e-10f, 1, 0), new(0, 1, 1.5e-10f)], [0, 1, 2]), Material.Light(new Vector3(4)));
                break;
            case "glossy":
                scene.Environment = new Vector3(0.1f, 0.15f, 0.2f);
                scene.Add(new Rectangle(new Vector3(-1.6f, 0.6f, -0.2f), new Vector3(1.4f, 0, 0), new Vector3(0, 0, 1.4f)), Material.Light(new Vector3(1, 1, 1.5f)));
                scene.Add(new Sphere(new Vector3(0.9f, 0.9f, 0.4f), 0.08f), Material.Light(new Vector3(40, 30, 20)));
                scene.Add(new Sphere(new Vector3(0.5f, 0.35f, -0.6f), 0.3f), Material.Glossy(new Vector3(0.9f, 0.7f, 0.4f), 0.05f));
                // leaning towards the camera, so it shows the lights; and a one-sided metal facing away from it
                scene.Add(new Rectangle(new Vector3(-1, 0.1f, 1), new Vector3(0, 0.6f, -0.6f), new Vector3(1.2f, 0, 0)), Material.Glossy(new Vector3(0.6f, 0.7f, 0.9f), 0.5f));
                scene.Add(new Rectangle(new Vector3(0.3f, 0.05f, 0.6f), new Vector3(0.6f, 0, 0), new Vector3(0, 0.5f, 0.2f)),
                    new Material { albedo = new Vector3(0.9f), Reflectivity = 1, Roughness = 0.2f, TwoSided = false, Name = "one-sided metal" });
                break;
            default:
                scene.Environment = new Vector3(0.2f);
                // facing down (Cross(x, z) = -y), a third of a unit above the floor
                scene.Add(new Rectangle(new Vector3(-1.6f, 0.3f, -0.2f), new Vector3(1.4f, 0, 0), new Vector3(0, 0, 1.4f)), Material.Light(new Vector3(1, 1, 1.5f)));
                scene.Add(new Sphere(new Vector3(0.9f, 0.6f, 0.4f), 0.08f), Material.Light(new Vector3(40, 30, 20)));
                scene.Add(tetrahedron, Material.Light(new Vector3(3, 1, 1)));
                scene.Add(new Sphere(new Vector3(0.5f, 0.35f, -0.6f), 0.3f), Material.Mirror(new Vector3(0.9f)));
                scene.Add(new Sphere(new Vector3(-0.3f, 0.3f, 0.9f), 0.25f), Material.Glass());
                break;
        }
        return scene;
    }
}
