using System.Xml;
using System.Xml.Linq;

namespace PathTracing.Scenes.Mitsuba;

/// <summary>
/// Reads a scene file into an <see cref="XDocument"/> with line numbers, through a streaming reader that refuses,
/// as it goes, a DTD, elements nested deeper than <see cref="MitsubaLimits.MaxElementDepth"/> and more elements than
/// the scene has left of <see cref="MitsubaLimits.MaxElements"/>: a hostile file is refused at the element that
/// breaks a limit, before the tree grows (building a tree 100,000 elements deep takes minutes).
/// </summary>
internal static class MitsubaXml
{
    /// <summary>What a scene and its included files have left of the limits they share.</summary>
    public sealed class Budget
    {
        public int Elements { get; set; } = MitsubaLimits.MaxElements;
        public int IncludedFiles { get; set; } = MitsubaLimits.MaxIncludedFiles;
    }

    /// <summary>Reads <paramref name="path"/>; <paramref name="errorFile"/> and <paramref name="errorLine"/> are where a failure to open it is reported.</summary>
    public static XDocument Read(string path, string errorFile, int errorLine, Budget budget)
    {
        string which = errorFile == path ? "" : $" \"{path}\"";
        try
        {
            // A device or a pipe is refused before it is opened (a pipe's opening waits for a writer).
            if (SceneFiles.LooksEmpty(path))
                throw new SceneLoadException(errorFile, errorLine, $"the scene file{which} is empty, or not a regular file (a device or a pipe?)");
            var settings = new XmlReaderSettings
            {
                // Parsed only so that the reader shows the DOCTYPE, which is then refused with its line (Prohibit's own
                // message is advice to developers); no entity is ever expanded, and nothing is fetched.
                DtdProcessing = DtdProcessing.Parse,
                MaxCharactersFromEntities = 1024,
                MaxCharactersInDocument = MitsubaLoader.MaxFileCharacters,
                XmlResolver = null,
            };
            using var reader = new CheckingReader(XmlReader.Create(path, settings), path, budget);
            return XDocument.Load(reader, LoadOptions.SetLineInfo);
        }
        catch (XmlException e)
        {
            throw new SceneLoadException(path, e.LineNumber, $"not well-formed XML: {e.Message}");
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or ArgumentException or NotSupportedException)
        {
            throw new SceneLoadException(errorFile, errorLine, $"cannot read the scene file{which}: {e.Message}");
        }
    }

    /// <summary>An <see cref="XmlReader"/> that passes on another's nodes, checking each element against the limits as it is read.</summary>
    private sealed class CheckingReader(XmlReader inner, string path, Budget budget) : XmlReader, IXmlLineInfo
    {
        private int Line => inner is IXmlLineInfo info ? info.LineNumber : 0;

        public override bool Read()
        {
            if (!inner.Read()) return false;
            switch (inner.NodeType)
            {
                case XmlNodeType.DocumentType:
                    throw new SceneLoadException(path, Line, "a DTD (<!DOCTYPE ...>) is not allowed in a scene file: Mitsuba's files have none, and its entities could expand without limit");
                case XmlNodeType.Element:
                    if (inner.Depth >= MitsubaLimits.MaxElementDepth)
                        throw new SceneLoadException(path, Line, $"elements nest deeper than {MitsubaLimits.MaxElementDepth} levels");
                    if (--budget.Elements < 0)
                        throw new SceneLoadException(path, Line, $"more than {MitsubaLimits.MaxElements:N0} elements in the scene and its included files");
                    break;
            }
            return true;
        }

        public bool HasLineInfo() => inner is IXmlLineInfo info && info.HasLineInfo();
        public int LineNumber => Line;
        public int LinePosition => inner is IXmlLineInfo info ? info.LinePosition : 0;

        public override int AttributeCount => inner.AttributeCount;
        public override string BaseURI => inner.BaseURI;
        public override int Depth => inner.Depth;
        public override bool EOF => inner.EOF;
        public override bool IsEmptyElement => inner.IsEmptyElement;
        public override string LocalName => inner.LocalName;
        public override string NamespaceURI => inner.NamespaceURI;
        public override XmlNameTable NameTable => inner.NameTable;
        public override XmlNodeType NodeType => inner.NodeType;
        public override string Prefix => inner.Prefix;
        public override ReadState ReadState => inner.ReadState;
        public override string Value => inner.Value;
        public override string GetAttribute(int i) => inner.GetAttribute(i);
        public override string? GetAttribute(string name) => inner.GetAttribute(name);
        public override string? GetAttribute(string name, string? namespaceURI) => inner.GetAttribute(name, namespaceURI);
        public override string? LookupNamespace(string prefix) => inner.LookupNamespace(prefix);
        public override bool MoveToAttribute(string name) => inner.MoveToAttribute(name);
        public override bool MoveToAttribute(string name, string? ns) => inner.MoveToAttribute(name, ns);
        public override bool MoveToElement() => inner.MoveToElement();
        public override bool MoveToFirstAttribute() => inner.MoveToFirstAttribute();
        public override bool MoveToNextAttribute() => inner.MoveToNextAttribute();
        public override bool ReadAttributeValue() => inner.ReadAttributeValue();
        public override void ResolveEntity() => inner.ResolveEntity();

        protected override void Dispose(bool disposing)
        {
            if (disposing) inner.Dispose();
            base.Dispose(disposing);
        }
    }
}
