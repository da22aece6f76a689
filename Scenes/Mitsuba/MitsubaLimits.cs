using System.Numerics;
using System.Xml.Linq;

namespace PathTracing.Scenes.Mitsuba;

/// <summary>
/// The limits that keep a hostile scene file from crashing or hanging the loader: each is far above what a real
/// scene needs, and exceeding one is a <see cref="SceneLoadException"/> naming the file and line, found in well
/// under a second. They count across the scene file and all the files it includes.
/// </summary>
public static class MitsubaLimits
{
    /// <summary>How deep XML elements may nest in one file (a real scene nests 4 or 5: scene, shape, bsdf, bsdf, rgb).</summary>
    public const int MaxElementDepth = 64;
    /// <summary>How many elements the scene and its included files may hold together.</summary>
    public const int MaxElements = 1 << 18;
    /// <summary>How many files a scene may include, counting every <c>include</c> of a file again (nested includes too).</summary>
    public const int MaxIncludedFiles = 1024;
    /// <summary>How deep <c>include</c>s may nest: deeper is taken for a file that includes itself.</summary>
    public const int MaxIncludeDepth = 16;
    /// <summary>How deep bsdfs may nest, inside one another or through <c>ref</c>s (a real one: twosided around a diffuse, 2).</summary>
    public const int MaxBsdfDepth = 32;
    /// <summary>
    /// The largest number a transform may hold, and the largest radiance: beyond it, the products the renderer makes of them
    /// (areas, determinants, a light's power over a sampling density) overflow a float.
    /// </summary>
    public const float MaxMagnitude = 1e12f;

    /// <summary>
    /// The one check of every reflectance, however it is written (<c>rgb</c>, <c>float</c>, <c>integer</c>, <c>spectrum</c>):
    /// each component in [0, 1], as Mitsuba's bounded sRGB texture has it for an <c>rgb</c> (srgb.cpp). Above 1 a
    /// surface would reflect more light than reaches it.
    /// </summary>
    internal static void CheckReflectance(MitsubaContext context, XElement at, string name, Vector3 value)
    {
        if (!(value.X >= 0 && value.Y >= 0 && value.Z >= 0 && value.X <= 1 && value.Y <= 1 && value.Z <= 1))
            throw context.Error(at, $"{name}: the <{at.Name.LocalName}> {value} of a reflectance must lie in [0, 1], as in Mitsuba (an emitter's radiance may be larger)");
    }

    /// <summary>An emitter's radiance, once converted to RGB: finite and at most <see cref="MaxMagnitude"/>.</summary>
    internal static void CheckRadiance(MitsubaContext context, XElement at, string name, Vector3 value)
    {
        if (!WithinMagnitude(value))
            throw context.Error(at, $"{name}: the radiance {value} is larger than {MaxMagnitude:G3}: the renderer's samples of it would overflow a float");
    }

    /// <summary>A transform whose numbers are finite and at most <see cref="MaxMagnitude"/>, so that its areas and determinant are finite too.</summary>
    /// <summary>Whether every component of <paramref name="value"/> is at most <see cref="MaxMagnitude"/> in size (false for a NaN).</summary>
    internal static bool WithinMagnitude(Vector3 value) =>
        MathF.Max(MathF.Abs(value.X), MathF.Max(MathF.Abs(value.Y), MathF.Abs(value.Z))) <= MaxMagnitude;

    internal static void CheckTransform(MitsubaContext context, XElement at, Matrix4x4 m)
    {
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
                if (!(MathF.Abs(m[i, j]) <= MaxMagnitude))
                    throw context.Error(at, $"the transform holds {m[i, j]:G3}, larger than {MaxMagnitude:G3}: its areas and determinant would overflow a float");
    }
}
