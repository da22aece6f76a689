using System.Numerics;

namespace PathTracing.Scenes.Wavefront;

/// <summary>
/// Smooth vertex normals for a mesh that has none, as Mitsuba computes them: each vertex's normal is the
/// sum of the unit normals of the triangles around it, each weighted by the triangle's angle at that
/// vertex (Thürmer and Wüthrich's angle-weighted normals), so splitting a face into more triangles does not
/// tilt the result.
/// </summary>
public static class VertexNormals
{
    /// <summary>One normal per position, for triangles given by three position indices each.</summary>
    public static Vector3[] AngleWeighted(IReadOnlyList<Vector3> positions, IReadOnlyList<int> indices)
    {
        var sum = new Vector3[positions.Count];
        var fallback = new Vector3[positions.Count];
        for (int t = 0; t + 2 < indices.Count; t += 3)
        {
            Vector3 faceNormal = Vector3.Cross(positions[indices[t + 1]] - positions[indices[t]], positions[indices[t + 2]] - positions[indices[t]]);
            if (!(faceNormal.Length() > 0)) continue;
            faceNormal = Vector3.Normalize(faceNormal);
            for (int k = 0; k < 3; k++)
            {
                int i = indices[t + k];
                Vector3 p = positions[i];
                Vector3 toNext = Vector3.Normalize(positions[indices[t + (k + 1) % 3]] - p);
                Vector3 toPrevious = Vector3.Normalize(positions[indices[t + (k + 2) % 3]] - p);
                float angle = MathF.Acos(Math.Clamp(Vector3.Dot(toNext, toPrevious), -1f, 1f));
                sum[i] += angle * faceNormal;
                fallback[i] = faceNormal;
            }
        }
        for (int i = 0; i < sum.Length; i++)
        {
            // Faces meeting back to back cancel out; any one of them is then as good a normal as the sum.
            float length = sum[i].Length();
            sum[i] = length > 1e-6f && float.IsFinite(length) ? sum[i] / length : fallback[i];
        }
        return sum;
    }
}
