using System.Xml.Linq;

namespace PathTracing.Scenes.Mitsuba;

public static partial class MitsubaLoader
{
    private sealed partial class Builder
    {
        /// <summary>The film's size and its pixel filter (Mitsuba's default, a Gaussian of standard deviation 0.5, when it names none).</summary>
        private PixelFilter Film(XElement element, Scene scene)
        {
            var plugin = new MitsubaPlugin(context, element);
            if (plugin.Type != "hdrfilm") Unsupported(context, plugin, "hdrfilm");
            plugin.CheckChildren("rfilter");
            // Mitsuba's defaults: 768 x 576.
            scene.DefaultWidth = plugin.Integer("width", 768, 1, MaxFilmSize);
            scene.DefaultHeight = plugin.Integer("height", 576, 1, MaxFilmSize);
            // A crop window renders part of the image: refused, not warned about (unless it is the whole film).
            (string Name, int Whole)[] crops = [("crop_offset_x", 0), ("crop_offset_y", 0), ("crop_width", scene.DefaultWidth), ("crop_height", scene.DefaultHeight)];
            foreach ((string crop, int whole) in crops)
                if (plugin.Has(crop) && plugin.Integer(crop, whole, 0, MaxFilmSize) != whole)
                    throw context.Error(plugin.At(crop), $"{crop} is not supported; the whole film is rendered");
            // How Mitsuba would store the image: checked as Mitsuba checks them (hdrfilm.cpp); the renderer writes RGB, as
            // PNG or PFM by the output's name. A luminance or XYZ film is an RGB one here, which gets a warning.
            FilmFormat(plugin, "file_format", "openexr", ["openexr", "exr", "rgbe", "pfm"]);
            FilmFormat(plugin, "component_format", "float16", ["float16", "float32", "uint32"]);
            string pixels = FilmFormat(plugin, "pixel_format", "rgb", ["rgb", "rgba", "luminance", "luminance_alpha", "xyz", "xyza"]);
            if (pixels != "rgb") context.Warn(plugin.At("pixel_format"), $"pixel_format \"{pixels}\" is not supported; the image is RGB");
            // Samples outside the film, for its edge pixels' filters (Mitsuba's default: none).
            bool border = plugin.Boolean("sample_border", false);
            PixelFilter pixelFilter = PixelFilter.Gaussian(sampleBorder: border);
            if (plugin.SingleChildOf("rfilter") is XElement filter)
            {
                var rfilter = new MitsubaPlugin(context, filter);
                rfilter.CheckChildren();
                try
                {
                    pixelFilter = rfilter.Type switch
                    {
                        "box" => PixelFilter.Box,
                        // Mitsuba takes any filter half a pixel wide for the box, and its film then does without one
                        // (rfilter.cpp's is_box_filter; imageblock.cpp): a Gaussian's radius is 4 standard deviations.
                        "gaussian" => rfilter.Float("stddev", 0.5f) is float stddev && 4 * stddev == 0.5f ? PixelFilter.Box : PixelFilter.Gaussian(stddev, border),
                        "tent" => rfilter.Float("radius", 1f) is float radius && radius == 0.5f ? PixelFilter.Box : PixelFilter.Tent(radius, border),
                        "mitchell" or "catmullrom" or "lanczos" => NearestFilter(filter, rfilter.Type, border),
                        _ => throw UnsupportedType(context, rfilter, "box", "gaussian", "tent", "mitchell", "catmullrom", "lanczos"),
                    };
                }
                catch (ArgumentException e)
                {
                    throw context.Error(filter, $"bad rfilter: {e.Message}");
                }
                rfilter.WarnUnused();
            }
            plugin.WarnUnused();
            return pixelFilter;
        }

        /// <summary>One of a film's storage formats, in lower case as Mitsuba compares it; a value Mitsuba does not know is an error.</summary>
        private string FilmFormat(MitsubaPlugin plugin, string name, string fallback, string[] known)
        {
            string value = (plugin.String(name) ?? fallback).ToLowerInvariant();
            if (!known.Contains(value))
                throw context.Error(plugin.At(name), $"{name} \"{MitsubaContext.Shorten(value)}\" is not one of {string.Join(", ", known)}");
            return value;
        }

        /// <summary>
        /// For a filter with negative lobes (Mitchell, Catmull-Rom, Lanczos), which cannot be sampled as a density:
        /// a warning, and the nearest that can, a Gaussian of standard deviation 0.5.
        /// </summary>
        private PixelFilter NearestFilter(XElement filter, string type, bool sampleBorder)
        {
            context.Warn(filter, $"rfilter \"{MitsubaContext.Shorten(type)}\" is not supported; pixels are filtered by a Gaussian (stddev 0.5), the nearest supported");
            return PixelFilter.Gaussian(sampleBorder: sampleBorder);
        }
    }
}
