using System.Numerics;
using System.Xml.Linq;
using PathTracing.Scenes.Wavefront;

namespace PathTracing.Scenes.Mitsuba;

public static partial class MitsubaLoader
{
    private sealed partial class Builder
    {
        private readonly Dictionary<(string, bool, Matrix4x4), Mesh> meshes = new();

        /// <summary>A shape, with its BSDF or its area emitter as the material.</summary>
        private void Shape(XElement element, Scene scene)
        {
            var plugin = new MitsubaPlugin(context, element);
            plugin.CheckChildren("bsdf", "emitter");
            Shape? made = plugin.Type switch
            {
                "rectangle" => Rectangle(plugin),
                "cube" => Cube(plugin),
                "sphere" => Sphere(plugin),
                "obj" => ObjMesh(plugin),
                "disk" => Disk(plugin),
                _ => null,
            };
            Shape shape = made ?? throw UnsupportedType(context, plugin, "rectangle", "cube", "sphere", "obj", "disk");
            try
            {
                shape.Validate();
            }
            catch (ArgumentException e)
            {
                throw context.Error(element, $"bad {plugin.Type}: {e.Message}");
            }

            var bsdfs = plugin.ChildrenOf("bsdf");
            var emitters = plugin.ChildrenOf("emitter");
            shape = WithVelocity(plugin, shape, emitters.Count > 0);
            if (bsdfs.Count > 1) throw context.Error(bsdfs[1].At, "a shape takes one <bsdf>");
            if (emitters.Count > 1) throw context.Error(emitters[1].At, "a shape takes one <emitter>");
            Material? bsdf = bsdfs.Count == 1 ? Material(bsdfs[0].Target) : null;
            Material material;
            if (emitters.Count == 1)
            {
                // Mitsuba attaches an emitter to one shape and refuses a second ("An endpoint can be only be attached to a single shape").
                if (emitterShapes.TryGetValue(emitters[0].Target, out XElement? first))
                    throw context.Error(emitters[0].At, $"this area emitter is already the emitter of the shape on {context.Where(first, emitters[0].At)}; an emitter belongs to one shape (as in Mitsuba): give each shape its own");
                emitterShapes[emitters[0].Target] = element;
                material = AreaLight(emitters[0].Target, plugin.DisplayName);
                // A light with a bsdf reflects as that bsdf does, as in Mitsuba (without one it reflects nothing).
                if (bsdf is not null) material = bsdf.With(emittance: material.emittance, name: material.Name);
            }
            else
            {
                // Mitsuba gives a shape without a BSDF a diffuse one of reflectance 0.5.
                material = bsdf ?? new Material { albedo = new Vector3(0.5f), TwoSided = false, Name = "default diffuse" };
            }
            plugin.WarnUnused();
            try
            {
                scene.Add(shape, material, plugin.Id ?? $"{plugin.Type} (line {MitsubaContext.Line(element)})");
            }
            catch (ArgumentException e)
            {
                throw context.Error(element, e.Message);
            }
        }

        private static bool FlipNormals(MitsubaPlugin plugin) => plugin.Boolean("flip_normals", false);

        /// <summary>
        /// This project's extension, not Mitsuba's (which has no moving shapes): a shape's <c>&lt;vector name="velocity"&gt;</c>
        /// moves it by time * velocity, so that the sensor's shutter blurs it (docs/SCENE-FILES.md). None, or zero: it stays still.
        /// </summary>
        private Shape WithVelocity(MitsubaPlugin plugin, Shape shape, bool emits)
        {
            Vector3 velocity = plugin.Point("velocity", Vector3.Zero);
            if (velocity == Vector3.Zero) return shape;
            if (emits) throw context.Error(plugin.At("velocity"), "a shape with an area emitter cannot move: moving lights are not supported");
            return new Moving(shape, velocity);
        }

        private Shape Rectangle(MitsubaPlugin plugin)
        {
            Matrix4x4 toWorld = plugin.Transform("to_world");
            // Flipping z first turns the normal around; FromTransform keeps the transformed +z as the front.
            if (FlipNormals(plugin)) toWorld = Transforms.Scale(1, 1, -1) * toWorld;
            return PathTracing.Rectangle.FromTransform(toWorld);
        }

        private Shape Cube(MitsubaPlugin plugin)
        {
            return new Box(plugin.Transform("to_world"), inward: FlipNormals(plugin));
        }

        /// <summary>
        /// A sphere of <c>center</c> and <c>radius</c>, moved by <c>to_world</c>. One that does more than rotate, scale uniformly
        /// and translate (a non-uniform scale, a shear, or a rotation about an axis that is not of unit length, which
        /// Mitsuba does not normalise) gets a warning, and the sphere Mitsuba 3.9.1 then makes: centred where to_world
        /// puts the centre, of the radius to_world gives the x axis (its sphere.cpp: the norm of to_world * (radius, 0, 0)).
        /// </summary>
        private Shape Sphere(MitsubaPlugin plugin)
        {
            Vector3 center = plugin.Point("center", Vector3.Zero);
            float radius = plugin.Float("radius", 1);
            if (!(radius != 0) || !float.IsFinite(radius)) throw context.Error(plugin.Element, $"radius {radius} must be a non-zero number");
            // A negative radius mirrors the sphere (Mitsuba scales it by the radius): inside out, like a mirroring to_world.
            bool mirrored = radius < 0;
            radius = MathF.Abs(radius);
            Matrix4x4 m = plugin.Transform("to_world");
            // Mitsuba's radius is the length to_world gives the x axis.
            float scale = new Vector3(m.M11, m.M12, m.M13).Length();
            if (!(scale > 0))
                throw context.Error(plugin.Element, "a sphere's to_world shrinks its x axis to nothing (degenerate sphere)");
            // The renderer squares the radius, and a distant centre makes its hit distances overflow.
            Vector3 placed = Vector3.Transform(center, m);
            if (!(radius * scale <= MitsubaLimits.MaxMagnitude) || !MitsubaLimits.WithinMagnitude(placed))
                throw context.Error(plugin.Element, $"a sphere of radius {radius * scale:G3} at {placed} (after to_world) is larger or farther than {MitsubaLimits.MaxMagnitude:G3}: its hit distances would overflow a float");
            if (!MitsubaTransform.IsRotationTimes(m, scale, 1e-4f))
                context.Warn(plugin.Element, $"a sphere's to_world should only scale uniformly, rotate and translate; as Mitsuba does, the sphere keeps the radius along its x axis ({radius * scale:G5})");
            // As in Mitsuba, a mirroring to_world turns the sphere inside out, and flip_normals turns it back.
            return new PathTracing.Sphere(placed, radius * scale, inward: FlipNormals(plugin) ^ (m.GetDeterminant() < 0) ^ mirrored);
        }

        /// <summary>Triangles of the fan a disk becomes.</summary>
        private const int DiskSegments = 256;

        /// <summary>
        /// Mitsuba's disk, the unit disk of the xy-plane facing +z moved by <c>to_world</c>, as a fan of
        /// <see cref="DiskSegments"/> flat triangles. Their corners lie a little outside the circle, so that the fan's
        /// area, and a disk light's power, is the disk's exactly; its outline is off the circle by less than 1e-4 of the
        /// radius. As a light it is one light, its triangles picked by their area (<see cref="Scene.RandomPointOnLight"/>).
        /// </summary>
        private Shape Disk(MitsubaPlugin plugin)
        {
            Matrix4x4 toWorld = plugin.Transform("to_world");
            // Only the disk's own plane matters (a flattened z, as a rectangle allows, leaves the disk a disk).
            float spread = Vector3.Cross(Vector3.TransformNormal(Vector3.UnitX, toWorld), Vector3.TransformNormal(Vector3.UnitY, toWorld)).Length();
            if (!(spread > 0) || !float.IsFinite(spread))
                throw context.Error(plugin.Element, "a disk's to_world flattens it to a line or a point (degenerate disk)");
            double step = 2 * Math.PI / DiskSegments;
            double ring = Math.Sqrt(Math.PI / (DiskSegments / 2.0 * Math.Sin(step)));
            var positions = new Vector3[DiskSegments + 1];
            var indices = new int[3 * DiskSegments];
            for (int k = 0; k < DiskSegments; k++)
            {
                positions[k + 1] = new Vector3((float)(ring * Math.Cos(k * step)), (float)(ring * Math.Sin(k * step)), 0);
                (indices[3 * k], indices[3 * k + 1], indices[3 * k + 2]) = (0, k + 1, (k + 1) % DiskSegments + 1);
            }
            Mesh disk = new Mesh(positions, indices, null, faceNormals: true, plugin.Id ?? "disk").Transformed(toWorld);
            return FlipNormals(plugin) ? disk.Flipped() : disk;
        }

        private Shape ObjMesh(MitsubaPlugin plugin)
        {
            string filename = plugin.String("filename") ?? throw context.Error(plugin.Element, "an obj shape needs <string name=\"filename\">");
            bool faceNormals = plugin.Boolean("face_normals", false);
            plugin.Boolean("flip_tex_coords", true); // Texture coordinates are not used, so their orientation does not matter.
            Matrix4x4 toWorld = plugin.Transform("to_world");
            float determinant = toWorld.GetDeterminant();
            // Normals move by the inverse transpose, which a flattening transform does not have.
            if (!(MathF.Abs(determinant) > 0) || !float.IsFinite(determinant))
                throw context.Error(plugin.Element, "an obj's to_world must be invertible (it flattens the mesh)");
            // For an included file, failing its own folder, beside the scene (where Mitsuba looks).
            string file = FindFile(plugin.Element, filename, "OBJ", orBesideScene: true);
            // Placed as it is read, as Mitsuba does (see ObjLoader.Load): the same file under another to_world is read again.
            if (!meshes.TryGetValue((file, faceNormals, toWorld), out Mesh? placed))
            {
                placed = ObjLoader.Load(file, faceNormals, toWorld, context.Warnings);
                meshes[(file, faceNormals, toWorld)] = placed;
            }
            return FlipNormals(plugin) ? placed.Flipped() : placed;
        }
    }
}
