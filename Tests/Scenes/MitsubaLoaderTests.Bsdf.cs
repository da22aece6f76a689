using System.Numerics;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Tests.Rendering;
using Xunit;

namespace PathTracing.Tests.Scenes;

public sealed partial class MitsubaLoaderTests
{
    [Fact]
    public void Diffuse_conductor_and_dielectric_become_one_sided_diffuse_mirror_and_glass()
    {
        Scene scene = Load("""
            <shape type="sphere"><bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.2, 0.3"/></bsdf></shape>
            <shape type="sphere"><bsdf type="diffuse"/></shape>
            <shape type="sphere"><bsdf type="conductor"><string name="material" value="none"/><rgb name="specular_reflectance" value="0.9, 0.3, 0.3"/></bsdf></shape>
            <shape type="sphere"><bsdf type="dielectric"><float name="int_ior" value="1.5"/><float name="ext_ior" value="1.25"/></bsdf></shape>
            <shape type="sphere"><bsdf type="dielectric"><string name="int_ior" value="water"/><string name="ext_ior" value="vacuum"/></bsdf></shape>
            <shape type="sphere"><bsdf type="diffuse"><float name="reflectance" value="0.25"/></bsdf></shape>
            """);
        Material[] m = scene.Objects.Select(o => o.Material).ToArray();
        Assert.Equal(new Vector3(0.1f, 0.2f, 0.3f), m[0].albedo);
        Assert.False(m[0].TwoSided);
        Assert.Equal(new Vector3(0.5f), m[1].albedo);
        Assert.True(m[2].isMirror);
        Assert.False(m[2].TwoSided);
        Assert.Equal(new Vector3(0.9f, 0.3f, 0.3f), m[2].albedo);
        Assert.Equal(1f, m[3].Refractivity);
        Assert.Equal(1.2f, m[3].Ior, 1e-6f);
        Assert.Equal(1.333f, m[4].Ior, 1e-6f);
        Assert.Equal(new Vector3(0.25f), m[5].albedo);
        Assert.Equal(new Vector3(0.75f), Only(Load("""<shape type="sphere"><bsdf type="diffuse"><spectrum name="reflectance" value="0.75"/></bsdf></shape>""")).Material.albedo);
        // Glass has one tint for reflection and refraction alike; a Fresnel conductor (eta, k) is not the mirror drawn here.
        Assert.Equal(new Vector3(0.9f, 0.8f, 0.7f), Only(Load("""
            <shape type="sphere"><bsdf type="dielectric"><rgb name="specular_reflectance" value="0.9, 0.8, 0.7"/>
              <rgb name="specular_transmittance" value="0.9, 0.8, 0.7"/></bsdf></shape>
            """)).Material.albedo);
        Fails("""
            <shape type="sphere"><bsdf type="dielectric">
              <rgb name="specular_transmittance" value="0.5"/></bsdf></shape>
            """, 3, "specular_reflectance and specular_transmittance differ");
        Fails("""
            <shape type="sphere"><bsdf type="conductor">
              <rgb name="k" value="0.2, 0.9, 1.1"/></bsdf></shape>
            """, 3, "a conductor's k is not supported");
        Assert.Equal(new Vector3(1, 2, 3), Assert.IsType<Sphere>(Only(Load("""<shape type="sphere"><vector name="center" value="1, 2, 3"/></shape>""")).Shape).Center);
        Fails("""<shape type="sphere"><bsdf type="conductor"><string name="material" value="Au"/></bsdf></shape>""", 2, "conductor material \"Au\"");
        Fails("""<shape type="sphere"><bsdf type="plastic"/></shape>""", 2, "<bsdf type=\"plastic\"> is not supported");
        Fails("""<shape type="sphere"><bsdf type="diffuse"><rgb name="reflectance" value="-1, 0, 0"/></bsdf></shape>""", 2, "must lie in [0, 1]");
    }

    [Fact]
    public void Roughconductor_with_ggx_becomes_a_one_sided_glossy_metal_and_what_is_not_drawn_so_is_refused()
    {
        Scene scene = Load("""
            <shape type="sphere"><bsdf type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha" value="0.25"/>
              <string name="material" value="none"/><rgb name="specular_reflectance" value="0.9, 0.6, 0.3"/></bsdf></shape>
            <shape type="sphere"><bsdf type="roughconductor"><string name="distribution" value="ggx"/></bsdf></shape>
            <shape type="sphere"><bsdf type="roughconductor"><string name="distribution" value="ggx"/>
              <float name="alpha_u" value="0.3"/><float name="alpha_v" value="0.3"/><boolean name="sample_visible" value="false"/></bsdf></shape>
            <shape type="sphere"><bsdf type="twosided"><bsdf type="roughconductor"><string name="distribution" value="ggx"/></bsdf></bsdf></shape>
            """);
        Material[] m = scene.Objects.Select(o => o.Material).ToArray();
        Assert.True(m[0].IsGlossy);
        Assert.False(m[0].isMirror);
        Assert.False(m[0].TwoSided);
        Assert.Equal(0.25f, m[0].Roughness);
        Assert.Equal(new Vector3(0.9f, 0.6f, 0.3f), m[0].albedo);
        // Mitsuba's defaults: alpha 0.1, specular_reflectance 1
        Assert.Equal(0.1f, m[1].Roughness);
        Assert.Equal(Vector3.One, m[1].albedo);
        Assert.Equal(0.3f, m[2].Roughness);
        Assert.True(m[3].TwoSided);
        Assert.Equal(Lobe.Glossy, m[3].ChooseLobe(0.99f));
        Assert.Equal(MicrofacetDistribution.Ggx, m[0].Distribution);
        // Mitsuba's default distribution is Beckmann's; another name is refused with its line
        Material plain = Only(Load("""<shape type="sphere"><bsdf type="roughconductor"/></shape>""")).Material;
        Assert.Equal((MicrofacetDistribution.Beckmann, 0.1f, false), (plain.Distribution, plain.Roughness, plain.TwoSided));
        Assert.Equal(MicrofacetDistribution.Beckmann, Only(Load("""<shape type="sphere"><bsdf type="roughconductor"><string name="distribution" value="beckmann"/></bsdf></shape>""")).Material.Distribution);
        Fails("""
            <shape type="sphere"><bsdf type="roughconductor">
              <string name="distribution" value="phong"/></bsdf></shape>
            """, 3, "distribution \"phong\" is not one of Mitsuba's");
        Fails("""
            <shape type="sphere"><bsdf type="roughconductor"><string name="distribution" value="ggx"/>
              <float name="alpha_u" value="0.1"/><float name="alpha_v" value="0.3"/></bsdf></shape>
            """, 3, "anisotropic roughconductor");
        Fails("""
            <shape type="sphere"><bsdf type="roughconductor"><string name="distribution" value="ggx"/>
              <float name="alpha" value="-0.5"/></bsdf></shape>
            """, 3, "alpha -0.5 must be a finite number, 0 or more");
        Assert.Equal(Ggx.MinAlpha, Only(Load("""<shape type="sphere"><bsdf type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha" value="0"/></bsdf></shape>""")).Material.Roughness);
        Fails("""
            <shape type="sphere"><bsdf type="roughconductor"><string name="distribution" value="ggx"/>
              <rgb name="eta" value="0.2, 0.9, 1.1"/></bsdf></shape>
            """, 3, "a roughconductor's eta is not supported");
        Fails("""<shape type="sphere"><bsdf type="roughconductor"><string name="distribution" value="ggx"/><string name="material" value="Cu"/></bsdf></shape>""", 2, "roughconductor material \"Cu\"");
    }

    [Fact]
    public void A_glossy_material_must_be_all_mirror_and_its_roughness_finite()
    {
        Assert.Throws<ArgumentException>(() => new Material { albedo = Vector3.One, Reflectivity = 0.5f, Roughness = 0.2f }.Validate());
        Assert.Throws<ArgumentException>(() => Material.Glossy(Vector3.One, float.NaN).Validate());
        Assert.Throws<ArgumentException>(() => new Material { albedo = Vector3.One, Reflectivity = 1, Roughness = 1e-30f }.Validate());
        Material.Glossy(Vector3.One, 0.2f).Validate();
        // alpha 0 is a mirror, and a tiny alpha is kept at Mitsuba's 1e-4
        Assert.True(Material.Glossy(Vector3.One, 0).isMirror);
        Assert.Equal(Ggx.MinAlpha, Material.Glossy(Vector3.One, 1e-7f).Roughness);
    }

    [Fact]
    public void Twosided_makes_the_wrapped_bsdf_reflect_on_both_sides_and_refs_share_one_material()
    {
        Scene scene = Load("""
            <bsdf type="twosided" id="both"><bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.4, 0.8"/></bsdf></bsdf>
            <shape type="sphere"><ref id="both"/></shape>
            <shape type="cube"><ref name="bsdf" id="both"/></shape>
            """);
        Assert.True(scene.Objects[0].Material.TwoSided);
        Assert.Equal(new Vector3(0.2f, 0.4f, 0.8f), scene.Objects[0].Material.albedo);
        Assert.Same(scene.Objects[0].Material, scene.Objects[1].Material);
        Fails("""<bsdf type="twosided" id="loop"><ref id="loop"/></bsdf>""", 2, "contains itself");
        Fails("""<bsdf type="twosided"></bsdf>""", 2, "one nested <bsdf> (both sides) or two (front, back), found 0");
    }

    /// <summary>
    /// Mitsuba's twosided with two BSDFs: the first is the front, the second the back. A rectangle of albedo 0.8 in front
    /// and 0.2 behind, alone under a sky of 1, shows each side as its albedo (a plane sees only the sky): within 4 standard
    /// errors of the pooled mean over the image, from the front and from behind. A rectangle's back with one BSDF is the same as its front.
    /// </summary>
    [Fact]
    public void Twosided_with_two_bsdfs_has_the_first_in_front_and_the_second_behind()
    {
        Scene Seen(float z) => Load($$"""
            <sensor type="perspective"><float name="fov" value="20"/>
              <transform name="to_world"><lookat origin="0, 0, {{z}}" target="0, 0, 0" up="0, 1, 0"/></transform>
              <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/><rfilter type="box"/></film></sensor>
            <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
            <shape type="rectangle"><transform name="to_world"><scale value="10"/></transform>
              <bsdf type="twosided">
                <bsdf type="diffuse"><rgb name="reflectance" value="0.8"/></bsdf>
                <bsdf type="diffuse"><rgb name="reflectance" value="0.2"/></bsdf>
              </bsdf></shape>
            """);
        foreach ((float z, float albedo) in new[] { (5f, 0.8f), (-5f, 0.2f) })
        {
            Scene scene = Seen(z);
            Assert.Equal((0.8f, 0.2f), (scene.Objects[0].Material.albedo.X, scene.Objects[0].Material.Back!.albedo.X));
            foreach (string kernel in new[] { "pathtracer", "method2" })
            {
                Accumulator image = FrameRenderer.Render(KernelRegistry.Create(kernel, scene), scene.Camera, 8, 8, 256, seed: 2);
                (double mean, double error) = PooledMean.Of(image, 0);
                double z4 = (mean - albedo) / error;
                Assert.True(Math.Abs(z4) < 4, $"{kernel}, seen from z = {z}: {mean:F4}, expected {albedo} ({z4:F1} standard errors)");
            }
        }
        Assert.Null(Only(Load("""<shape type="rectangle"><bsdf type="twosided"><bsdf type="diffuse"/></bsdf></shape>""")).Material.Back);
        Fails("""
            <shape type="rectangle"><bsdf type="twosided"><bsdf type="diffuse"/>
              <bsdf type="dielectric"/></bsdf></shape>
            """, 3, "a twosided cannot wrap a dielectric");
        Fails("""<bsdf type="twosided"><bsdf type="diffuse"/><bsdf type="diffuse"/><bsdf type="diffuse"/></bsdf>""", 2, "found 3");
    }
}
