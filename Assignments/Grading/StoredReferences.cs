using PathTracing.Imaging;
#if !HANDOUT
using PathTracing.Kernels;
#endif

namespace PathTracing.Assignments.Grading;

/// <summary>
/// The reference kernels' side of the two checks that compare with them (the lit box, Exercise 4; the Cornell box,
/// Exercise 3). The instructor's repository measures it while grading; the student edition has no reference kernels, so
/// its maker (Assignments/Handout) stores the same measurements, made with seed 1's reference stream, in
/// <see cref="Folder"/>, and its checks read them. For seed 1 both editions therefore grade alike.
/// </summary>
public static class StoredReferences
{
    /// <summary>The folder, beside the graders' assembly and in the student edition's Assignments/Grading/, of the stored measurements.</summary>
    public const string Folder = "References";

    public const string LitBoxFile = "pathtracer-lit-box.txt";
    public const string CornellFile = "method2-cornell-32x32.pfm";
    public const int LitBoxSamples = 400, CornellSize = 32, CornellSamples = 32;

#if HANDOUT
    private static readonly Lazy<Measurement> LitBox = new(() =>
    {
        using var reader = new StreamReader(PathOf(LitBoxFile));
        return Measurement.Read(reader);
    });
    private static readonly Lazy<Image> Cornell = new(() => Pfm.Read(PathOf(CornellFile)));

    /// <summary>The reference path tracer's measurement along the lit box's pixels (<see cref="GradingScenes.BrightBox"/>).</summary>
    public static Measurement PathTracerLitBox() => LitBox.Value;

    /// <summary>The reference Method 2's render of the Cornell box.</summary>
    public static Image Method2Cornell() => Cornell.Value;

    private static string PathOf(string file)
    {
        string path = Path.Combine(AppContext.BaseDirectory, Folder, file);
        return File.Exists(path) ? path : throw new FileNotFoundException(
            $"the reference measurement {Folder}/{file} is not beside the graders: Assignments/Grading/{Folder}/ comes with the handout", path);
    }
#else
    /// <summary>Measures what the student edition's checks compare with, and writes it into <paramref name="folder"/>.</summary>
    public static void Write(string folder)
    {
        Directory.CreateDirectory(folder);
        Scene box = GradingScenes.BrightBox();
        Ray[] rays = GradingScenes.Pixels(box, 12, 12).Select(p => p.Ray).ToArray();
        Measurement litBox = Measurement.Of(new PathTracer(box), rays, LitBoxSamples, 1u ^ 0x5EED5EEDu);
        using (var writer = new StreamWriter(Path.Combine(folder, LitBoxFile)) { NewLine = "\n" })
            litBox.Write(writer);
        Scene cornell = PathTracing.Scenes.BuiltIn.Cornell.Create();
        Pfm.Write(Path.Combine(folder, CornellFile),
            ReferenceComparison.RenderReference(new Method2(cornell), cornell.Camera, CornellSize, CornellSamples, 1u));
    }
#endif
}
