using System.Numerics;
using System.Xml.Linq;

namespace PathTracing.Scenes.Mitsuba;

public static partial class MitsubaLoader
{
    private sealed partial class Builder
    {
        /// <summary>
        /// The <c>perspective</c> sensor, or <c>thinlens</c> (the same with a lens), with its <c>film</c> and <c>sampler</c>:
        /// the camera, the image size and the sample count.
        /// </summary>
        private void Sensor(XElement element, Scene scene)
        {
            var plugin = new MitsubaPlugin(context, element);
            if (plugin.Type is not ("perspective" or "thinlens")) Unsupported(context, plugin, "perspective", "thinlens");
            plugin.CheckChildren("film", "sampler");
            // An off-centre principal point shifts the image: refused, not warned about.
            foreach (string offset in (string[])["principal_point_offset_x", "principal_point_offset_y"])
                if (plugin.Float(offset, 0) != 0)
                    throw context.Error(plugin.At(offset), $"{offset} is not supported; the image is centred on the view direction");
            if (plugin.Has("fov") && plugin.Has("focal_length"))
                throw context.Error(plugin.At("focal_length"), "give either a field of view ('fov') or a focal length ('focal_length'), not both");
            // Mitsuba reads fov_axis only with a fov (a focal length always sets the diagonal), and refuses it otherwise.
            if (plugin.Has("fov_axis") && !plugin.Has("fov"))
                throw context.Error(plugin.At("fov_axis"), "fov_axis needs a fov; without one the focal length (50mm unless given) sets the diagonal angle");
            float fov;
            string axisName;
            if (plugin.Has("fov"))
            {
                fov = plugin.Float("fov", 90);
                axisName = (plugin.String("fov_axis") ?? "x").ToLowerInvariant(); // Mitsuba ignores its case
            }
            else
            {
                // Mitsuba's focal length (50 mm when neither is given) is that of a lens on 35 mm film (36 x 24 mm):
                // it sets the angle across the film's diagonal.
                double focalLength = plugin.Millimetres("focal_length", 50);
                fov = (float)(2 * Math.Atan(Math.Sqrt(36 * 36 + 24 * 24) / (2 * focalLength)) * 180 / Math.PI);
                axisName = "diagonal";
            }
            if (!(fov > 0 && fov < 180)) throw context.Error(element, $"fov {fov} must be between 0 and 180 degrees");
            FovAxis axis = axisName switch
            {
                "x" => FovAxis.X,
                "y" => FovAxis.Y,
                "diagonal" => FovAxis.Diagonal,
                "smaller" => FovAxis.Smaller,
                "larger" => FovAxis.Larger,
                _ => throw context.Error(element, $"fov_axis \"{MitsubaContext.Shorten(axisName)}\" is not one of x, y, diagonal, smaller, larger"),
            };
            Matrix4x4 toWorld = plugin.Transform("to_world");
            // Mitsuba refuses a camera to_world that scales or shears (perspective.cpp, by transform.h's has_scale: its
            // rotation part times its transpose must be the identity to 1e-3); a mirror is allowed.
            if (!MitsubaTransform.IsRotationTimes(toWorld, 1, 1e-3f))
                throw context.Error(plugin.At("to_world"), "a sensor's to_world may only rotate, mirror and move the camera, not scale or shear it (as in Mitsuba)");
            Vector3 position = Vector3.Transform(Vector3.Zero, toWorld);
            Vector3 forward = Vector3.TransformNormal(Vector3.UnitZ, toWorld);
            Vector3 up = Vector3.TransformNormal(Vector3.UnitY, toWorld);
            Vector3 left = Vector3.TransformNormal(Vector3.UnitX, toWorld);
            // A to_world that turns the camera's frame left-handed mirrors Mitsuba's image left to right.
            bool mirrored = Vector3.Dot(left, Vector3.Cross(up, forward)) < 0;
            // Mitsuba's film, when none is given, is an hdrfilm with its default (Gaussian) filter.
            PixelFilter filter = PixelFilter.Gaussian();
            // Mitsuba's sensor without a film has its default one: 768 x 576 (which also sets the aspect the fov
            // is measured with); without a sampler, 4 samples per pixel.
            (scene.DefaultWidth, scene.DefaultHeight, scene.DefaultSamplesPerPixel) = (768, 576, 4);
            if (plugin.SingleChildOf("film") is XElement film) filter = Film(film, scene);
            // Mitsuba's clipping planes, along the view direction: nothing nearer than 0.01 or farther than 10,000 is seen.
            float near = plugin.Float("near_clip", 1e-2f), far = plugin.Float("far_clip", 1e4f);
            if (!(near > 0) || !float.IsFinite(near)) throw context.Error(plugin.At("near_clip"), $"near_clip {near} must be a positive distance");
            if (!(far > near)) throw context.Error(plugin.At(plugin.Has("far_clip") ? "far_clip" : "near_clip"), $"near_clip {near} must be less than far_clip {far}");
            // Mitsuba's shutter, both 0 unless given: each sample's time is uniform between them (what moves is blurred).
            float open = plugin.Float("shutter_open", 0), close = plugin.Float("shutter_close", 0);
            if (!(close >= open))
                throw context.Error(plugin.At(plugin.Has("shutter_close") ? "shutter_close" : "shutter_open"), $"shutter_close {close} is before shutter_open {open}; the shutter cannot close before it opens (as in Mitsuba)");
            // A perspective sensor is a pinhole: its focus, which nothing shows, is the camera's own (1, the distance to its target).
            (float aperture, float focus) = plugin.Type == "thinlens" ? Lens(plugin, far) : (0f, 1f);
            try
            {
                scene.Camera = new Camera(position, position + forward, up, fov, axis)
                {
                    Filter = filter,
                    Mirrored = mirrored,
                    NearClip = near,
                    FarClip = far,
                    Shutter = new Shutter(open, close),
                    ApertureRadius = aperture,
                    FocusDistance = focus,
                };
            }
            catch (ArgumentException e)
            {
                throw context.Error(element, $"bad sensor: {e.Message}");
            }
            if (plugin.SingleChildOf("sampler") is XElement sampler) Sampler(sampler, scene);
            plugin.WarnUnused();
        }

        /// <summary>
        /// A <c>thinlens</c> sensor's lens: <c>aperture_radius</c>, which Mitsuba requires, and <c>focus_distance</c>, along
        /// the view direction, which is the far clipping plane's distance (<paramref name="farClip"/>) unless given, as in Mitsuba.
        /// </summary>
        private (float ApertureRadius, float FocusDistance) Lens(MitsubaPlugin plugin, float farClip)
        {
            if (!plugin.Has("aperture_radius"))
                throw context.Error(plugin.Element, "a thinlens sensor needs an aperture_radius (Mitsuba has no default for it)");
            float aperture = plugin.Float("aperture_radius", 0), focus = plugin.Float("focus_distance", farClip);
            if (!(aperture >= 0) || !float.IsFinite(aperture))
                throw context.Error(plugin.At("aperture_radius"), $"aperture_radius {aperture} must be a finite distance of 0 or more");
            if (!(focus > 0) || !float.IsFinite(focus))
                throw context.Error(plugin.At("focus_distance"), $"focus_distance {focus} must be a positive finite distance");
            // Mitsuba warns and renders a radius of float epsilon: a pinhole's picture, which radius 0 is here.
            if (aperture == 0) context.Warn(plugin.At("aperture_radius"), "aperture_radius 0 is a pinhole: nothing is blurred (Mitsuba too warns and renders it so)");
            return (aperture, focus);
        }
    }
}
