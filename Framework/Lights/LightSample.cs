using System.Numerics;

namespace PathTracing;

/// <summary>
/// A random point on a random light that a surface point sees, with what slide 22's transport needs: the light's colour
/// and area, the distance to it, and the cosines at both ends. Made by <see cref="Kernels.Method2.VisibleLight(Scene, in Ray, ref Rng, out LightSample)"/>, which
/// Method 2 and next event estimation share.
/// </summary>
public readonly record struct LightSample(Vector3 lightColor, float LIGHTAREA, float dist, float cos_o, float cos_i);
