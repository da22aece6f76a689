using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Tests.Core;

/// <summary>The Fresnel equations and Snell's law (slide 38), checked against their defining properties.</summary>
public class FresnelTests
{
    public static TheoryData<float, float> Interfaces => new() { { 1f, 1.5f }, { 1.5f, 1f }, { 1f, 2.4f }, { 1.33f, 1f }, { 1f, 1.0001f } };

    [Theory]
    [MemberData(nameof(Interfaces))]
    public void Reflectance_plus_transmittance_is_one(float n1, float n2)
    {
        for (int i = 0; i <= 100; i++)
        {
            float cosI = i / 100f;
            float R = Fresnel(cosI, n1, n2), T = FresnelTransmittance(cosI, n1, n2);
            Assert.InRange(R, 0f, 1f);
            Assert.True(MathF.Abs(R + T - 1) < 1e-5f, $"R {R} + T {T} != 1 at cos {cosI}, {n1} -> {n2}");
        }
    }

    [Theory]
    [MemberData(nameof(Interfaces))]
    public void Normal_incidence_reflects_the_square_of_n_minus_one_over_n_plus_one(float n1, float n2)
    {
        float expected = (n1 - n2) * (n1 - n2) / ((n1 + n2) * (n1 + n2));
        Assert.Equal(expected, Fresnel(1f, n1, n2), 6);
        Assert.Equal(0.04f, Fresnel(1f, 1f, 1.5f), 6);
    }

    [Fact]
    public void Grazing_incidence_reflects_everything() => Assert.Equal(1f, Fresnel(0f, 1f, 1.5f), 5);

    [Fact]
    public void Past_the_critical_angle_light_is_totally_reflected()
    {
        float n1 = 1.5f, n2 = 1f;
        float critical = MathF.Asin(n2 / n1);
        foreach (float angle in new[] { critical + 0.01f, critical + 0.3f, 1.5f })
        {
            float cosI = MathF.Cos(angle);
            Assert.Equal(1f, Fresnel(cosI, n1, n2));
            Vector3 D = new(MathF.Sin(angle), 0, -cosI);
            Assert.False(Refract(D, Vector3.UnitZ, n1, n2, out _), $"no refraction expected at {angle} rad");
        }
        float below = critical - 0.01f;
        Assert.True(Fresnel(MathF.Cos(below), n1, n2) < 1f);
        Assert.True(Refract(new Vector3(MathF.Sin(below), 0, -MathF.Cos(below)), Vector3.UnitZ, n1, n2, out _));
    }

    [Theory]
    [MemberData(nameof(Interfaces))]
    public void Refraction_obeys_Snells_law(float n1, float n2)
    {
        var rng = new Rng(21UL);
        Vector3 N = Vector3.Normalize(new Vector3(0.2f, 0.9f, -0.3f));
        for (int i = 0; i < 1000; i++)
        {
            Vector3 D = -DiffuseReflection(N, ref rng);
            if (!Refract(D, N, n1, n2, out Vector3 T)) continue;
            float sinI = Vector3.Cross(D, N).Length(), sinT = Vector3.Cross(T, N).Length();
            Assert.True(MathF.Abs(n1 * sinI - n2 * sinT) < 1e-4f, $"n1 sin i = {n1 * sinI}, n2 sin t = {n2 * sinT}");
            Assert.True(Vector3.Dot(T, N) < 0, "the refracted ray continues through the surface");
            Assert.True(MathF.Abs(Vector3.Dot(Vector3.Cross(D, N), T)) < 1e-4f, "D, N and T lie in one plane");
            Assert.InRange(T.Length(), 0.9999f, 1.0001f);
        }
    }

    [Fact]
    public void Reflect_mirrors_about_the_normal()
    {
        Vector3 D = Vector3.Normalize(new Vector3(1, -1, 0));
        Assert.Equal(Vector3.Normalize(new Vector3(1, 1, 0)), Reflect(D, Vector3.UnitY));
    }
}
