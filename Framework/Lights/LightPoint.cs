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
    /// The light's unit normal at <see cref="P"/>, on the side it emits: the surface's own (a smooth mesh's triangle's, not the
    /// normal interpolated from its corners, which decides the side a ray meets; the two disagree only for directions within
    /// the normals' lean of the light's plane, where the light's cosine is small: under 0.2% of Method 2's estimate on the
    /// 642-vertex icosphere).
    /// </summary>
    public readonly Vector3 lightNormal;
    /// <summary>The light's whole area: uniform sampling over it has density 1 / LIGHTAREA.</summary>
    public readonly float LIGHTAREA;
    /// <summary>The light's emitted radiance.</summary>
    public readonly Vector3 lightColor;
    /// <summary>The light's object index.</summary>
    public readonly int objIdx;

    public LightPoint(Vector3 p, Vector3 lightNormal, float area, Vector3 lightColor, int objIdx)
    {
        P = p;
        this.lightNormal = lightNormal;
        LIGHTAREA = area;
        this.lightColor = lightColor;
        this.objIdx = objIdx;
    }
}
