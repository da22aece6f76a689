using System.Numerics;
using System.Runtime.CompilerServices;

namespace PathTracing;

/// <summary>
/// A surface's material, with the members the slides read: <c>albedo</c> (also <c>diffuse</c>),
/// <c>emittance</c>, <c>isLight</c>, <c>isMirror</c>. As in the lecturer's template, one random number
/// picks what a surface does at each hit: a mirror reflection with probability <see cref="Reflectivity"/>,
/// a dielectric interaction with probability <see cref="Refractivity"/>, and diffuse reflection otherwise
/// (slide 37: "what happens if a material is only half reflective?").
/// </summary>
public sealed class Material
{
    /// <summary>The diffuse colour, and the tint of the mirror or the glass (slide 37: a red mirror).</summary>
    public Vector3 albedo { get; init; }
    /// <summary>Radiance emitted from the front side; non-zero makes the surface a light.</summary>
    public Vector3 emittance { get; init; }
    /// <summary>Probability that a hit reflects as a perfect mirror, in [0, 1].</summary>
    public float Reflectivity { get; init; }
    /// <summary>Probability that a hit reflects or refracts as a smooth dielectric, in [0, 1 - reflectivity].</summary>
    public float Refractivity { get; init; }
    /// <summary>
    /// How rough the mirror is (slide 11's glossy reflection): 0 a perfect mirror, above 0 a rough metal whose GGX microfacets
    /// spread by this alpha (Mitsuba's <c>roughconductor</c>'s <c>alpha</c>; 0.1 is a polished, 0.5 a brushed metal). Only a
    /// material that is all mirror (<see cref="Reflectivity"/> 1) may be rough.
    /// </summary>
    public float Roughness { get; init; }
    /// <summary>The microfacet distribution of a rough metal: GGX unless told Beckmann's (a scene file's default, as Mitsuba's).</summary>
    public MicrofacetDistribution Distribution { get; init; }
    /// <summary>Index of refraction inside the dielectric relative to outside (int_ior / ext_ior).</summary>
    public float Ior { get; init; } = 1.5f;
    /// <summary>When false, the back of the surface reflects nothing (Mitsuba's one-sided BSDFs).</summary>
    public bool TwoSided { get; init; } = true;
    /// <summary>A name for the window's readout and for error messages.</summary>
    public string Name { get; init; } = "material";
    /// <summary>
    /// What the surface's back is made of where it is not this (Mitsuba's <c>twosided</c> with two BSDFs, front and back):
    /// <see cref="Scene.GetMaterial(in Ray)"/> gives it for a ray that meets the back. Null: this material on both sides.
    /// </summary>
    public Material? Back { get; init; }

    /// <summary>The diffuse colour under the name slide 21 uses (<c>material.diffuse * INVPI</c>).</summary>
    public Vector3 diffuse => albedo;
    /// <summary>True when the surface emits light (slide 31: <c>material.isLight</c>).</summary>
    public bool isLight => emittance != Vector3.Zero;
    /// <summary>
    /// True when the surface reflects or transmits some light. A light made by <see cref="Light"/> reflects nothing
    /// (the slides' lights end the path); one from a scene file with a bsdf reflects as that bsdf does, as in Mitsuba.
    /// </summary>
    public bool Reflects => albedo != Vector3.Zero;
    /// <summary>True for a pure mirror (slide 37: <c>material.isMirror</c>).</summary>
    public bool isMirror => Reflectivity >= 1f && Roughness == 0;
    /// <summary>True for a rough metal, which reflects glossily (<see cref="GlossyReflection"/>).</summary>
    public bool IsGlossy => Roughness > 0;
    /// <summary>The probability of diffuse reflection: what is left after mirror and dielectric.</summary>
    public float DiffuseProbability => MathF.Max(0f, 1f - Reflectivity - Refractivity);

    /// <summary>
    /// True when the side of the surface <paramref name="ray"/> hit reflects light: always for a two-sided material, only
    /// its front for a one-sided one (Mitsuba's one-sided BSDFs are black from behind).
    /// </summary>
    public bool ReflectsFrom(in Ray ray) => TwoSided || !ray.BackFacing;

    /// <summary>
    /// The probability that Russian roulette lets a path go on at this surface (slide 36: a particle is absorbed with
    /// probability 1 - albedo): the albedo's largest channel, at most 1. A surviving path carries 1 / survival more.
    /// </summary>
    public float SurvivalProbability => MathF.Min(1f, Acceleration.FastMath.MaxComponent(albedo)); // SPEEDTRIX: the processor's max (docs/PERFORMANCE.md)

    /// <summary>Picks what the surface does for one uniform random number <paramref name="r"/> in [0, 1).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public Lobe ChooseLobe(float r)
    {
        if (r < Reflectivity) return Roughness > 0 ? Lobe.Glossy : Lobe.Mirror;
        if (r < Reflectivity + Refractivity) return Lobe.Dielectric;
        return Lobe.Diffuse;
    }

    /// <summary>A copy with the given properties changed (a scene file's two-sided wrapper, a light with a bsdf).</summary>
    public Material With(Vector3? emittance = null, bool? twoSided = null, string? name = null, Material? back = null) => new()
    {
        Back = back ?? this.Back,
        albedo = albedo,
        emittance = emittance ?? this.emittance,
        Reflectivity = Reflectivity,
        Refractivity = Refractivity,
        Roughness = Roughness,
        Distribution = Distribution,
        Ior = Ior,
        TwoSided = twoSided ?? this.TwoSided,
        Name = name ?? Name,
    };

    public static Material Diffuse(Vector3 albedo, string name = "diffuse") => new() { albedo = albedo, Name = name };

    public static Material Light(Vector3 emittance, string name = "light") => new() { emittance = emittance, Name = name };

    /// <summary>A mirror reflecting <paramref name="tint"/> of the light (white: a perfect mirror; red: slide 37's red mirror).</summary>
    public static Material Mirror(Vector3 tint, string name = "mirror") => new() { albedo = tint, Reflectivity = 1f, Name = name };

    /// <summary>A surface that is a mirror with probability <paramref name="reflectivity"/> and diffuse otherwise.</summary>
    public static Material PartialMirror(Vector3 albedo, float reflectivity, string name = "partial mirror") =>
        new() { albedo = albedo, Reflectivity = reflectivity, Name = name };

    /// <summary>
    /// A rough metal (slide 11's glossy reflection) reflecting <paramref name="tint"/> of the light, its microfacets spread by the
    /// GGX width <paramref name="roughness"/> (Mitsuba's alpha, kept at least <see cref="Ggx.MinAlpha"/> as Mitsuba does); 0 is a mirror.
    /// </summary>
    public static Material Glossy(Vector3 tint, float roughness, string name = "glossy") =>
        new() { albedo = tint, Reflectivity = 1f, Roughness = roughness > 0 ? MathF.Max(roughness, Ggx.MinAlpha) : roughness, Name = name };

    /// <summary>
    /// The BRDF for light arriving along <paramref name="L"/> that leaves towards the eye along <paramref name="ray"/>: slide 8's
    /// albedo / pi on a diffuse surface, <see cref="GlossyReflection.Brdf"/> tinted by the albedo on a rough metal.
    /// </summary>
    public Vector3 BRDF(in Ray ray, Vector3 L) =>
        Roughness > 0 ? albedo * GlossyReflection.Brdf(ray.N, -ray.D, L, Roughness, Distribution) : diffuse * RTTools.INVPI;

    /// <summary>Glass (or water, diamond) of the given index of refraction (slide 38): clear, or with <paramref name="tint"/> weighting what it reflects and refracts alike.</summary>
    public static Material Glass(float ior = 1.5f, string name = "glass", Vector3? tint = null) =>
        new() { albedo = tint ?? Vector3.One, Refractivity = 1f, Ior = ior, Name = name };

    /// <summary>Checks the values, so a wrong scene fails when built rather than rendering a wrong picture.</summary>
    public void Validate()
    {
        if (!IsFinite(albedo) || albedo.X < 0 || albedo.Y < 0 || albedo.Z < 0)
            throw new ArgumentException($"material '{Name}': albedo {albedo} must be finite and not negative");
        if (!IsFinite(emittance) || emittance.X < 0 || emittance.Y < 0 || emittance.Z < 0)
            throw new ArgumentException($"material '{Name}': emittance {emittance} must be finite and not negative");
        if (!(Reflectivity >= 0 && Refractivity >= 0 && Reflectivity + Refractivity <= 1.0001f))
            throw new ArgumentException($"material '{Name}': reflectivity {Reflectivity} and refractivity {Refractivity} must be probabilities adding up to at most 1");
        if (!(Roughness >= 0) || !float.IsFinite(Roughness))
            throw new ArgumentException($"material '{Name}': roughness {Roughness} must be finite and not negative");
        if (Roughness > 0 && Roughness < Ggx.MinAlpha)
            throw new ArgumentException($"material '{Name}': roughness {Roughness} is below {Ggx.MinAlpha}, where the GGX peak overflows a float (Material.Glossy keeps it there)");
        if (Roughness > 0 && Reflectivity < 1)
            throw new ArgumentException($"material '{Name}': a rough (glossy) material must be all mirror (reflectivity 1, not {Reflectivity}); mixes with diffuse or glass are not supported");
        if (!(Ior > 0) || !float.IsFinite(Ior))
            throw new ArgumentException($"material '{Name}': index of refraction {Ior} must be positive");
        if (Back is not null)
        {
            Back.Validate();
            if (Back.isLight) throw new ArgumentException($"material '{Name}': its back '{Back.Name}' cannot emit (a light emits from its front)");
            if (Back.Back is not null) throw new ArgumentException($"material '{Name}': its back '{Back.Name}' has a back of its own");
            if (!Back.TwoSided) throw new ArgumentException($"material '{Name}': its back '{Back.Name}' must be two-sided (it is met from behind)");
        }
    }

    private static bool IsFinite(Vector3 v) => float.IsFinite(v.X) && float.IsFinite(v.Y) && float.IsFinite(v.Z);

    public override string ToString() => Name;
}

/// <summary>What a surface does at one hit.</summary>
public enum Lobe
{
    Diffuse,
    Mirror,
    Dielectric,
    /// <summary>Glossy reflection off a rough metal (slide 11), <see cref="GlossyReflection"/>.</summary>
    Glossy,
}
