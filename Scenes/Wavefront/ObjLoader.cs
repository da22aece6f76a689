using System.Buffers;
using System.Globalization;
using System.Numerics;

namespace PathTracing.Scenes.Wavefront;

/// <summary>
/// Reads a Wavefront OBJ file into a <see cref="Mesh"/>: <c>v</c>, <c>vn</c>, <c>vt</c> and <c>f</c>
/// (polygons are split into triangle fans; <c>v</c>, <c>v/vt</c>, <c>v//vn</c>, <c>v/vt/vn</c>; negative
/// indices count back from the last vertex). Groups, objects, smoothing groups and materials carry nothing
/// the framework uses and are skipped. Normals follow Mitsuba's <c>obj</c> shape: with
/// <c>face_normals</c> every triangle is flat; otherwise the file's <c>vn</c>, or, where a face gives none,
/// angle-weighted vertex normals (<see cref="VertexNormals"/>) over the faces that share the position and
/// texture coordinate (a seam of texture coordinates is a crease, as in Mitsuba).
/// </summary>
public static class ObjLoader
{
    /// <summary>The most vertices or triangles a file may hold, so a corrupt file cannot exhaust memory.</summary>
    public const int MaxElements = 1 << 24;

    /// <summary>
    /// The longest line kept (a face of the most corners, 1024, takes a fraction of it): the rest of a longer one is passed over,
    /// so a file of one endless line takes no more memory; a statement cut so is an error, a comment or a skipped one is not.
    /// </summary>
    private const int MaxLineCharacters = 1 << 20;

    /// <summary>Loads <paramref name="path"/>; any problem is a <see cref="SceneLoadException"/> naming the file and line.</summary>
    public static Mesh Load(string path, bool faceNormals, List<string>? warnings = null) => Load(path, faceNormals, Matrix4x4.Identity, warnings);

    /// <summary>
    /// Loads <paramref name="path"/> placed by <paramref name="toWorld"/>, as Mitsuba's <c>obj</c> shape reads it: each
    /// position is moved as it is read, and normals the file lacks are computed from the moved positions, not moved
    /// after. Under a non-uniform scale the two differ (the angles between edges change); under a mirroring transform a
    /// triangle's corners keep their order, so its winding, and with it the front of a flat or computed normal, turns
    /// inside out, as in Mitsuba 3.9.1, the version of the reference images (later versions turn the winding back).
    /// The file's own normals move as normals do and give the front, so a mirrored mesh with them still faces out.
    /// </summary>
    public static Mesh Load(string path, bool faceNormals, Matrix4x4 toWorld, List<string>? warnings = null)
    {
        StreamReader reader;
        try
        {
            // A device or a pipe named as the OBJ is an error, not a hang: nothing of length 0 is opened (a pipe's
            // opening waits for a writer). The file is read a line at a time, whatever its size.
            if (SceneFiles.LooksEmpty(path)) throw new SceneLoadException(path, 0, "the OBJ file is empty, or not a regular file (a device or a pipe?)");
            reader = new StreamReader(path);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or ArgumentException or NotSupportedException)
        {
            throw Unreadable(path, e);
        }
        using (reader)
        {
            try
            {
                return Parse(reader, path, faceNormals, toWorld, warnings);
            }
            // while reading: only the reader's own failures (an ArgumentException here would be a bug, not the file's)
            catch (Exception e) when (e is IOException or UnauthorizedAccessException)
            {
                throw Unreadable(path, e);
            }
        }
    }

    private static SceneLoadException Unreadable(string path, Exception e) => new(path, 0, $"cannot read the OBJ file: {e.Message}");

    /// <summary>Parses OBJ text; <paramref name="file"/> names it in errors and is the mesh's name.</summary>
    public static Mesh Parse(string text, string file, bool faceNormals, List<string>? warnings = null) =>
        Parse(text, file, faceNormals, Matrix4x4.Identity, warnings);

    /// <summary>
    /// Parses OBJ text placed by <paramref name="toWorld"/> (see <see cref="Load(string, bool, Matrix4x4, List{string}?)"/>).
    /// Degenerate triangles are refused as the file gives them: one that only rounds to nothing once placed (a tiny
    /// triangle far from the origin) is loaded, as Mitsuba loads it, and no ray ever meets it.
    /// </summary>
    public static Mesh Parse(string text, string file, bool faceNormals, Matrix4x4 toWorld, List<string>? warnings = null) =>
        Parse(new StringReader(text), file, faceNormals, toWorld, warnings);

    private static Mesh Parse(TextReader reader, string file, bool faceNormals, Matrix4x4 toWorld, List<string>? warnings)
    {
        bool moved = !toWorld.IsIdentity;
        Matrix4x4 normalMatrix = Matrix4x4.Identity;
        if (moved)
        {
            if (!Matrix4x4.Invert(toWorld, out Matrix4x4 inverse))
                throw new SceneLoadException(file, 0, "the mesh's to_world cannot be inverted (it flattens the mesh)");
            normalMatrix = Matrix4x4.Transpose(inverse);
        }
        // As the file gives them (for its errors), and placed by toWorld (for the mesh).
        var positions = new List<Vector3>();
        var placed = moved ? new List<Vector3>() : positions;
        var normals = new List<Vector3>();
        int texCoords = 0;
        // The largest texture coordinate and normal index a face uses, and where: as in Mitsuba, a face may name those
        // defined later in the file (positions must come first), so they are checked once the whole file is read.
        (int Index, int Line) lastTexCoord = (-1, 0), lastNormal = (-1, 0);
        // One corner of a triangle: the position, texture coordinate and file's normal (-1: none) it uses.
        var corners = new List<Corner>();
        int triangles = 0;
        var unknown = new HashSet<string>(StringComparer.Ordinal);
        var polygon = new List<Corner>();
        bool warnedMixedNormals = false;
        int lineNumber = 0;
        var lines = new Lines(reader);
        while (lines.Next(out ReadOnlySpan<char> rawLine, out bool cut))
        {
            if (lineNumber < int.MaxValue) lineNumber++;
            ReadOnlySpan<char> line = rawLine;
            int hash = line.IndexOf('#');
            if (hash >= 0) line = line[..hash];
            line = line.Trim();
            if (line.IsEmpty) continue;
            var tokens = new Tokens(line);
            ReadOnlySpan<char> keyword = tokens.Next();
            if (cut && hash < 0 && keyword is "v" or "vn" or "vt" or "f")
                throw new SceneLoadException(file, lineNumber, $"a line longer than {MaxLineCharacters:N0} characters");
            switch (keyword)
            {
                case "v":
                    if (positions.Count >= MaxElements) throw new SceneLoadException(file, lineNumber, $"more than {MaxElements} vertices");
                    Vector3 p = ReadVector(ref tokens, file, lineNumber, "vertex position");
                    positions.Add(p);
                    if (moved)
                    {
                        p = Vector3.Transform(p, toWorld);
                        if (!float.IsFinite(p.X + p.Y + p.Z)) throw new SceneLoadException(file, lineNumber, $"vertex position is {p} once placed by to_world (too large for a float)");
                        placed.Add(p);
                    }
                    break;
                case "vn":
                    if (normals.Count >= MaxElements) throw new SceneLoadException(file, lineNumber, $"more than {MaxElements} normals");
                    if (faceNormals)
                    {
                        // Not used with face normals, and not read, as in Mitsuba (so a zero normal there is no error).
                        normals.Add(Vector3.Zero);
                        break;
                    }
                    Vector3 n = ReadVector(ref tokens, file, lineNumber, "vertex normal");
                    // Made of unit length in double precision, so that a long one (1e30) is not an overflow.
                    if (!TryNormalize(ref n)) throw new SceneLoadException(file, lineNumber, "vertex normal has zero length");
                    if (moved)
                    {
                        n = Vector3.TransformNormal(n, normalMatrix);
                        if (!TryNormalize(ref n)) throw new SceneLoadException(file, lineNumber, $"vertex normal is {n} once placed by to_world");
                    }
                    normals.Add(n);
                    break;
                case "vt":
                    // Not used (nothing is textured), but read, so that a broken one is an error as in Mitsuba: u, and v and
                    // w where given (Mitsuba reads u and v).
                    ReadFloat(ref tokens, file, lineNumber, "texture coordinate", "1 to 3 numbers");
                    for (int k = 0; k < 2 && tokens.HasMore; k++) ReadFloat(ref tokens, file, lineNumber, "texture coordinate", "1 to 3 numbers");
                    if (tokens.HasMore) throw new SceneLoadException(file, lineNumber, "texture coordinate has more than 3 numbers");
                    texCoords++;
                    break;
                case "f":
                    polygon.Clear();
                    while (tokens.HasMore)
                    {
                        if (polygon.Count >= 1024) throw new SceneLoadException(file, lineNumber, "a face with more than 1024 corners");
                        Corner corner = ReadCorner(tokens.Next(), positions.Count, texCoords, normals.Count, file, lineNumber);
                        if (corner.T > lastTexCoord.Index) lastTexCoord = (corner.T, lineNumber);
                        if (corner.N > lastNormal.Index) lastNormal = (corner.N, lineNumber);
                        polygon.Add(corner);
                    }
                    if (polygon.Count < 3)
                    {
                        // No area: Mitsuba drops such a face without a word.
                        warnings?.Add($"{file}:{lineNumber}: a face of {polygon.Count} corner{(polygon.Count == 1 ? "" : "s")} has no area; skipped");
                        break;
                    }
                    if (!warnedMixedNormals && MixesNormals(polygon))
                    {
                        // Mitsuba's reader keeps a face's first normal for corners that give none (obj.cpp), an accident of its
                        // code; here such a corner's normal is computed. Said once a file.
                        warnedMixedNormals = true;
                        warnings?.Add($"{file}:{lineNumber}: some of a face's corners give a normal and some do not; where one gives none it is computed here, while Mitsuba carries the face's previous one over");
                    }
                    int added = 0, flat = 0;
                    for (int i = 1; i + 1 < polygon.Count; i++)
                    {
                        Vector3 a = positions[polygon[0].V], b = positions[polygon[i].V], c = positions[polygon[i + 1].V];
                        Vector3 e1 = b - a, e2 = c - a;
                        // Rounding leaves a cross product near 1e-7 of |e|^2 for collinear corners; below 1e-6 the triangle has no area.
                        if (!(Vector3.Cross(e1, e2).Length() > 1e-6f * (e1.LengthSquared() + e2.LengthSquared())))
                        {
                            // A triangle the file gives is an error; a piece of a polygon's fan (a corner on an edge, a corner
                            // given twice) is skipped, as Mitsuba keeps it where no ray can meet it and its normals ignore it.
                            if (polygon.Count == 3) throw new SceneLoadException(file, lineNumber, $"degenerate triangle (corners {a}, {b}, {c} have no area)");
                            flat++;
                            continue;
                        }
                        if (triangles >= MaxElements) throw new SceneLoadException(file, lineNumber, $"more than {MaxElements} triangles");
                        corners.Add(polygon[0]);
                        corners.Add(polygon[i]);
                        corners.Add(polygon[i + 1]);
                        triangles++;
                        added++;
                    }
                    if (added == 0) throw new SceneLoadException(file, lineNumber, $"degenerate polygon (its {polygon.Count} corners have no area)");
                    if (flat > 0)
                        warnings?.Add($"{file}:{lineNumber}: {flat} of this polygon's {polygon.Count - 2} fan triangles have no area (a corner on an edge, or given twice); skipped");
                    break;
                case "o" or "g" or "s" or "usemtl" or "mtllib" or "l" or "p":
                    break;
                default:
                    if (unknown.Count < 8 && unknown.Add(keyword.ToString()))
                        warnings?.Add($"{file}:{lineNumber}: OBJ statement '{Shorten(keyword)}' is not supported; skipped");
                    break;
            }
        }
        if (lastTexCoord.Index >= texCoords)
            throw new SceneLoadException(file, lastTexCoord.Line, $"texture coordinate index {lastTexCoord.Index + 1} is out of range (the file has {texCoords})");
        if (lastNormal.Index >= normals.Count)
            throw new SceneLoadException(file, lastNormal.Line, $"normal index {lastNormal.Index + 1} is out of range (the file has {normals.Count})");
        if (triangles == 0) throw new SceneLoadException(file, 0, "the OBJ file has no faces");
        return Build(placed, normals, corners, faceNormals, Path.GetFileName(file));
    }

    /// <summary>True when some of a face's corners give a normal and some do not.</summary>
    private static bool MixesNormals(List<Corner> polygon)
    {
        foreach (Corner corner in polygon)
            if (corner.N >= 0 != polygon[0].N >= 0) return true;
        return false;
    }

    /// <summary>A face's corner: 0-based indices of its position, texture coordinate and normal in the file (-1: none given).</summary>
    private readonly record struct Corner(int V, int T, int N);

    /// <summary>
    /// Makes the mesh's vertex arrays: one vertex per distinct (position, texture coordinate, normal) triple, as
    /// Mitsuba's <c>obj</c> shape makes them, so a position whose corners differ in either is split into several vertices.
    /// </summary>
    /// <remarks>
    /// Where the file gives no normal, the vertex's normal is computed (<see cref="VertexNormals"/>) over the faces that
    /// share that vertex, as Mitsuba recomputes them after splitting: across a seam of texture coordinates (a cube
    /// whose every face has its own) the faces are not smoothed together, and each keeps its own flat normal.
    /// </remarks>
    private static Mesh Build(List<Vector3> positions, List<Vector3> fileNormals, List<Corner> corners, bool faceNormals, string name)
    {
        var indices = new int[corners.Count];
        if (faceNormals)
        {
            // Flat triangles need positions only; drop the vertices no face uses.
            var remap = new Dictionary<int, int>();
            var used = new List<Vector3>();
            for (int i = 0; i < corners.Count; i++)
            {
                if (!remap.TryGetValue(corners[i].V, out int index))
                {
                    index = used.Count;
                    remap[corners[i].V] = index;
                    used.Add(positions[corners[i].V]);
                }
                indices[i] = index;
            }
            return new Mesh(used, indices, null, faceNormals: true, name);
        }
        // With the file's normals, Mitsuba takes a triangle's front from them (the shading frame), not from the
        // order of its corners: a triangle wound against its normals is turned to agree with them.
        for (int t = 0; t + 2 < corners.Count; t += 3)
        {
            Corner a = corners[t], b = corners[t + 1], c = corners[t + 2];
            if (a.N < 0 && b.N < 0 && c.N < 0) continue;
            Vector3 shading = (a.N >= 0 ? fileNormals[a.N] : Vector3.Zero) + (b.N >= 0 ? fileNormals[b.N] : Vector3.Zero)
                + (c.N >= 0 ? fileNormals[c.N] : Vector3.Zero);
            Vector3 winding = Vector3.Cross(positions[b.V] - positions[a.V], positions[c.V] - positions[a.V]);
            if (Vector3.Dot(shading, winding) < 0) (corners[t + 1], corners[t + 2]) = (c, b);
        }
        var vertexOf = new Dictionary<Corner, int>();
        // Each mesh vertex's corner, in the order they are made.
        var vertexCorners = new List<Corner>();
        var meshPositions = new List<Vector3>();
        for (int i = 0; i < corners.Count; i++)
        {
            if (!vertexOf.TryGetValue(corners[i], out int index))
            {
                index = meshPositions.Count;
                vertexOf[corners[i]] = index;
                vertexCorners.Add(corners[i]);
                meshPositions.Add(positions[corners[i].V]);
            }
            indices[i] = index;
        }
        Vector3[]? computed = corners.Exists(c => c.N < 0) ? VertexNormals.AngleWeighted(meshPositions, indices) : null;
        var meshNormals = new List<Vector3>(meshPositions.Count);
        for (int v = 0; v < vertexCorners.Count; v++)
            meshNormals.Add(vertexCorners[v].N >= 0 ? fileNormals[vertexCorners[v].N] : computed![v]);
        return new Mesh(meshPositions, indices, meshNormals, faceNormals: false, name);
    }

    private static Vector3 ReadVector(ref Tokens tokens, string file, int line, string what)
    {
        float x = ReadFloat(ref tokens, file, line, what), y = ReadFloat(ref tokens, file, line, what), z = ReadFloat(ref tokens, file, line, what);
        return new Vector3(x, y, z);
    }

    private static float ReadFloat(ref Tokens tokens, string file, int line, string what, string needs = "3 numbers")
    {
        if (!tokens.HasMore) throw new SceneLoadException(file, line, $"{what} needs {needs}");
        ReadOnlySpan<char> token = tokens.Next();
        if (!float.TryParse(token, NumberStyles.Float, CultureInfo.InvariantCulture, out float value))
            throw new SceneLoadException(file, line, $"{what}: '{Shorten(token)}' is not a number");
        if (!float.IsFinite(value)) throw new SceneLoadException(file, line, $"{what}: '{Shorten(token)}' is not a finite number");
        return value;
    }

    /// <summary>Scales <paramref name="n"/> to unit length, in double precision; false where it has no direction (zero, or not finite).</summary>
    private static bool TryNormalize(ref Vector3 n)
    {
        double length = Math.Sqrt((double)n.X * n.X + (double)n.Y * n.Y + (double)n.Z * n.Z);
        if (!(length > 0) || !double.IsFinite(length)) return false;
        n = new Vector3((float)(n.X / length), (float)(n.Y / length), (float)(n.Z / length));
        return true;
    }

    /// <summary>One face corner <c>v</c>, <c>v/vt</c>, <c>v//vn</c> or <c>v/vt/vn</c>, as 0-based indices (-1: none).</summary>
    private static Corner ReadCorner(ReadOnlySpan<char> token, int positionCount, int texCoordCount, int normalCount, string file, int line)
    {
        int firstSlash = token.IndexOf('/');
        ReadOnlySpan<char> v = firstSlash < 0 ? token : token[..firstSlash];
        ReadOnlySpan<char> vt = default, vn = default;
        if (firstSlash >= 0)
        {
            ReadOnlySpan<char> rest = token[(firstSlash + 1)..];
            int secondSlash = rest.IndexOf('/');
            vt = secondSlash < 0 ? rest : rest[..secondSlash];
            if (secondSlash >= 0) vn = rest[(secondSlash + 1)..];
            if (vn.IndexOf('/') >= 0) throw new SceneLoadException(file, line, $"face corner '{Shorten(token)}' has too many '/'");
        }
        int position = Index(v, positionCount, "vertex", token, file, line, later: false);
        // A texture coordinate or normal may be defined later (checked at the end), and index 0 means none, as in Mitsuba.
        int texCoord = vt.IsEmpty ? -1 : Index(vt, texCoordCount, "texture coordinate", token, file, line, later: true);
        int normal = vn.IsEmpty ? -1 : Index(vn, normalCount, "normal", token, file, line, later: true);
        return new Corner(position, texCoord, normal);
    }

    /// <summary>
    /// A 1-based (or, negative, counted back) index as 0-based; with <paramref name="later"/> a positive index may lie past
    /// what is defined so far (its caller checks it at the end), and 0 is -1 (none).
    /// </summary>
    private static int Index(ReadOnlySpan<char> text, int count, string what, ReadOnlySpan<char> token, string file, int line, bool later)
    {
        if (!int.TryParse(text, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out int index) || (index == 0 && !later))
            throw new SceneLoadException(file, line, $"face corner '{Shorten(token)}': '{Shorten(text)}' is not a {what} index (1-based, or negative to count back)");
        if (index == 0) return -1;
        if (later && index > 0 && index <= MaxElements) return index - 1;
        // OBJ indices start at 1; -1 is the last one defined so far.
        long i = index > 0 ? index - 1L : count + (long)index;
        if (i < 0 || i >= count)
            throw new SceneLoadException(file, line, $"face corner '{Shorten(token)}': {what} index {index} is out of range (there are {count} so far)");
        return (int)i;
    }

    private static string Shorten(ReadOnlySpan<char> text)
    {
        var s = new string(text.Length > 40 ? text[..40] : text);
        var clean = new string(s.Select(c => char.IsControl(c) ? '?' : c).ToArray());
        return text.Length > 40 ? clean + "..." : clean;
    }

    /// <summary>
    /// The lines of a reader, read in blocks: a file of any size is read in a fixed buffer and one line's worth of text. Lines
    /// end where <c>MemoryExtensions.EnumerateLines</c> ends them (\n, \r, \r\n, form feed, NEL, LS, PS), as when a file was one string.
    /// Of a line past <see cref="MaxLineCharacters"/> the first that many characters are kept, and the rest passed over.
    /// </summary>
    private sealed class Lines(TextReader reader)
    {
        private static readonly SearchValues<char> Ends = SearchValues.Create("\n\r\f\u0085\u2028\u2029");
        private readonly char[] buffer = new char[1 << 16];
        private char[] line = new char[256];
        private int start, end, length;
        /// <summary>The last line ended with \r: a \n right after it ends nothing more.</summary>
        private bool afterCarriageReturn;

        /// <summary>The next line, without its end, and whether it was <paramref name="cut"/> short; false at the end of the text.</summary>
        public bool Next(out ReadOnlySpan<char> text, out bool cut)
        {
            length = 0;
            cut = false;
            bool any = false;
            while (true)
            {
                if (start == end)
                {
                    start = 0;
                    end = reader.Read(buffer, 0, buffer.Length);
                    if (end == 0)
                    {
                        text = line.AsSpan(0, length);
                        return any;
                    }
                }
                if (afterCarriageReturn)
                {
                    afterCarriageReturn = false;
                    if (buffer[start] == '\n')
                    {
                        start++;
                        continue;
                    }
                }
                any = true;
                ReadOnlySpan<char> rest = buffer.AsSpan(start, end - start);
                int stop = rest.IndexOfAny(Ends);
                cut |= Append(stop < 0 ? rest : rest[..stop]);
                if (stop < 0)
                {
                    start = end;
                    continue;
                }
                afterCarriageReturn = rest[stop] == '\r';
                start += stop + 1;
                text = line.AsSpan(0, length);
                return true;
            }
        }

        /// <summary>Adds a piece of the line, as much as fits under the longest kept; true when some did not fit.</summary>
        private bool Append(ReadOnlySpan<char> piece)
        {
            int room = MaxLineCharacters - length;
            bool overflow = piece.Length > room;
            if (overflow) piece = piece[..room];
            if (length + piece.Length > line.Length) Array.Resize(ref line, Math.Max(2 * line.Length, length + piece.Length));
            piece.CopyTo(line.AsSpan(length));
            length += piece.Length;
            return overflow;
        }
    }

    /// <summary>The white-space separated tokens of one line.</summary>
    private ref struct Tokens(ReadOnlySpan<char> line)
    {
        private ReadOnlySpan<char> rest = line;

        public readonly bool HasMore => !rest.TrimStart().IsEmpty;

        public ReadOnlySpan<char> Next()
        {
            rest = rest.TrimStart();
            int end = 0;
            while (end < rest.Length && !char.IsWhiteSpace(rest[end])) end++;
            ReadOnlySpan<char> token = rest[..end];
            rest = rest[end..];
            return token;
        }
    }
}
