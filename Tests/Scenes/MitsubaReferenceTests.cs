using PathTracing.Imaging;
using PathTracing.Rendering;
using PathTracing.Statistics;
using Xunit;

namespace PathTracing.Tests.Scenes;

/// <summary>
/// Every shared Mitsuba scene, loaded from its file and rendered with its kernel, agrees with Mitsuba's
/// converged reference (8192 spp). <see cref="ImageComparison"/> scores 8x8 blocks: |z| &lt; 6 per block
/// and channel, mean z^2 within its chi-square bound, and the whole image's energy within 6 standard
/// errors. Each test also checks that the same render does not agree with the reference made 5% brighter,
/// so the sample count chosen is enough to catch a 5% error.
/// </summary>
[Trait("Category", "Reference")]
public sealed class MitsubaReferenceTests(ITestOutputHelper output)
{
    [Theory]
    [InlineData("method2", 128)]
    [InlineData("method1", 256)]
    public void Cbox_boxes_direct_light_matches_Mitsubas_direct_integrator(string kernel, int spp)
    {
        Scene scene = SceneFiles.Load("cbox-boxes.xml");
        Check($"cbox-boxes {kernel} {spp} spp", SceneFiles.Render(scene, kernel, spp), SceneFiles.Reference("cbox-boxes.direct.pfm"));
    }

    [Fact]
    public void Cbox_boxes_path_traced_matches_Mitsubas_path_integrator()
    {
        Scene scene = SceneFiles.Load("cbox-boxes.xml");
        Assert.Equal("pathtracer", scene.DefaultKernel);
        Check("cbox-boxes pathtracer 128 spp", SceneFiles.Render(scene, scene.DefaultKernel!, 128), SceneFiles.Reference("cbox-boxes.path.pfm"));
    }

    /// <summary>The path tracer with next event estimation and multiple importance sampling, as Mitsuba's own <c>path</c> is.</summary>
    [Fact]
    public void Cbox_boxes_path_traced_with_next_event_estimation_matches_Mitsubas_path_integrator()
    {
        Scene scene = SceneFiles.Load("cbox-boxes.xml");
        Check("cbox-boxes pathtracer.nee 64 spp", SceneFiles.Render(scene, "pathtracer.nee", 64), SceneFiles.Reference("cbox-boxes.path.pfm"));
    }

    [Theory]
    [InlineData("pathtracer")]
    [InlineData("pathtracer.nee")]
    public void Icosphere_mirror_path_traced_matches_Mitsuba(string kernel)
    {
        Scene scene = SceneFiles.Load("icosphere-mirror.xml");
        Check($"icosphere-mirror {kernel} 128 spp", SceneFiles.Render(scene, kernel, 128), SceneFiles.Reference("icosphere-mirror.path.pfm"));
    }

    /// <summary>
    /// furnace.xml: a sphere of albedo 0.5 under radiance 1 converges to exactly 0.5 (Mitsuba's diffuse is
    /// one-sided and the sphere is closed, so each bounce keeps half), and every pixel that misses it to 1.
    /// Pixels whose four corners all see the sphere are tested, each by |z| &lt; 5.5 (about 1,900 pixels,
    /// so a correct kernel exceeds it with probability below 1e-4), and all together: their summed error
    /// over its summed variance |z| &lt; 4. At 256 spp that pooled standard error is about 0.1% of 0.5, so a
    /// 5% error would be a z near 50. Pixels whose corners all miss must be exactly 1.
    /// </summary>
    [Fact]
    public void Furnace_converges_to_half_on_the_sphere_and_one_elsewhere()
    {
        Scene scene = SceneFiles.Load("furnace.xml");
        Assert.Equal(System.Numerics.Vector3.One, scene.Environment);
        Accumulator render = SceneFiles.Render(scene, scene.DefaultKernel!, 256);
        CameraView view = scene.Camera.ForImage(render.Width, render.Height);
        int sphere = 0, sky = 0;
        double sumError = 0, sumVariance = 0, worstZ = 0, sumMean = 0;
        for (int y = 0; y < render.Height; y++)
        {
            for (int x = 0; x < render.Width; x++)
            {
                int corners = 0;
                for (int c = 0; c < 4; c++)
                {
                    Ray ray = view.Generate(x + (c & 1), y + (c >> 1));
                    scene.Intersect(ref ray);
                    if (ray.Hit) corners++;
                }
                System.Numerics.Vector3 mean = render.Average(x, y), variance = render.VarianceOfMean(x, y);
                if (corners == 0)
                {
                    sky++;
                    Assert.Equal(1f, mean.X, 1e-5f);
                    Assert.Equal(1f, mean.Y, 1e-5f);
                    Assert.Equal(1f, mean.Z, 1e-5f);
                }
                else if (corners == 4)
                {
                    sphere++;
                    for (int c = 0; c < 3; c++)
                    {
                        double error = mean[c] - 0.5, v = variance[c];
                        worstZ = Math.Max(worstZ, Math.Abs(error) / Math.Sqrt(v));
                        sumError += error;
                        sumMean += mean[c];
                        sumVariance += v;
                    }
                }
            }
        }
        double pooledZ = sumError / Math.Sqrt(sumVariance);
        string figures = $"furnace 256 spp: {sphere} sphere pixels, worst |z| {worstZ:F2} (bound 5.5), pooled z {pooledZ:F2} (bound 4), " +
            $"mean error {sumError / (3 * sphere):+0.00000;-0.00000}; {sky} background pixels exactly 1";
        output.WriteLine(figures);
        Assert.True(sphere > 1000 && sky > 1000, figures);
        Assert.True(worstZ < 5.5 && Math.Abs(pooledZ) < 4, figures);
        double offBy5Percent = (sumMean - 3 * sphere * 0.525) / Math.Sqrt(sumVariance);
        Assert.True(Math.Abs(offBy5Percent) > 4, $"256 spp cannot tell 0.5 from 0.525: z {offBy5Percent:F2}");
    }

    /// <summary>
    /// The check scenes: parts of the format the shared scenes leave out (a vertical field of view, one from a focal
    /// length, one along the smaller side, clipping planes, a mirrored camera, a thin lens in and out of focus, the default Gaussian filter and the tent,
    /// transforms in document order, a matrix, disks, quads with file normals and negative indices, computed smooth
    /// normals, a two-sided bsdf with another back, a referenced emitter, flip_normals, a spectrum, named media, a shape
    /// without a bsdf, max_depth, hide_emitters, a lookat without up, a dome and a disk light, lights that are smooth OBJ
    /// meshes, a cube light that is also a mirror, glass of lower index than outside, a smooth glass mesh, a sky the
    /// camera sees), against Mitsuba's own renders of them (see the folder's README), of <paramref name="referenceSpp"/>
    /// samples per pixel. Each loads without a warning, and its kernel is the file's integrator's
    /// (<paramref name="integratorKernel"/>).
    /// </summary>
    [Theory]
    [InlineData("check-direct.xml", "method2", "method2", 256, 32768)]
    [InlineData("check-direct.xml", "method2", "method1", 512, 32768)]
    [InlineData("check-path.xml", "pathtracer", "pathtracer", 512, 32768)]
    [InlineData("check-path.xml", "pathtracer", "pathtracer.nee", 128, 32768)]
    [InlineData("check-path.xml", "pathtracer", "pathtracer.nee-nomis", 128, 32768)]
    [InlineData("check-hidden.xml", "pathtracer", "pathtracer", 256, 32768)]
    [InlineData("check-hidden.xml", "pathtracer", "pathtracer.nee", 128, 32768)]
    [InlineData("check-hidden.xml", "pathtracer", "pathtracer.nee-nomis", 128, 32768)]
    [InlineData("check-camera.xml", "method2", "method2", 512, 32768)]
    [InlineData("check-camera.xml", "method2", "method1", 512, 32768)]
    [InlineData("check-cube-light.xml", "method2", "method2", 256, 32768)]
    [InlineData("check-cube-light.xml", "method2", "method1", 512, 32768)]
    [InlineData("check-glass.xml", "pathtracer", "pathtracer", 512, 32768)]
    [InlineData("check-glass.xml", "pathtracer", "pathtracer.nee", 256, 32768)]
    [InlineData("check-glass.xml", "pathtracer", "pathtracer.nee-nomis", 256, 32768)]
    [InlineData("check-smooth-glass.xml", "pathtracer", "pathtracer", 256, 32768)]
    // Next event estimation at 1024 spp: the caustic under the glass is found only by bounces, rarely, and at 256 spp one
    // block of floor had not yet drawn it (z -7.6 with this seed, its variance underestimated); -2.3 at 1024, -0.5 at 4096.
    [InlineData("check-smooth-glass.xml", "pathtracer", "pathtracer.nee", 1024, 32768)]
    [InlineData("check-sky.xml", "pathtracer", "pathtracer", 512, 32768)]
    [InlineData("check-sky.xml", "pathtracer", "pathtracer.nee", 256, 32768)]
    [InlineData("check-sky.xml", "pathtracer", "pathtracer.nee-nomis", 256, 32768)]
    [InlineData("check-glossy-direct.xml", "method2", "method2", 256, 32768)]
    [InlineData("check-glossy-direct.xml", "method2", "method1", 1024, 32768)]
    [InlineData("check-glossy-beckmann.xml", "method2", "method2", 256, 32768)]
    [InlineData("check-glossy-beckmann.xml", "method2", "method1", 1024, 32768)]
    [InlineData("check-glossy-path.xml", "pathtracer", "pathtracer", 512, 32768)]
    [InlineData("check-glossy-path.xml", "pathtracer", "pathtracer.iterative", 512, 32768)]
    [InlineData("check-glossy-path.xml", "pathtracer", "pathtracer.nee", 256, 32768)]
    [InlineData("check-glossy-path.xml", "pathtracer", "pathtracer.nee-nomis", 256, 32768)]
    [InlineData("check-lights.xml", "method2", "method2", 256, 65536)]
    [InlineData("check-lights.xml", "method2", "method1", 512, 65536)]
    [InlineData("check-thinlens-focused.xml", "method2", "method2", 256, 32768)]
    [InlineData("check-thinlens-focused.xml", "method2", "method1", 512, 32768)]
    [InlineData("check-thinlens-defocused.xml", "method2", "method2", 256, 32768)]
    [InlineData("check-thinlens-defocused.xml", "method2", "method1", 512, 32768)]
    public void Check_scene_matches_Mitsuba(string file, string integratorKernel, string kernel, int spp, int referenceSpp)
    {
        Scene scene = SceneFiles.Load(Path.Combine("checks", file));
        Assert.Empty(scene.Warnings);
        Assert.Equal(integratorKernel, scene.DefaultKernel);
        Image reference = SceneFiles.Reference(Path.Combine("checks", Path.ChangeExtension(file, ".pfm")));
        Check($"{file} {kernel} {spp} spp", SceneFiles.Render(scene, kernel, spp), reference, referenceSpp);
    }

    /// <summary>
    /// The slide-11 check scenes can fail: the glossy ones with every roughconductor's alpha squared once more (the mistake of a
    /// material that squares a roughness Mitsuba's alpha already is), the thin lens through a lens of twice its radius. Each, at
    /// the samples its row above takes, must not agree with Mitsuba's render.
    /// </summary>
    [Theory]
    [InlineData("check-glossy-direct.xml", "method2", 256)]
    [InlineData("check-glossy-path.xml", "pathtracer.nee", 256)]
    [InlineData("check-glossy-beckmann.xml", "method2", 256)]
    [InlineData("check-thinlens-focused.xml", "method2", 256)]
    [InlineData("check-thinlens-defocused.xml", "method2", 256)]
    public void A_broken_slide_11_feature_fails_its_check_scene(string file, string kernel, int spp)
    {
        Scene scene;
        if (file.StartsWith("check-glossy", StringComparison.Ordinal))
        {
            string text = File.ReadAllText(SceneFiles.PathOf(Path.Combine("checks", file)));
            string squared = System.Text.RegularExpressions.Regex.Replace(text, "<float name=\"alpha\" value=\"([0-9.]+)\"/>", m =>
                FormattableString.Invariant($"<float name=\"alpha\" value=\"{Math.Pow(double.Parse(m.Groups[1].Value, System.Globalization.CultureInfo.InvariantCulture), 2)}\"/>"));
            Assert.NotEqual(text, squared);
            string copy = Path.Combine(Path.GetTempPath(), $"pathtracer-{Guid.NewGuid():N}-{file}");
            File.WriteAllText(copy, squared);
            try { scene = PathTracing.Scenes.SceneLibrary.Load(copy); }
            finally { File.Delete(copy); }
        }
        else
        {
            scene = SceneFiles.Load(Path.Combine("checks", file));
            Assert.True(scene.Camera.ApertureRadius > 0);
            scene.Camera = scene.Camera.WithLens(2 * scene.Camera.ApertureRadius, scene.Camera.FocusDistance);
        }
        Image reference = SceneFiles.Reference(Path.Combine("checks", Path.ChangeExtension(file, ".pfm")));
        ComparisonResult result = ImageComparison.Compare(SceneFiles.Render(scene, kernel, spp), reference, referenceSamplesPerPixel: 32768);
        output.WriteLine($"{file} broken, {kernel} {spp} spp: {result}");
        Assert.False(result.Agrees, $"{file} with the feature broken still agrees with Mitsuba: {result}");
    }

    private void Check(string what, Accumulator render, Image reference, int referenceSamplesPerPixel = 8192)
    {
        ComparisonResult result = ImageComparison.Compare(render, reference, referenceSamplesPerPixel: referenceSamplesPerPixel);
        output.WriteLine($"{what}: {result}");
        Assert.True(result.Agrees, $"{what}: {result}");
        ComparisonResult brighter = ImageComparison.Compare(render, Scaled(reference, 1.05f), referenceSamplesPerPixel: referenceSamplesPerPixel);
        output.WriteLine($"{what} vs reference x 1.05: {brighter}");
        Assert.False(brighter.Agrees, $"{what}: too few samples to catch a 5% error: {brighter}");
    }

    private static Image Scaled(Image image, float factor)
    {
        var scaled = new Image(image.Width, image.Height);
        for (int i = 0; i < image.Pixels.Length; i++) scaled.Pixels[i] = factor * image.Pixels[i];
        return scaled;
    }
}
