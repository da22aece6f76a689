using System.Numerics;
using PathTracing.Scenes;
using PathTracing.Scenes.Wavefront;
using Xunit;

namespace PathTracing.Tests.Scenes;

/// <summary>The OBJ reader: every face form, fan triangulation, normals as Mitsuba makes them, and one error per bad line.</summary>
public sealed class ObjLoaderTests
{
    private const string Square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

    private static Mesh Parse(string text, bool faceNormals = false, List<string>? warnings = null) =>
        ObjLoader.Parse(text, "test.obj", faceNormals, warnings);

    private static SceneLoadException Fails(string text, int line, string problem)
    {
        var e = Assert.Throws<SceneLoadException>(() => Parse(text));
        Assert.Equal("test.obj", e.File);
        Assert.Equal(line, e.Line);
        Assert.Contains(problem, e.Message);
        return e;
    }

    [Fact]
    public void A_triangle_wound_against_its_file_normals_is_turned_to_face_them_as_Mitsuba_does()
    {
        static float WindingZ(Mesh mesh)
        {
            IReadOnlyList<Vector3> p = mesh.Positions;
            IReadOnlyList<int> i = mesh.Indices;
            return Vector3.Cross(p[i[1]] - p[i[0]], p[i[2]] - p[i[0]]).Z;
        }
        // Clockwise seen from +z, with normals that say +z: Mitsuba's front (its shading frame) is the normals' side.
        const string Clockwise = Square + "vn 0 0 1\nf 1//1 3//1 2//1\n";
        Assert.True(WindingZ(Parse(Clockwise)) > 0);
        // Agreeing corners are left as they are; with face_normals the file's normals are not used and the winding stands.
        Assert.True(WindingZ(Parse(Square + "vn 0 0 1\nf 1//1 2//1 3//1\n")) > 0);
        Assert.True(WindingZ(Parse(Clockwise, faceNormals: true)) < 0);
        Assert.True(WindingZ(Parse(Square + "f 1 3 2\n")) < 0);
    }

    [Fact]
    public void A_file_that_never_ends_is_an_error_not_a_hang()
    {
        // A device named as the OBJ (here the endless /dev/zero, where the system has one): read up to a limit, then refused.
        if (!File.Exists("/dev/zero")) Assert.Skip("this system has no /dev/zero");
        var e = Assert.Throws<SceneLoadException>(() => ObjLoader.Load("/dev/zero", faceNormals: false));
        Assert.Contains("not a regular file", e.Message);
        // A named pipe with no writer, whose opening would wait for ever (where the system can make one).
        string dir = Directory.CreateTempSubdirectory("pathtracer-fifo").FullName;
        string mesh = Path.Combine(dir, "mesh.obj"), scene = Path.Combine(dir, "scene.xml");
        try
        {
            using var mkfifo = System.Diagnostics.Process.Start("mkfifo", [mesh, scene]);
            mkfifo.WaitForExit();
            if (mkfifo.ExitCode != 0) Assert.Skip("this system cannot make a named pipe");
            Assert.Contains("not a regular file", Assert.Throws<SceneLoadException>(() => ObjLoader.Load(mesh, faceNormals: false)).Message);
            Assert.Contains("not a regular file", Assert.Throws<SceneLoadException>(() => SceneLibrary.Load(scene)).Message);
        }
        finally
        {
            Directory.Delete(dir, recursive: true);
        }
    }

    [Fact]
    public void Polygons_are_split_into_triangle_fans()
    {
        Mesh quad = Parse(Square + "f 1 2 3 4\n", faceNormals: true);
        Assert.Equal([0, 1, 2, 0, 2, 3], quad.Indices);
        Mesh pentagon = Parse(Square + "v 0.5 1.5 0\nf 1 2 3 5 4\n", faceNormals: true);
        Assert.Equal(3, pentagon.TriangleCount);
    }

    [Fact]
    public void All_four_corner_forms_and_negative_indices_name_the_same_vertices()
    {
        string header = Square + "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n";
        int[] expected = Parse(header + "f 1 2 3\n").Indices.ToArray();
        Assert.Equal(expected, Parse(header + "f 1/1 2/2 3/3\n").Indices);
        Assert.Equal(expected, Parse(header + "f 1//1 2//1 3//1\n").Indices);
        Assert.Equal(expected, Parse(header + "f 1/1/1 2/2/1 3/3/1\n").Indices);
        Mesh relative = Parse(header + "f -4 -3 -2\n");
        Assert.Equal(new Vector3(1, 1, 0), relative.Positions[relative.Indices[2]]);
    }

    [Fact]
    public void Comments_groups_and_materials_are_skipped_and_unknown_statements_warn()
    {
        var warnings = new List<string>();
        Mesh mesh = Parse("# a comment\nmtllib a.mtl\no thing\ng group\ns 1\nusemtl red\n" + Square + "f 1 2 3 # trailing\nl 1 2\n", warnings: warnings);
        Assert.Equal(1, mesh.TriangleCount);
        Assert.Empty(warnings);
        Parse(Square + "f 1 2 3\ncstype bezier\n", warnings: warnings);
        Assert.Contains(warnings, w => w.Contains("test.obj:6") && w.Contains("'cstype'"));
    }

    [Fact]
    public void Face_normals_make_flat_triangles()
    {
        Mesh mesh = Parse(Square + "vn 0 0 1\nf 1//1 2//1 3//1\n", faceNormals: true);
        Assert.True(mesh.FaceNormals);
        Assert.Null(mesh.Normals);
        Assert.Equal(3, mesh.Positions.Count);
    }

    [Fact]
    public void A_position_with_different_normals_is_split_into_one_vertex_per_normal()
    {
        // Two faces of a cube meeting at the edge 1-2, each with its own normal.
        Mesh mesh = Parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 1 0 -1\nv 1 1 -1\nvn 0 0 1\nvn 1 0 0\nf 1//1 2//1 3//1\nf 2//2 4//2 5//2 3//2\n");
        Assert.Equal(3 + 4, mesh.Positions.Count);
        Assert.Equal(mesh.Positions.Count, mesh.Normals!.Count);
        Assert.Equal(Vector3.UnitZ, mesh.Normals[mesh.Indices[1]]);
        Assert.Equal(Vector3.UnitX, mesh.Normals[mesh.Indices[3]]);
        Assert.Equal(mesh.Positions[mesh.Indices[1]], mesh.Positions[mesh.Indices[3]]);
    }

    [Fact]
    public void Without_normals_each_vertex_gets_the_angle_weighted_mean_of_its_faces_normals()
    {
        // At the origin: face A (normal +z) has a 90 degree corner, face B (normal +y) a 45 degree one, and both
        // have area 1/2. Angle weights give (0, pi/4, pi/2) ~ (0, 1, 2); area weights would give (0, 1, 1).
        Mesh mesh = Parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nf 1 2 3\nf 1 4 5\n");
        Vector3 n = mesh.Normals![mesh.Indices[0]];
        Vector3 expected = Vector3.Normalize(new Vector3(0, 1, 2));
        Assert.True(Vector3.Distance(expected, n) < 1e-5f, $"expected {expected}, got {n}");
        Assert.Equal(mesh.Indices[0], mesh.Indices[3]); // one position, one computed normal: not split
    }

    /// <summary>
    /// Normals the file lacks are computed from the positions once to_world has placed them, as Mitsuba computes them:
    /// a non-uniform scale changes the angles that weigh them. The geometry of the test above stretched 3 times along
    /// x: face B's corner at the origin opens from 45 degrees to acos(1 / sqrt 10) = 71.6, face A's stays 90. Scaling
    /// the normal computed before (0, pi/4, pi/2) as a normal would give another direction.
    /// </summary>
    [Fact]
    public void Computed_normals_are_computed_after_to_world_places_the_positions()
    {
        Mesh mesh = ObjLoader.Parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nf 1 2 3\nf 1 4 5\n", "test.obj", false, Matrix4x4.CreateScale(3, 1, 1));
        Vector3 n = mesh.Normals![mesh.Indices[0]];
        Vector3 expected = Vector3.Normalize(new Vector3(0, MathF.Acos(1 / MathF.Sqrt(10)), MathF.PI / 2));
        Assert.True(Vector3.Distance(expected, n) < 1e-5f, $"expected {expected}, got {n}");
        Assert.Equal(new Vector3(3, 0, 1), mesh.Positions[mesh.Indices[5]]);
    }

    /// <summary>
    /// A triangle is refused as degenerate by the file's own numbers: a tiny one that rounds to nothing only once to_world
    /// moves it far from the origin (here 1 mm at 100 km) is loaded, as Mitsuba loads it, where a degenerate one in the file fails.
    /// </summary>
    [Fact]
    public void Degenerate_triangles_are_judged_before_to_world_places_them()
    {
        const string TinyAndLarge = "v 0 0 0\nv 0.001 0 0\nv 0 0.001 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 4 5\n";
        Mesh far = ObjLoader.Parse(TinyAndLarge, "test.obj", false, Matrix4x4.CreateTranslation(1e5f, 1e5f, 0));
        Assert.Equal(2, far.TriangleCount);
        Assert.Equal(new Vector3(1e5f, 1e5f, 0), far.Positions[far.Indices[0]]);
        Fails("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", 4, "degenerate triangle");
    }

    /// <summary>
    /// A mirroring to_world, as Mitsuba 3.9.1 (the references' version) reads an OBJ: the corners keep their order,
    /// so a flat triangle's front, which its winding gives, is not the mirror image of its front. A triangle in the
    /// xy-plane facing +z, mirrored in z, still faces +z. With the file's normals, which move as normals (to -z), the
    /// front is theirs.
    /// </summary>
    [Fact]
    public void A_mirroring_to_world_keeps_the_winding_and_the_file_normals_give_the_front()
    {
        Matrix4x4 mirror = Matrix4x4.CreateScale(1, 1, -1);
        static Vector3 Winding(Mesh mesh)
        {
            IReadOnlyList<Vector3> p = mesh.Positions;
            IReadOnlyList<int> i = mesh.Indices;
            return Vector3.Normalize(Vector3.Cross(p[i[1]] - p[i[0]], p[i[2]] - p[i[0]]));
        }
        Mesh flat = ObjLoader.Parse(Square + "f 1 2 3\n", "test.obj", true, mirror);
        Assert.Equal(Vector3.UnitZ, Winding(flat));
        Mesh computed = ObjLoader.Parse(Square + "f 1 2 3\n", "test.obj", false, mirror);
        Assert.Equal(Vector3.UnitZ, Winding(computed));
        Assert.Equal(Vector3.UnitZ, computed.Normals![computed.Indices[0]]);
        Mesh withNormals = ObjLoader.Parse(Square + "vn 0 0 1\nf 1//1 2//1 3//1\n", "test.obj", false, mirror);
        Assert.Equal(-Vector3.UnitZ, Winding(withNormals));
        Assert.Equal(-Vector3.UnitZ, withNormals.Normals![withNormals.Indices[0]]);
    }

    /// <summary>
    /// Mitsuba splits vertices by position and texture coordinate before it computes normals, so faces that meet along a
    /// seam of texture coordinates are not smoothed together. A cube whose every face has its own four texture
    /// coordinates (as exporters write one) is then flat: each corner's normal is its face's. Without the texture
    /// coordinates the same cube is smooth, each corner's normal along the cube's diagonal.
    /// </summary>
    [Theory]
    [InlineData(true)]
    [InlineData(false)]
    public void Computed_normals_do_not_smooth_across_a_seam_of_texture_coordinates(bool withTexCoords)
    {
        var obj = new System.Text.StringBuilder();
        for (int i = 0; i < 8; i++) obj.Append($"v {2 * (i & 1) - 1} {2 * ((i >> 1) & 1) - 1} {2 * (i >> 2) - 1}\n");
        // Outward-wound faces -x, +x, -y, +y, -z, +z, with texture coordinates 4f + 1 .. 4f + 4 for face f.
        int[][] faces = [[0, 4, 6, 2], [1, 3, 7, 5], [0, 1, 5, 4], [2, 6, 7, 3], [0, 2, 3, 1], [4, 5, 7, 6]];
        for (int t = 0; t < 4 * faces.Length; t++) obj.Append($"vt {t % 2} {t / 2 % 2}\n");
        for (int f = 0; f < faces.Length; f++)
            obj.Append("f " + string.Join(' ', faces[f].Select((v, k) => withTexCoords ? $"{v + 1}/{4 * f + k + 1}" : $"{v + 1}")) + "\n");
        Mesh mesh = Parse(obj.ToString());
        for (int t = 0; t < mesh.TriangleCount; t++)
        {
            Vector3 a = mesh.Positions[mesh.Indices[3 * t]], b = mesh.Positions[mesh.Indices[3 * t + 1]], c = mesh.Positions[mesh.Indices[3 * t + 2]];
            Vector3 face = Vector3.Normalize(Vector3.Cross(b - a, c - a));
            for (int k = 0; k < 3; k++)
            {
                int vertex = mesh.Indices[3 * t + k];
                Vector3 expected = withTexCoords ? face : Vector3.Normalize(mesh.Positions[vertex]);
                Assert.True(Vector3.Distance(expected, mesh.Normals![vertex]) < 1e-5f, $"triangle {t} corner {k}: expected {expected}, got {mesh.Normals[vertex]}");
            }
        }
        Assert.Equal(withTexCoords ? 24 : 8, mesh.Positions.Count);
    }

    /// <summary>
    /// What Mitsuba's obj reader accepts, read as it reads it: texture coordinates and normals defined after the faces
    /// that use them, a texture coordinate or normal index of 0 (none), a face of fewer than three corners (dropped;
    /// here with a warning), and with face_normals a normal of zero length (never read).
    /// </summary>
    [Fact]
    public void Files_Mitsuba_reads_load_as_it_reads_them()
    {
        Mesh later = Parse(Square + "f 1//1 2//1 3//1\nvn 0 0 1\n");
        Assert.Equal(Vector3.UnitZ, later.Normals![later.Indices[0]]);
        Mesh zero = Parse(Square + "vt 0 0\nf 1/0 2/1/0 3\n");
        Assert.Equal(1, zero.TriangleCount);
        var warnings = new List<string>();
        Mesh dropped = Parse(Square + "f 1 2\nf 1 2 3\n", warnings: warnings);
        Assert.Equal(1, dropped.TriangleCount);
        Assert.Contains(warnings, w => w.Contains("test.obj:5: a face of 2 corners has no area; skipped"));
        Assert.Equal(1, Parse(Square + "vn 0 0 0\nf 1//1 2//1 3//1\n", faceNormals: true).TriangleCount);
        Fails(Square + "vn 0 0 0\nf 1//1 2//1 3//1\n", 5, "zero length");
    }

    /// <summary>
    /// A polygon with a corner on an edge, or one given twice, is valid, and Mitsuba draws it: the fan's pieces with no area are
    /// skipped (with a warning) where a triangle the file gives with no area is an error. Texture coordinates are read (1 to 3
    /// numbers), so a broken one is an error, as in Mitsuba; a very long normal is made of unit length, not an overflow.
    /// </summary>
    [Fact]
    public void Polygons_with_flat_fan_pieces_and_unusual_lines_load_as_Mitsuba_reads_them()
    {
        var warnings = new List<string>();
        Mesh pentagon = Parse("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nf 1 2 3 4 5\n", warnings: warnings);
        Assert.Equal(2, pentagon.TriangleCount);
        Assert.Contains(warnings, w => w.Contains("test.obj:6: 1 of this polygon's 3 fan triangles have no area"));
        Assert.Equal(1, Parse(Square + "f 1 2 3 3\n").TriangleCount);
        Fails("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3 4\n", 5, "degenerate polygon (its 4 corners have no area)");
        Assert.Equal(1, Parse(Square + "vt 0.5\nvt 0.5 0.5 0\nf 1/1 2/2 3/2\n").TriangleCount);
        Fails(Square + "vt abc def\nf 1/1 2/1 3/1\n", 5, "texture coordinate: 'abc' is not a number");
        Fails(Square + "vt\nf 1/1 2/1 3/1\n", 5, "texture coordinate needs 1 to 3 numbers");
        Fails(Square + "vt 0 0 0 0\n", 5, "more than 3 numbers");
        Mesh longNormal = Parse(Square + "vn 0 0 1e30\nf 1//1 2//1 3//1\n");
        Assert.Equal(Vector3.UnitZ, longNormal.Normals![0]);
        warnings.Clear();
        Mesh mixed = Parse(Square + "vn 1 0 0\nf 1//1 2 3\nf 1//1 3 4\n", warnings: warnings);
        Assert.Single(warnings, w => w.Contains("test.obj:6: some of a face's corners give a normal and some do not"));
        Assert.Equal(Vector3.UnitZ, mixed.Normals![mixed.Indices[1]]);
    }

    /// <summary>
    /// A file is read a line at a time in blocks of 65,536 characters, so a file of any size loads: a line and a \r\n that
    /// straddle two blocks, \r alone and \n alone all end lines as they would in one string, with the same line numbers.
    /// Of an endless line only the first million characters are kept.
    /// </summary>
    [Fact]
    public void Lines_of_every_ending_across_read_blocks_read_as_one_string_does()
    {
        string body = Square + "f 1 2 3\nf 1 3 4\nf 1 2 9\n";
        foreach (int shift in new[] { 0, 1, 2 })
        {
            // A comment long enough that the \r\n after it falls at the block's end (shift 0: \r last in the block).
            string padding = "#" + new string('x', (1 << 16) - 3 + shift);
            string crlf = (padding + "\n" + body).Replace("\n", "\r\n");
            string path = Path.Combine(Path.GetTempPath(), $"pathtracer-crlf-{Guid.NewGuid():N}.obj");
            File.WriteAllText(path, crlf);
            try
            {
                var e = Assert.Throws<SceneLoadException>(() => ObjLoader.Load(path, faceNormals: false));
                Assert.Equal(8, e.Line);
                File.WriteAllText(path, padding + "\r" + body.Replace("\n", "\r").Replace("f 1 2 9\r", ""));
                Mesh mesh = ObjLoader.Load(path, faceNormals: true);
                Assert.Equal(Parse(Square + "f 1 2 3\nf 1 3 4", faceNormals: true).Indices, mesh.Indices);
            }
            finally
            {
                File.Delete(path);
            }
        }
        // Form feed, NEL, LS and PS end lines too, as in a string's EnumerateLines.
        foreach (char end in "\f\u0085\u2028\u2029")
            Assert.Equal(2, Parse($"v 0 0 0{end}v 1 0 0\nv 0 1 0\nv 1 1 0{end}f 1 2 3{end}f 1 3 4\n").TriangleCount);
        // Of a line over a million characters the rest is passed over: a comment so long loads, a statement so long is an error.
        Assert.Equal(1, Parse("# " + new string('x', 1 << 21) + "\n" + Square + "f 1 2 3\n").TriangleCount);
        Fails(Square + "f 1 2 3" + new string(' ', 1 << 20) + "4\n", 5, "a line longer than 1,048,576 characters");
    }

    [Fact]
    public void Bad_lines_fail_with_the_line_number()
    {
        Fails(Square + "f 1 2 9\n", 5, "vertex index 9 is out of range");
        Fails(Square + "f 1 2 -5\n", 5, "vertex index -5 is out of range");
        Fails(Square + "f 0 1 2\n", 5, "is not a vertex index");
        Fails(Square + "f 1//3 2 3\n", 5, "normal index 3 is out of range");
        Fails(Square + "f 1/2 2 3\n", 5, "texture coordinate index 2 is out of range (the file has 0)");
        Fails("v 0 0 x\n", 1, "'x' is not a number");
        Fails("v 0 0\n", 1, "needs 3 numbers");
        Fails("v 0 nan 0\n", 1, "not a finite number");
        Fails("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", 4, "degenerate triangle");
        Fails("v 0 0 0\nv 0 0 0\nv 0 1 0\nf 1 2 3\n", 4, "degenerate triangle");
        Fails("vn 0 0 0\n", 1, "zero length");
        Fails(Square, 0, "no faces");
        Fails(Square + "f 1/2/3/4 2 3\n", 5, "too many '/'");
        Assert.Equal(0, Assert.Throws<SceneLoadException>(() => ObjLoader.Load("/nonexistent/a.obj", false)).Line);
    }

    /// <summary>
    /// icosphere.obj is a closed mesh whose vertices lie on the unit sphere, so it lies between the sphere and the
    /// sphere of its smallest face distance r_min: its area and volume are between those spheres', and a ray
    /// that hits the analytic sphere hits the mesh at a radius in [r_min, 1] (or misses it only if the ray passes
    /// outside r_min), while a ray that misses the unit sphere misses the mesh. Rays come from outside, through
    /// <see cref="Scene.Intersect"/>, so this also checks the mesh in the BVH.
    /// </summary>
    [Fact]
    public void Icosphere_mesh_agrees_with_the_analytic_sphere_within_its_facet_depth()
    {
        Mesh mesh = ObjLoader.Load(SceneFiles.PathOf("icosphere.obj"), faceNormals: true);
        Assert.Equal(1280, mesh.TriangleCount);
        foreach (Vector3 p in mesh.Positions) Assert.Equal(1f, p.Length(), 1e-5f);
        double area = 0, volume = 0, rMin = 1;
        for (int t = 0; t < mesh.TriangleCount; t++)
        {
            Vector3 a = mesh.Positions[mesh.Indices[3 * t]], b = mesh.Positions[mesh.Indices[3 * t + 1]], c = mesh.Positions[mesh.Indices[3 * t + 2]];
            Vector3 cross = Vector3.Cross(b - a, c - a);
            area += cross.Length() / 2;
            volume += Vector3.Dot(a, Vector3.Cross(b, c)) / 6; // positive for every face: the winding faces out
            rMin = Math.Min(rMin, Vector3.Dot(a, Vector3.Normalize(cross)));
        }
        Assert.InRange(rMin, 0.98, 1);
        Assert.InRange(area, 4 * Math.PI * rMin * rMin, 4 * Math.PI);
        Assert.InRange(volume, 4 * Math.PI / 3 * rMin * rMin * rMin, 4 * Math.PI / 3);

        var meshScene = new Scene("icosphere");
        meshScene.Add(mesh, Material.Diffuse(Vector3.One));
        var sphereScene = new Scene("sphere");
        sphereScene.Add(new Sphere(Vector3.Zero, 1), Material.Diffuse(Vector3.One));
        meshScene.Prepare();
        sphereScene.Prepare();
        var rng = new Rng(5, 0, 0);
        int both = 0;
        for (int i = 0; i < 20000; i++)
        {
            Vector3 O = 3 * RandomDirection(ref rng);
            Vector3 target = 1.1f * new Vector3(rng.RandomFloat() * 2 - 1, rng.RandomFloat() * 2 - 1, rng.RandomFloat() * 2 - 1);
            Vector3 D = Vector3.Normalize(target - O);
            Ray onMesh = new(O, D), onSphere = new(O, D);
            meshScene.Intersect(ref onMesh);
            sphereScene.Intersect(ref onSphere);
            float miss = Vector3.Cross(D, -O).Length(); // distance of the centre from the ray's line
            if (!onSphere.Hit)
            {
                Assert.False(onMesh.Hit, $"ray {i} misses the sphere but hits the mesh");
                continue;
            }
            if (!onMesh.Hit)
            {
                Assert.True(miss >= rMin - 1e-5, $"ray {i} passes {miss} from the centre, inside r_min {rMin}, but misses the mesh");
                continue;
            }
            both++;
            Assert.InRange(onMesh.I.Length(), rMin - 1e-5, 1 + 1e-5);
            Assert.True(onMesh.t >= onSphere.t - 1e-5f, $"ray {i} meets the mesh before the sphere around it");
            Assert.False(onMesh.BackFacing);
        }
        Assert.True(both > 5000, $"only {both} rays hit both");
    }

    /// <summary>Without face_normals, the icosphere's computed vertex normals are nearly radial: much closer to the sphere's normal than its facets'.</summary>
    [Fact]
    public void Smooth_icosphere_normals_are_close_to_the_spheres()
    {
        Mesh smooth = ObjLoader.Load(SceneFiles.PathOf("icosphere.obj"), faceNormals: false);
        Assert.Equal(642, smooth.Positions.Count);
        for (int i = 0; i < smooth.Positions.Count; i++)
            Assert.True(Vector3.Dot(Vector3.Normalize(smooth.Positions[i]), smooth.Normals![i]) > 0.9999f, $"vertex {i}");
    }

    private static Vector3 RandomDirection(ref Rng rng)
    {
        float z = 1 - 2 * rng.RandomFloat(), phi = 2 * MathF.PI * rng.RandomFloat(), s = MathF.Sqrt(1 - z * z);
        return new Vector3(s * MathF.Cos(phi), s * MathF.Sin(phi), z);
    }
}
