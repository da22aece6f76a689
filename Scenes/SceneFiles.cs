namespace PathTracing.Scenes;

/// <summary>Checks on the files a scene names, shared by the scene-file and OBJ loaders.</summary>
internal static class SceneFiles
{
    /// <summary>
    /// True when <paramref name="path"/> (after its links) has length 0: an empty file, or a device or pipe, which
    /// reports no length and may never end (<c>/dev/zero</c>) or block the opening itself (a named pipe).
    /// </summary>
    public static bool LooksEmpty(string path)
    {
        FileSystemInfo file = new FileInfo(path);
        if (file.LinkTarget is not null) file = file.ResolveLinkTarget(returnFinalTarget: true) ?? file;
        return file is FileInfo { Exists: true, Length: 0 };
    }
}
