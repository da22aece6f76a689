// handout: framework
using System.Numerics;
using static PathTracing.RTTools;

namespace PathTracing.Kernels;

/// <summary>
/// What Method 1 and Method 2 share: they estimate direct light, the light that reaches the eye after
/// exactly one bounce (Mitsuba's <c>direct</c> integrator computes the same). A primary ray that sees a
/// light returns its emittance; one that sees a mirror or glass follows that one specular bounce and
/// returns what it sees directly; one that sees a diffuse surface calls <see cref="DirectLight"/>, the
/// part each slide writes out. So does a rough metal (slide 11's glossy reflection): direct light is an integral of the
/// BRDF over the light that arrives, whatever the BRDF, so Method 1 and Method 2 take the material's
/// (<see cref="Material.BRDF"/>) where the slides write albedo / pi, as Mitsuba's <c>direct</c> evaluates its BSDF.
/// </summary>
public abstract class DirectLightKernel(Scene scene) : Kernel(scene)
{
    public sealed override Vector3 Sample(Ray ray, ref Rng rng)
    {
        Scene.Intersect(ref ray);
        if (!ray.Hit) return Scene.Environment;
        Material material = Scene.GetMaterial(ray);
        if (material.isLight && !material.Reflects) return Scene.Emittance(ray);
        Vector3 reflected = ReflectedLight(in ray, material, ref rng);
        // a light that also reflects (a scene file's light with a bsdf, as Mitsuba has them) adds what it emits
        return material.isLight ? Scene.Emittance(ray) + reflected : reflected;
    }

    /// <summary>The light the surface a ray hit reflects along it: through a mirror or glass, or diffusely or glossily (<see cref="DirectLight"/>).</summary>
    private Vector3 ReflectedLight(in Ray ray, Material material, ref Rng rng)
    {
        switch (material.ChooseLobe(rng.RandomFloat()))
        {
            case Lobe.Mirror:
                if (!material.ReflectsFrom(ray)) return BLACK;
                return material.albedo * LightSeenAlong(Scattering.Reflected(ray));
            case Lobe.Dielectric:
#if HANDOUT
                return BLACK; // the Fresnel choice is Exercise 6's: in the student edition Method 1 and 2 show glass black
#else
                Ray through = Scattering.ThroughDielectric(ray, material, ref rng, out float radianceScale);
                return material.albedo * radianceScale * LightSeenAlong(through);
#endif
        }
        if (!material.ReflectsFrom(ray)) return BLACK;
        return DirectLight(ray, material, ref rng);
    }

    /// <summary>
    /// An estimate of the light reflected towards the eye at the diffuse (or glossy) hit of <paramref name="ray"/>
    /// (<c>ray.t</c>, <c>ray.N</c> set; <c>I = ray.I</c>) coming straight from the lights.
    /// </summary>
    protected abstract Vector3 DirectLight(in Ray ray, Material material, ref Rng rng);

    /// <summary>The light arriving along <paramref name="ray"/> straight from an emitter or the environment.</summary>
    protected Vector3 LightSeenAlong(Ray ray)
    {
        Scene.Intersect(ref ray);
        return Scene.Emittance(ray);
    }
}
