using System.Numerics;

namespace PathTracing;

/// <summary>
/// A point sampled uniformly on the area of one light, with what slide 22 needs beside it:
/// the light's normal there, its area (<c>LIGHTAREA</c>) and its colour (<c>lightColor</c>).
/// </summary>
public readonly struct LightPoint
{
    /// <summary>The point on the light.</summary>
    public readonly Vector3 P;
    /// <summary>
    /// The light's unit normal at <see cref="P"/>: the surface's own (a smooth mesh's triangle's, not the normal interpolated
    /// from its corners, <see cref="ShadingNormal"/>, which decides the side that emits), on the side its front faces.
    /// Slide 22's <c>cos_o</c> is its cosine with the direction to the lit point; <see cref="Cosine"/> is that cosine on any light.
    /// </summary>
    public readonly Vector3 lightNormal;
    /// <summary>
    /// The normal that decides which side of the light emits, as <see cref="Scene.Intersect"/> decides the side a ray meets:
    /// on a smooth mesh, the normal interpolated from the triangle's corners; elsewhere <see cref="lightNormal"/>.
    /// </summary>
    public readonly Vector3 ShadingNormal;
    /// <summary>The light's whole area: uniform sampling over it has density 1 / LIGHTAREA.</summary>
    public readonly float LIGHTAREA;
    /// <summary>The light's emitted radiance.</summary>
    public readonly Vector3 lightColor;
    /// <summary>The light's object index.</summary>
    public readonly int objIdx;

    public LightPoint(Vector3 p, Vector3 lightNormal, float area, Vector3 lightColor, int objIdx, Vector3? shadingNormal = null)
    {
        P = p;
        this.lightNormal = lightNormal;
        this.ShadingNormal = shadingNormal ?? lightNormal;
        LIGHTAREA = area;
        this.lightColor = lightColor;
        this.objIdx = objIdx;
    }

    /// <summary>
    /// Slide 22's <c>cos_o</c>, the cosine at the light, for the direction <paramref name="toward"/> (unit) from the light to the
    /// point it lights: <c>Dot(toward, lightNormal)</c>, and 0 where the light does not emit that way. A flat light emits on its
    /// front, where that dot is positive, so this is the slide's dot product. On a smooth mesh the side that emits is the
    /// interpolated normal's (<see cref="ShadingNormal"/>), as for a ray that meets the light, while the area's solid angle
    /// still goes by the triangle's own cosine, which there can face the other way: so the cosine's size, |Dot(toward,
    /// lightNormal)|, on the side the shading normal faces. Method 2 then converges to what a ray sent from the point finds
    /// (Method 1): by the slide's dot product alone, it differed by 0.2% on a coarse smooth light.
    /// </summary>
    /// <returns>The cosine, in (0, 1] up to rounding, or 0 (also for a NaN direction: a light point at the lit point).</returns>
    public float Cosine(Vector3 toward) => Vector3.Dot(toward, ShadingNormal) > 0 ? MathF.Abs(Vector3.Dot(toward, lightNormal)) : 0;
}
