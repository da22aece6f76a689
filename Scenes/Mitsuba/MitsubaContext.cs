using System.Globalization;
using System.Numerics;
using System.Text;
using System.Xml;
using System.Xml.Linq;

namespace PathTracing.Scenes.Mitsuba;

/// <summary>
/// What one Mitsuba scene file's elements share while it loads: the file (for error messages and relative
/// paths), the warnings, the <c>default</c> parameters that <c>$name</c> substitutes, and the objects by <c>id</c>.
/// </summary>
internal sealed class MitsubaContext(string file)
{
    private readonly Dictionary<string, string> defaults = new(StringComparer.Ordinal);
    private readonly Dictionary<string, XElement> ids = new(StringComparer.Ordinal);

    public string File { get; } = file;
    public List<string> Warnings { get; } = new();

    public static int Line(XObject at) => at is IXmlLineInfo info && info.HasLineInfo() ? info.LineNumber : 0;

    /// <summary>The error to throw for a problem at <paramref name="at"/>.</summary>
    public SceneLoadException Error(XObject at, string problem) => new(FileOf(at), Line(at), problem);

    public void Warn(XObject at, string message) => Warnings.Add($"{FileOf(at)}:{Line(at)}: warning: {message}");

    /// <summary>Marks an element (and so all inside it) as read from <paramref name="file"/>: an <c>include</c>d file's.</summary>
    public static void MarkSource(XElement element, string file) => element.AddAnnotation(new Source(file));

    /// <summary>The file a node was read from: the scene file's, or an included file's (see <see cref="MarkSource"/>).</summary>
    public string FileOf(XObject at)
    {
        for (XElement? e = at as XElement ?? at.Parent; e is not null; e = e.Parent)
            if (e.Annotation<Source>() is { } source) return source.File;
        return File;
    }

    /// <summary>"line N", and the file too when it is another than <paramref name="from"/>'s (an included one).</summary>
    public string Where(XObject at, XObject from) =>
        FileOf(at) == FileOf(from) ? $"line {Line(at)}" : $"line {Line(at)} of {FileOf(at)}";

    /// <summary>The folder a node's file is in, which paths written in it are relative to.</summary>
    public string FolderOf(XObject at) => Path.GetDirectoryName(Path.GetFullPath(FileOf(at))) ?? ".";

    private sealed record Source(string File);

    /// <summary>Records <c>&lt;default name="..." value="..."/&gt;</c>: the value <c>$name</c> stands for.</summary>
    public void AddDefault(XElement element)
    {
        string name = RawAttribute(element, "name") ?? throw Error(element, "<default> needs a 'name' attribute");
        // Its value may use the defaults before it, as Mitsuba substitutes every attribute, a default's too.
        string value = Attribute(element, "value") ?? throw Error(element, "<default> needs a 'value' attribute");
        // As in Mitsuba, the first value of a name stands (so an earlier one overrides a later one).
        if (!defaults.TryAdd(name, value)) Warn(element, $"default parameter '{name}' is given twice; the first value, \"{Shorten(defaults[name])}\", stands");
    }

    /// <summary>Registers an object's <c>id</c>, so any <c>ref</c> in the file can name it.</summary>
    public void AddId(XElement element)
    {
        string id = Attribute(element, "id")!;
        if (id.Length == 0) throw Error(element, "an empty 'id'");
        if (ids.TryGetValue(id, out XElement? first))
            throw Error(element, $"id '{id}' is already used by the <{first.Name.LocalName}> on {Where(first, element)}");
        ids[id] = element;
    }

    /// <summary>The object a <c>&lt;ref id="..."/&gt;</c> names, which must be a <paramref name="expectedTag"/> unless that is null.</summary>
    public XElement Resolve(XElement reference, string? expectedTag)
    {
        string id = Attribute(reference, "id") ?? throw Error(reference, "<ref> needs an 'id' attribute");
        if (!ids.TryGetValue(id, out XElement? target)) throw Error(reference, $"<ref id=\"{id}\"> names nothing: no object has that id");
        if (expectedTag is not null && target.Name.LocalName != expectedTag)
            throw Error(reference, $"<ref id=\"{id}\"> names the <{target.Name.LocalName}> on {Where(target, reference)}, but a <{expectedTag}> is expected here");
        return target;
    }

    private static string? RawAttribute(XElement element, string name) => element.Attribute(name)?.Value;

    /// <summary>The longest an attribute may grow by substituting default parameters (a matrix's 16 numbers take a few hundred).</summary>
    public const int MaxExpandedLength = 1 << 16;

    /// <summary>An attribute's value with every <c>$name</c> replaced by its default parameter, or null when absent.</summary>
    public string? Attribute(XElement element, string name)
    {
        XAttribute? attribute = element.Attribute(name);
        if (attribute is null) return null;
        string value = attribute.Value;
        if (!value.Contains('$')) return value;
        var result = new StringBuilder();
        for (int i = 0; i < value.Length; i++)
        {
            if (value[i] != '$')
            {
                result.Append(value[i]);
                continue;
            }
            int start = i + 1, end = start;
            while (end < value.Length && (char.IsAsciiLetterOrDigit(value[end]) || value[end] == '_')) end++;
            string parameter = value[start..end];
            if (!defaults.TryGetValue(parameter, out string? replacement))
                throw Error(attribute, $"'${parameter}' in {name}=\"{Shorten(value)}\" names no <default> parameter");
            // Defaults may use defaults, so a short file can nest them into text of any length: an error, not a hang.
            if (result.Length + (long)replacement.Length > MaxExpandedLength)
                throw Error(attribute, $"{name}=\"{Shorten(value)}\" expands to more than {MaxExpandedLength:N0} characters of default parameters");
            result.Append(replacement);
            i = end - 1;
        }
        return result.ToString();
    }

    public string RequireAttribute(XElement element, string name) =>
        Attribute(element, name) ?? throw Error(element, $"<{element.Name.LocalName}> needs a '{name}' attribute");

    /// <summary>A finite number in an attribute.</summary>
    public float Float(XElement element, string attribute, string text)
    {
        if (!float.TryParse(text.Trim(), NumberStyles.Float, CultureInfo.InvariantCulture, out float value))
            throw Error(element, $"{attribute}=\"{Shorten(text)}\" is not a number");
        if (!float.IsFinite(value)) throw Error(element, $"{attribute}=\"{Shorten(text)}\" is not a finite number");
        return value;
    }

    /// <summary>A list of numbers separated by commas and/or spaces, as Mitsuba writes points, colours and matrices.</summary>
    public float[] Numbers(XElement element, string attribute, string text)
    {
        string[] parts = text.Split([',', ' ', '\t', '\n', '\r'], StringSplitOptions.RemoveEmptyEntries);
        if (parts.Length > 16) throw Error(element, $"{attribute}=\"{Shorten(text)}\": too many numbers");
        var values = new float[parts.Length];
        for (int i = 0; i < parts.Length; i++) values[i] = Float(element, attribute, parts[i]);
        return values;
    }

    /// <summary>Three numbers ("x, y, z"), or one number for all three when <paramref name="allowOne"/>.</summary>
    public Vector3 Triple(XElement element, string attribute, string text, bool allowOne = false)
    {
        float[] v = Numbers(element, attribute, text);
        if (v.Length == 3) return new Vector3(v[0], v[1], v[2]);
        if (allowOne && v.Length == 1) return new Vector3(v[0]);
        throw Error(element, $"{attribute}=\"{Shorten(text)}\" must be {(allowOne ? "one or three numbers" : "three numbers")}");
    }

    /// <summary>A point from <c>x</c>, <c>y</c>, <c>z</c> attributes (missing ones <paramref name="missing"/>) or from a <c>value</c> of three numbers.</summary>
    public Vector3 PointAttributes(XElement element, float missing, bool allowOneValue = false, bool needAll = false)
    {
        string? value = Attribute(element, "value");
        if (value is not null)
        {
            if (element.Attribute("x") is not null || element.Attribute("y") is not null || element.Attribute("z") is not null)
                throw Error(element, $"<{element.Name.LocalName}> has both 'value' and x/y/z");
            return Triple(element, "value", value, allowOneValue);
        }
        if (needAll)
            foreach (string axis in (string[])["x", "y", "z"])
                if (element.Attribute(axis) is null) throw Error(element, $"<{element.Name.LocalName}> needs x, y and z (or a 'value'); '{axis}' is missing");
        return new Vector3(Component(element, "x", missing), Component(element, "y", missing), Component(element, "z", missing));
    }

    private float Component(XElement element, string name, float missing)
    {
        string? text = Attribute(element, name);
        return text is null ? missing : Float(element, name, text);
    }

    /// <summary>Warns about attributes outside <paramref name="known"/> (a swapped or misspelt attribute is ignored, not fatal).</summary>
    public void CheckAttributes(XElement element, params string[] known)
    {
        foreach (XAttribute attribute in element.Attributes())
        {
            if (attribute.IsNamespaceDeclaration || known.Contains(attribute.Name.LocalName)) continue;
            Warn(element, $"attribute '{Shorten(attribute.Name.LocalName)}' of <{element.Name.LocalName}> is not supported; ignored");
        }
    }

    /// <summary>A value cut to a readable length for messages, with control characters made visible.</summary>
    public static string Shorten(string text)
    {
        string s = text.Length > 60 ? text[..60] + "..." : text;
        return new string(s.Select(c => char.IsControl(c) ? '?' : c).ToArray());
    }
}
