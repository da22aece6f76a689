using System.Numerics;

namespace PathTracing;

/// <summary>
/// A random point on a random light that a surface point sees, with what slide 22's transport needs: the light's colour
/// and area, the distance to it, and the cosines at both ends. Made by <c>Method2.VisibleLight</c> (slide 22's first lines), which
/// Method 2 and next event estimation share.
/// </summary>
/// <remarks><c>L</c> is the unit direction from the surface point to the light point.</remarks>
public readonly record struct LightSample(Vector3 lightColor, float LIGHTAREA, float dist, float cos_o, float cos_i, Vector3 L);
