using System.Numerics;

namespace PathTracing;

/// <summary>
/// A ray with the members the slides use: origin <c>O</c>, direction <c>D</c>, and after
/// <see cref="Scene.Intersect"/> the distance <c>t</c> to the nearest hit, the hit's normal <c>N</c>
/// and the index <c>objIdx</c> of the object hit (<c>-1</c> when nothing was hit).
/// </summary>
/// <remarks>
/// The slides' <c>Ray</c> is a class; here it is a struct passed by <c>ref</c>, so tracing a ray
/// allocates nothing. The names are the slides' own.
/// </remarks>
public struct Ray
{
    /// <summary>The distance the slides pass for "no limit" (<c>new Ray(O, D, 1e34f)</c>).</summary>
    public const float NoLimit = 1e34f;

    public Vector3 O;
    public Vector3 D;
    /// <summary>Normal at the hit, facing the side the ray came from (so <c>Dot(N, D) &lt;= 0</c>).</summary>
    public Vector3 N;
    /// <summary>Maximum distance on the way in; distance to the nearest hit after <see cref="Scene.Intersect"/>.</summary>
    public float t;
    /// <summary>The object hit, or <c>-1</c>. One object (a box, a mesh) may hold several primitives.</summary>
    public int objIdx;
    /// <summary>The primitive (triangle, quad, sphere) hit inside the object, or <c>-1</c>.</summary>
    public int PrimIdx;
    /// <summary>
    /// The instant in the camera's shutter interval at which the ray travels (slide 11: motion blur samples the frame
    /// time): a moving shape is met where it is at that instant. 0 unless set.
    /// </summary>
    public float Time;
    /// <summary>True when the ray hit the back of the surface: from inside a sphere or glass, or behind a sheet.</summary>
    public bool BackFacing;
    /// <summary>Barycentric or surface coordinates of the hit, for interpolated normals.</summary>
    internal float u, v;

    /// <summary>A ray from <paramref name="O"/> along the unit vector <paramref name="D"/>, at most <paramref name="t"/> long.</summary>
    public Ray(Vector3 O, Vector3 D, float t = NoLimit)
    {
        this.O = O;
        this.D = D;
        this.t = t;
        N = default;
        objIdx = -1;
        PrimIdx = -1;
        Time = 0;
        BackFacing = false;
        u = v = 0;
    }

    /// <summary>True once <see cref="Scene.Intersect"/> found something (the slides' <c>!ray.NOHIT</c>).</summary>
    public readonly bool Hit => objIdx != -1;

    /// <summary>The intersection point <c>I = O + t * D</c>.</summary>
    public readonly Vector3 I => O + t * D;
}
