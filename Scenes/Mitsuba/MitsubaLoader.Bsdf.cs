using System.Numerics;
using System.Xml.Linq;

namespace PathTracing.Scenes.Mitsuba;

public static partial class MitsubaLoader
{
    private sealed partial class Builder
    {
        private readonly Dictionary<XElement, Material> materials = new();
        private readonly HashSet<XElement> building = new();

        /// <summary>A BSDF as a framework material, made once per element however many shapes refer to it.</summary>
        private Material Material(XElement element)
        {
            if (materials.TryGetValue(element, out Material? known)) return known;
            if (building.Contains(element)) throw context.Error(element, "this <bsdf> contains itself (through a ref)");
            // The bsdfs being built are the recursion's depth: a chain of refs, each a twosided around the next, would overflow the stack.
            if (building.Count >= MitsubaLimits.MaxBsdfDepth)
                throw context.Error(element, $"bsdfs nest deeper than {MitsubaLimits.MaxBsdfDepth}, inside one another or through refs");
            building.Add(element);
            var plugin = new MitsubaPlugin(context, element);
            string name = plugin.DisplayName;
            Material material;
            switch (plugin.Type)
            {
                case "diffuse":
                    plugin.CheckChildren();
                    // Mitsuba's diffuse is one-sided: its back reflects nothing. Default reflectance 0.5.
                    material = new Material { albedo = plugin.Color("reflectance", new Vector3(0.5f)), TwoSided = false, Name = name };
                    break;
                case "conductor":
                    plugin.CheckChildren();
                    RefuseFresnelConductor(plugin, element, "a perfect mirror", "a tinted mirror");
                    material = new Material { albedo = plugin.Color("specular_reflectance", Vector3.One), Reflectivity = 1, TwoSided = false, Name = name };
                    break;
                case "roughconductor":
                    plugin.CheckChildren();
                    material = RoughConductor(plugin, element, name);
                    break;
                case "dielectric":
                    plugin.CheckChildren();
                    // Mitsuba's defaults: BK7 glass inside, air outside.
                    float inside = Ior(plugin, "int_ior", 1.5046f), outside = Ior(plugin, "ext_ior", 1.000277f);
                    // The glass's one tint weights reflection and refraction alike: Mitsuba's two tints when they agree.
                    Vector3 reflected = plugin.Color("specular_reflectance", Vector3.One), transmitted = plugin.Color("specular_transmittance", Vector3.One);
                    if (reflected != transmitted)
                        throw context.Error(plugin.At(plugin.Has("specular_transmittance") ? "specular_transmittance" : "specular_reflectance"),
                            "a dielectric whose specular_reflectance and specular_transmittance differ is not supported; give them the same colour");
                    material = PathTracing.Material.Glass(inside / outside, name, tint: reflected);
                    break;
                case "twosided":
                    plugin.CheckChildren("bsdf");
                    var nested = plugin.ChildrenOf("bsdf");
                    if (nested.Count is not (1 or 2))
                        throw context.Error(element, $"twosided needs one nested <bsdf> (both sides) or two (front, back), found {nested.Count}");
                    material = Material(nested[0].Target).With(twoSided: true, name: name);
                    // Mitsuba's twosided refuses a BSDF that transmits light, unless allow_transmission, with which both sides
                    // of the glass would be its outside: not how glass is drawn here, so refused as well.
                    bool allowTransmission = plugin.Boolean("allow_transmission", false);
                    for (int side = 0; side < nested.Count; side++)
                        if (Material(nested[side].Target).Refractivity > 0)
                            throw context.Error(nested[side].At, allowTransmission
                                ? "a dielectric in a twosided with allow_transmission is not supported (both sides of the glass would be its outside)"
                                : "a twosided cannot wrap a dielectric (Mitsuba: only materials without a transmission component can be nested)");
                    if (nested.Count == 2)
                    {
                        // As Mitsuba's twosided: the second is the back, which meets a ray there as if it were its front.
                        Material back = Material(nested[1].Target);
                        if (back.Back is not null) throw context.Error(nested[1].Target, "the back of a twosided cannot be a twosided with two sides itself");
                        material = material.With(back: back.With(twoSided: true));
                    }
                    break;
                default:
                    throw UnsupportedType(context, plugin, "diffuse", "conductor", "roughconductor", "dielectric", "twosided");
            }
            plugin.WarnUnused();
            Validate(material, element);
            building.Remove(element);
            materials[element] = material;
            return material;
        }

        /// <summary>
        /// Mitsuba's <c>roughconductor</c> as a glossy material: Beckmann's distribution (Mitsuba's default) or GGX, an isotropic
        /// alpha (0.1 unless told), material "none" with a specular_reflectance tint.
        /// Mitsuba's <c>sample_visible</c> changes only how directions are drawn, not the image: both are read, and visible normals drawn.
        /// </summary>
        private Material RoughConductor(MitsubaPlugin plugin, XElement element, string name)
        {
            // Mitsuba's default is Beckmann's
            string distribution = plugin.String("distribution") ?? "beckmann";
            MicrofacetDistribution microfacets = distribution switch
            {
                "ggx" => MicrofacetDistribution.Ggx,
                "beckmann" => MicrofacetDistribution.Beckmann,
                _ => throw context.Error(plugin.At("distribution"),
                    $"roughconductor distribution \"{MitsubaContext.Shorten(distribution)}\" is not one of Mitsuba's: \"beckmann\" (its default) or \"ggx\""),
            };
            RefuseFresnelConductor(plugin, element, "a rough metal", "a tinted rough metal");
            float alpha = plugin.Float("alpha", 0.1f);
            if (plugin.Has("alpha_u") || plugin.Has("alpha_v"))
            {
                if (plugin.Has("alpha")) throw context.Error(plugin.At("alpha"), "give a roughconductor alpha, or alpha_u and alpha_v, not both");
                float u = plugin.Float("alpha_u", 0.1f), v = plugin.Float("alpha_v", 0.1f);
                if (u != v)
                    throw context.Error(plugin.At(plugin.Has("alpha_v") ? "alpha_v" : "alpha_u"), $"an anisotropic roughconductor (alpha_u {u}, alpha_v {v}) is not supported; give one alpha");
                alpha = u;
            }
            if (!(alpha >= 0) || !float.IsFinite(alpha))
                throw context.Error(plugin.Has("alpha") ? plugin.At("alpha") : element, $"roughconductor alpha {alpha} must be a finite number, 0 or more");
            // Mitsuba keeps alpha at least 1e-4, so that 0 is a nearly perfect mirror drawn as a rough metal
            alpha = MathF.Max(alpha, Ggx.MinAlpha);
            plugin.Boolean("sample_visible", true);
            // all mirror and rough, and one-sided, as Mitsuba's roughconductor: black from behind unless wrapped in a twosided
            return new Material
            {
                albedo = plugin.Color("specular_reflectance", Vector3.One),
                Reflectivity = 1,
                Roughness = alpha,
                Distribution = microfacets,
                TwoSided = false,
                Name = name,
            };
        }

        /// <summary>
        /// A conductor's or roughconductor's Fresnel terms, which are refused, not warned about: a named metal or a complex index of
        /// refraction (eta, k) makes a Fresnel conductor, not the <paramref name="drawn"/> tinted by specular_reflectance drawn here.
        /// </summary>
        private void RefuseFresnelConductor(MitsubaPlugin plugin, XElement element, string drawn, string tinted)
        {
            string preset = plugin.String("material") ?? "none";
            if (preset != "none")
                throw context.Error(element, $"{plugin.Type} material \"{MitsubaContext.Shorten(preset)}\" is not supported; only \"none\" ({drawn} tinted by specular_reflectance)");
            foreach (string part in (string[])["eta", "k"])
                if (plugin.Has(part))
                    throw context.Error(plugin.At(part), $"a {plugin.Type}'s {part} is not supported (a Fresnel conductor); material \"none\" with specular_reflectance gives {tinted}");
        }

        /// <summary>An index of refraction: a number, or one of the names Mitsuba knows for common media.</summary>
        private float Ior(MitsubaPlugin plugin, string name, float fallback)
        {
            if (!plugin.Has(name)) return fallback;
            if (plugin.Element.Elements().First(e => context.Attribute(e, "name") == name).Name.LocalName != "string")
            {
                float value = plugin.Float(name, fallback);
                if (!(value > 0)) throw context.Error(plugin.Element, $"{name} {value} must be positive");
                return value;
            }
            string medium = plugin.String(name)!;
            // Mitsuba's table of media (its ior.h), whose names it compares in lower case.
            return medium.ToLowerInvariant() switch
            {
                "vacuum" => 1.0f,
                "helium" => 1.000036f,
                "hydrogen" => 1.000132f,
                "air" => 1.000277f,
                "carbon dioxide" => 1.00045f,
                "water" => 1.3330f,
                "acetone" => 1.36f,
                "ethanol" => 1.361f,
                "carbon tetrachloride" => 1.461f,
                "glycerol" => 1.4729f,
                "benzene" => 1.501f,
                "silicone oil" => 1.52045f,
                "bromine" => 1.661f,
                "water ice" => 1.31f,
                "fused quartz" => 1.458f,
                "pyrex" => 1.470f,
                "acrylic glass" => 1.49f,
                "polypropylene" => 1.49f,
                "bk7" => 1.5046f,
                "sodium chloride" => 1.544f,
                "amber" => 1.55f,
                "pet" => 1.5750f,
                "diamond" => 2.419f,
                _ => throw context.Error(plugin.Element, $"{name} \"{MitsubaContext.Shorten(medium)}\" is not a known medium; give a number"),
            };
        }

        private void Validate(Material material, XElement at)
        {
            try
            {
                material.Validate();
            }
            catch (ArgumentException e)
            {
                throw context.Error(at, e.Message);
            }
        }
    }
}
