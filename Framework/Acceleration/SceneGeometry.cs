using System.Numerics;
using System.Runtime.CompilerServices;

namespace PathTracing.Acceleration;

/// <summary>
/// The engine behind <see cref="Scene.Intersect"/> and <see cref="Scene.IsOccluded"/>: every object's primitives in one
/// BVH, the infinite planes beside it (a BVH cannot hold what has no bounds), and what a hit needs to set its normal; and
/// each shape that moves (<see cref="Moving"/>) in a geometry of its own, searched after the still one, and only in a scene
/// that has any (a length test is all that a still scene pays).
/// </summary>
/// <remarks>
/// A struct held in the <see cref="Scene"/>, so that the scene's calls reach the BVH with no pointer more than when the
/// scene held it itself (SPEEDTRIX); the hit's facing test is written out, not <c>Vector3.Dot</c> (docs/PERFORMANCE.md, "Setting the normal").
/// </remarks>
internal readonly struct SceneGeometry
{
    private readonly Bvh bvh;
    private readonly PrimitiveInfo[] infos;
    private readonly Vector3[] cornerNormals;
    private readonly (Vector3 N, float d, int objIdx, int material)[] planes;
    /// <summary>The shapes that move, each at rest (time 0) in a geometry of its own; empty in a still scene.</summary>
    private readonly MovingGeometry[] moving;

    /// <summary>
    /// Gathers the primitives of <paramref name="objects"/> (each with its own index as objIdx and material) and builds the BVH
    /// over those that stay still, and one for each that moves.
    /// </summary>
    public SceneGeometry(IReadOnlyList<SceneObject> objects) : this(objects, i => objects[i].Shape is Moving ? null : objects[i].Shape)
    {
        var parts = new List<MovingGeometry>();
        for (int i = 0; i < objects.Count; i++)
        {
            if (objects[i].Shape is not Moving shape) continue;
            int only = i;
            // the Moving itself, whose AppendTo checks its velocity and what it moves before it appends the shape at rest
            parts.Add(new MovingGeometry(new SceneGeometry(objects, j => j == only ? shape : null), shape, i));
        }
        moving = parts.ToArray();
    }

    /// <summary>The geometry of the shapes <paramref name="shapeOf"/> gives for the objects (null: none), as they are at rest.</summary>
    private SceneGeometry(IReadOnlyList<SceneObject> objects, Func<int, Shape?> shapeOf)
    {
        moving = [];
        var sink = new PrimitiveSink();
        for (int i = 0; i < objects.Count; i++)
        {
            if (shapeOf(i) is not Shape shape) continue;
            sink.ObjIdx = i;
            sink.Material = i;
            shape.AppendTo(sink);
        }
        bvh = new Bvh(System.Runtime.InteropServices.CollectionsMarshal.AsSpan(sink.Primitives));
        infos = new PrimitiveInfo[bvh.Primitives.Length];
        for (int i = 0; i < infos.Length; i++) infos[i] = sink.Infos[bvh.Order[i]] with { Kind = bvh.Primitives[i].Kind };
        cornerNormals = sink.CornerNormals.ToArray();
        planes = sink.Planes.ToArray();
    }

    public Bvh Bvh => bvh;

    /// <summary>The primitives in BVH order, and what each belongs to.</summary>
    public ReadOnlySpan<Primitive> Primitives => bvh.Primitives;
    public ReadOnlySpan<PrimitiveInfo> Infos => infos;

    /// <summary>The objects the infinite planes belong to.</summary>
    public IEnumerable<int> PlaneObjects => planes.Select(p => p.objIdx);

    /// <summary>The objects that move.</summary>
    public IEnumerable<int> MovingObjects => moving.Select(m => m.ObjIdx);

    /// <summary>True when a shape moves: only then does a ray's time matter.</summary>
    public bool HasMotion => moving.Length > 0;

    /// <summary>Primitives in all the BVHs, the moving shapes' too.</summary>
    public int PrimitiveCount => Primitives.Length + moving.Sum(m => m.Geometry.Primitives.Length);

    /// <summary>See <see cref="Scene.Intersect"/>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public void Intersect(ref Ray ray)
    {
        RayCounter.Add();
        IntersectStill(ref ray);
        if (moving.Length != 0) IntersectMoving(ref ray);
    }

    /// <summary>See <see cref="Scene.IsOccluded"/>.</summary>
    public bool IsOccluded(in Ray ray)
    {
        RayCounter.Add();
        return IsOccludedStill(in ray) || (moving.Length != 0 && IsOccludedByMoving(in ray));
    }

    /// <summary>
    /// A moving shape at the ray's time is the shape at rest moved by time * velocity; the ray moved back by as much meets
    /// the shape at rest at the same distance. A nearer hit than the ray's so far replaces it; its primitive index, which
    /// is of the shape's own BVH, is left at -1 (as a plane's: no light moves, so light sampling never asks for it).
    /// </summary>
    [MethodImpl(MethodImplOptions.NoInlining)]
    private void IntersectMoving(ref Ray ray)
    {
        foreach (MovingGeometry part in moving)
        {
            Ray atRest = part.AtRest(ray);
            part.Geometry.IntersectStill(ref atRest);
            if (!atRest.Hit) continue;
            (ray.t, ray.objIdx, ray.PrimIdx, ray.N, ray.BackFacing, ray.u, ray.v) = (atRest.t, atRest.objIdx, -1, atRest.N, atRest.BackFacing, atRest.u, atRest.v);
        }
    }

    /// <summary>Whether a moving shape, where it is at the ray's time, lies on the ray (see <see cref="IntersectMoving"/>).</summary>
    [MethodImpl(MethodImplOptions.NoInlining)]
    private bool IsOccludedByMoving(in Ray ray)
    {
        foreach (MovingGeometry part in moving)
            if (part.Geometry.IsOccludedStill(part.AtRest(ray))) return true;
        return false;
    }

    /// <summary>The nearest hit among the shapes that stay still.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void IntersectStill(ref Ray ray)
    {
        int planeHit = -1;
        for (int i = 0; i < planes.Length; i++)
        {
            float t = PlaneDistance(i, in ray);
            if (t > 0 && t < ray.t)
            {
                ray.t = t;
                planeHit = i;
            }
        }
        if (bvh.Intersect(ref ray))
        {
            ref PrimitiveInfo info = ref infos[ray.PrimIdx];
            ray.objIdx = info.ObjIdx;
            Vector3 geometric = GeometricNormal(ray.PrimIdx, ray.I);
            Vector3 shading = geometric;
            // Where the corners have normals (a smooth mesh), the side that was hit is the interpolated normal's side, as
            // in Mitsuba, whose one-sided materials and lights answer by the shading frame: near a coarse mesh's outline
            // a ray can meet a triangle's front where its interpolated normal faces away, and Mitsuba shows black there.
            if (info.CornerNormals >= 0) shading = InterpolatedNormal(info.CornerNormals, ray.u, ray.v);
            SetNormal(ref ray, shading);
        }
        else if (planeHit >= 0)
        {
            ray.objIdx = planes[planeHit].objIdx;
            ray.PrimIdx = -1;
            SetNormal(ref ray, planes[planeHit].N);
        }
    }

    /// <summary>Whether a shape that stays still lies on the ray.</summary>
    private bool IsOccludedStill(in Ray ray)
    {
        for (int i = 0; i < planes.Length; i++)
        {
            float t = PlaneDistance(i, in ray);
            if (t > 0 && t < ray.t) return true;
        }
        return bvh.IsOccluded(ray.O, ray.D, ray.t);
    }

    /// <summary>The outward normal of primitive <paramref name="prim"/> (BVH order) at its point <paramref name="I"/>: its own plane's, or a sphere's radius.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public Vector3 GeometricNormal(int prim, Vector3 I)
    {
        ref PrimitiveInfo info = ref infos[prim];
        return info.Kind == PrimitiveKind.Sphere
            ? (info.Inward ? -1 : 1) * Vector3.Normalize(I - bvh.Primitives[prim].A)
            : info.Normal;
    }

    /// <summary>
    /// A smooth mesh triangle's normal at barycentrics (<paramref name="u"/>, <paramref name="v"/>) (the weights of its edges E1 and
    /// E2, as the intersection test gives them), interpolated from its corners' normals, which start at <paramref name="corners"/>.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public Vector3 InterpolatedNormal(int corners, float u, float v) =>
        Vector3.Normalize((1 - u - v) * cornerNormals[corners] + u * cornerNormals[corners + 1] + v * cornerNormals[corners + 2]);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void SetNormal(ref Ray ray, Vector3 shading)
    {
        // The normal the kernels see faces the ray, and BackFacing says whether it had to be turned round for that.
        ray.BackFacing = shading.X * ray.D.X + shading.Y * ray.D.Y + shading.Z * ray.D.Z > 0; // SPEEDTRIX: not Vector3.Dot (docs/PERFORMANCE.md)
        ray.N = ray.BackFacing ? -shading : shading;
    }

    /// <summary>Distance along the ray to infinite plane <paramref name="i"/>; NaN or infinite when the ray runs parallel to it.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private float PlaneDistance(int i, in Ray ray) =>
        -(Vector3.Dot(planes[i].N, ray.O) + planes[i].d) / Vector3.Dot(planes[i].N, ray.D);
}

/// <summary>A shape that moves: its geometry at rest (time 0), the shape and its motion, and the object it is.</summary>
internal sealed record MovingGeometry(SceneGeometry Geometry, Moving Shape, int ObjIdx)
{
    /// <summary>The ray moved back by as much as the shape has moved at the ray's time: it meets the shape at rest where the ray meets the moving one.</summary>
    public Ray AtRest(in Ray ray) => new(ray.O - Shape.Offset(ray.Time), ray.D, ray.t);
}
