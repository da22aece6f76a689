using System.Globalization;
using System.Numerics;
using System.Xml.Linq;

namespace PathTracing.Scenes.Mitsuba;

/// <summary>
/// One plugin element of a Mitsuba file (<c>&lt;shape type="rectangle"&gt;</c>, <c>&lt;bsdf ...&gt;</c>):
/// its named properties (<c>float</c>, <c>integer</c>, <c>boolean</c>, <c>string</c>, <c>rgb</c>,
/// <c>spectrum</c>, <c>point</c>, <c>vector</c>, <c>transform</c>) and its nested objects. Reading a property
/// marks it used; <see cref="WarnUnused"/> then reports the ones this loader does not know.
/// </summary>
internal sealed class MitsubaPlugin
{
    /// <summary>The element names that are objects (nested in others, or named by <c>ref</c>).</summary>
    public static readonly string[] ObjectTags = ["bsdf", "shape", "emitter", "sensor", "film", "sampler", "rfilter", "integrator", "texture", "medium", "phase", "ref"];

    private static readonly string[] PropertyTags = ["float", "integer", "boolean", "string", "rgb", "spectrum", "point", "vector", "transform"];

    private readonly MitsubaContext context;
    private readonly Dictionary<string, XElement> properties = new(StringComparer.Ordinal);
    private readonly HashSet<string> used = new(StringComparer.Ordinal);

    public MitsubaPlugin(MitsubaContext context, XElement element)
    {
        this.context = context;
        Element = element;
        Tag = element.Name.LocalName;
        Type = context.RequireAttribute(element, "type");
        Id = context.Attribute(element, "id");
        context.CheckAttributes(element, "type", "id", "name");
        foreach (XElement child in element.Elements())
        {
            string tag = child.Name.LocalName;
            if (PropertyTags.Contains(tag))
            {
                string name = context.RequireAttribute(child, "name");
                if (!properties.TryAdd(name, child))
                    throw context.Error(child, $"property '{name}' of <{Tag} type=\"{Type}\"> is given twice (first on line {MitsubaContext.Line(properties[name])})");
            }
            else if (ObjectTags.Contains(tag))
            {
                if (tag == "ref") context.CheckAttributes(child, "id", "name");
                Children.Add(child);
            }
            else if (tag == "default")
            {
                // A <default> may stand anywhere, as in Mitsuba; the loader reads them all, in document order, first.
            }
            else
            {
                throw context.Error(child, $"unknown element <{MitsubaContext.Shorten(tag)}> inside <{Tag}>; expected a property ({string.Join(", ", PropertyTags)}) or a nested object");
            }
        }
    }

    public XElement Element { get; }
    public string Tag { get; }
    public string Type { get; }
    public string? Id { get; }
    /// <summary>Nested objects and <c>ref</c>s, in document order.</summary>
    public List<XElement> Children { get; } = new();

    /// <summary>A name for messages and materials: the id, else the type.</summary>
    public string DisplayName => Id ?? Type;

    public bool Has(string name) => properties.ContainsKey(name);

    /// <summary>The element of property <paramref name="name"/>, or this plugin's own when it has none: where an error about it points.</summary>
    public XElement At(string name) => properties.TryGetValue(name, out XElement? e) ? e : Element;

    /// <summary>
    /// The nested objects of one kind, with <c>ref</c>s to that kind resolved: each as the object's element
    /// and the element that put it here (itself, or the <c>ref</c>), for messages.
    /// </summary>
    public List<(XElement Target, XElement At)> ChildrenOf(string tag)
    {
        var result = new List<(XElement, XElement)>();
        foreach (XElement child in Children)
        {
            XElement target = child.Name.LocalName == "ref" ? context.Resolve(child, null) : child;
            if (target.Name.LocalName == tag) result.Add((target, child));
        }
        return result;
    }

    /// <summary>
    /// The one nested object of kind <paramref name="tag"/> (a sensor's film, a film's rfilter), or null where there is none;
    /// a second is an error, as Mitsuba refuses it.
    /// </summary>
    public XElement? SingleChildOf(string tag)
    {
        var found = ChildrenOf(tag);
        if (found.Count > 1)
            throw context.Error(found[1].At, $"a second <{tag}> inside <{Tag} type=\"{Type}\"> (the first is on {context.Where(found[0].At, found[1].At)}); it takes one");
        return found.Count == 1 ? found[0].Target : null;
    }

    /// <summary>Fails on a nested object of a kind this plugin does not take (a sensor inside a shape).</summary>
    public void CheckChildren(params string[] allowed)
    {
        foreach (XElement child in Children)
        {
            XElement target = child.Name.LocalName == "ref" ? context.Resolve(child, null) : child;
            if (!allowed.Contains(target.Name.LocalName))
                throw context.Error(child, $"a <{target.Name.LocalName}> cannot be inside <{Tag} type=\"{Type}\">" +
                    (allowed.Length > 0 ? $"; expected {string.Join(" or ", allowed.Select(a => $"<{a}>"))}" : ""));
        }
    }

    private XElement? Get(string name, params string[] tags)
    {
        if (!properties.TryGetValue(name, out XElement? element)) return null;
        used.Add(name);
        if (!tags.Contains(element.Name.LocalName))
            throw context.Error(element, $"property '{name}' of <{Tag} type=\"{Type}\"> must be {string.Join(" or ", tags.Select(t => $"<{t}>"))}, not <{element.Name.LocalName}>");
        return element;
    }

    private string Value(XElement element)
    {
        context.CheckAttributes(element, "name", "value");
        return context.RequireAttribute(element, "value");
    }

    public float Float(string name, float fallback)
    {
        XElement? e = Get(name, "float", "integer");
        return e is null ? fallback : Named(name, () => context.Float(e, "value", Value(e)));
    }

    public int Integer(string name, int fallback, int min, int max)
    {
        XElement? e = Get(name, "integer");
        if (e is null) return fallback;
        string text = Value(e);
        if (!int.TryParse(text.Trim(), NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out int value))
            throw context.Error(e, $"{name}: \"{MitsubaContext.Shorten(text)}\" is not an integer");
        if (value < min || value > max) throw context.Error(e, $"{name} {value} must be between {min} and {max}");
        return value;
    }

    /// <summary>
    /// A length in millimetres written as Mitsuba writes a focal length: a <c>string</c> such as <c>50mm</c>
    /// (the unit may be left out).
    /// </summary>
    public double Millimetres(string name, double fallback)
    {
        XElement? e = Get(name, "string");
        if (e is null) return fallback;
        string text = Value(e).Trim();
        string number = text.EndsWith("mm", StringComparison.Ordinal) ? text[..^2] : text;
        if (!double.TryParse(number, NumberStyles.Float, CultureInfo.InvariantCulture, out double value) || !(value > 0) || !double.IsFinite(value))
            throw context.Error(e, $"{name}: \"{MitsubaContext.Shorten(text)}\" is not a length in millimetres such as 50mm");
        return value;
    }

    public bool Boolean(string name, bool fallback)
    {
        XElement? e = Get(name, "boolean");
        if (e is null) return fallback;
        string text = Value(e).Trim();
        if (text.Equals("true", StringComparison.OrdinalIgnoreCase)) return true;
        if (text.Equals("false", StringComparison.OrdinalIgnoreCase)) return false;
        throw context.Error(e, $"{name}: \"{MitsubaContext.Shorten(text)}\" is not a boolean (true or false)");
    }

    public string? String(string name)
    {
        XElement? e = Get(name, "string");
        return e is null ? null : Value(e);
    }

    /// <summary>
    /// A colour: <c>rgb</c> (three numbers, or one for grey), or a <c>float</c>, <c>integer</c> or constant
    /// <c>spectrum</c> for grey. On an <paramref name="emitter"/> a constant spectrum is, as in Mitsuba's RGB
    /// modes, the sRGB colour of a flat spectrum (slightly pink: sRGB's white is D65's, not flat).
    /// </summary>
    public Vector3 Color(string name, Vector3 fallback, bool emitter = false)
    {
        XElement? e = Get(name, "rgb", "float", "integer", "spectrum");
        if (e is null) return fallback;
        Vector3 color = ColorValue(name, e, emitter);
        // One check for every form a colour takes: a reflectance in [0, 1], a radiance that the renderer's products do not overflow.
        if (emitter) MitsubaLimits.CheckRadiance(context, e, name, color);
        else MitsubaLimits.CheckReflectance(context, e, name, color);
        return color;
    }

    private Vector3 ColorValue(string name, XElement e, bool emitter)
    {
        string text = Value(e);
        // Mitsuba's RGB modes make a BSDF's <rgb> a bounded sRGB texture, which refuses a component outside [0, 1]
        // (srgb.cpp); an emitter's is unbounded. Checked by the caller, as every other form is.
        if (e.Name.LocalName == "rgb") return Named(name, () => context.Triple(e, "value", text, allowOne: true));
        float[] values = Named(name, () => context.Numbers(e, "value", text));
        if (values.Length != 1)
            throw context.Error(e, $"{name}: only a constant <{e.Name.LocalName}> (one number) is supported; use <rgb> for colours");
        if (emitter && e.Name.LocalName == "spectrum") return values[0] * FlatSpectrumInSrgb;
        return new Vector3(values[0]);
    }

    /// <summary>Mitsuba's xyz_to_srgb(1, 1, 1): the sRGB colour of a spectrum of 1 at every wavelength.</summary>
    private static readonly Vector3 FlatSpectrumInSrgb = new(
        3.240479f - 1.537150f - 0.498535f, -0.969256f + 1.875991f + 0.041556f, 0.055648f - 0.204043f + 1.057311f);

    /// <summary>A <c>point</c> or <c>vector</c> property.</summary>
    public Vector3 Point(string name, Vector3 fallback)
    {
        XElement? e = Get(name, "point", "vector");
        if (e is null) return fallback;
        context.CheckAttributes(e, "name", "value", "x", "y", "z");
        // One value stands for all three, as in Mitsuba; without a value, Mitsuba needs all of x, y and z.
        return Named(name, () => context.PointAttributes(e, 0, allowOneValue: true, needAll: true));
    }

    /// <summary>A <c>transform</c> property (identity when absent).</summary>
    public Matrix4x4 Transform(string name)
    {
        XElement? e = Get(name, "transform");
        if (e is null) return Matrix4x4.Identity;
        context.CheckAttributes(e, "name");
        return MitsubaTransform.Parse(context, e);
    }

    /// <summary>Reads a value, naming the property in the error if it is malformed.</summary>
    private T Named<T>(string name, Func<T> read)
    {
        try
        {
            return read();
        }
        catch (SceneLoadException e)
        {
            throw new SceneLoadException(e.File, e.Line, $"property '{name}' of <{Tag} type=\"{Type}\">: {e.Problem}");
        }
    }

    /// <summary>Warns about every property that nothing read: this loader does not support it, so it has no effect.</summary>
    public void WarnUnused()
    {
        foreach ((string name, XElement element) in properties)
            if (!used.Contains(name))
                context.Warn(element, $"property '{MitsubaContext.Shorten(name)}' of <{Tag} type=\"{Type}\"> is not supported; ignored");
    }
}
