using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Rendering.Cli;
using PathTracing.Rendering.Window;
using PathTracing.Scenes;
using PathTracing.Tests.Windows;

namespace PathTracing.Tests.Cli;

/// <summary>
/// One way through: the command line resolves the scene and kernel once into a <see cref="RenderJob"/>, which the window
/// and its headless fallback take as it is; which kernel a scene renders with when none is named is one rule
/// (<see cref="RenderJob.DefaultKernel"/>), which the command line and the window both follow.
/// </summary>
public sealed class RenderJobTests
{
    /// <summary>A scene file whose integrator asks for Method 2 (Mitsuba's <c>direct</c>), not the registry's default.</summary>
    private const string DirectScene = """
        <scene version="3.0.0">
          <integrator type="direct"/>
          <sensor type="perspective">
            <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
            <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="6"/></film>
            <sampler type="independent"><integer name="sample_count" value="1"/></sampler>
          </sensor>
          <shape type="sphere"><bsdf type="diffuse"/></shape>
          <emitter type="constant"><rgb name="radiance" value="1, 1, 1"/></emitter>
        </scene>
        """;

    /// <summary>
    /// Each load of a scene file prints the file's warnings (here one, for the sensor's sample_border): the window
    /// command printing it once, with the window opened and its fallback run, loaded the scene once.
    /// </summary>
    [Fact]
    public void The_window_command_loads_its_scene_once_for_the_window_and_its_headless_fallback()
    {
        using var folder = new TemporaryFolder();
        string label = $"load-once-{Guid.NewGuid():N}";
        string file = folder.File($"{label}.xml");
        File.WriteAllText(file, DirectScene.Replace("<sensor type=\"perspective\">",
            "<sensor type=\"perspective\"><boolean name=\"sample_border\" value=\"true\"/>"));
        var error = new StringWriter();
        WindowOptions? given = null;
        // The fallback writes <scene>-<kernel>.png in the current folder, as the program does without a display.
        string png = $"{label}-method2.png";
        int code;
        try
        {
            code = WindowCommand.Execute(new CliContext(new StringWriter(), error), file, null, null, 1, options =>
            {
                given = options;
                return options.HeadlessFallback();
            });
            Assert.True(File.Exists(png), error.ToString());
        }
        finally
        {
            File.Delete(png);
        }
        Assert.True(code == 0, error.ToString());
        Assert.Equal(["warning: "], error.ToString().Split('\n').Where(l => l.Contains("sample_border")).Select(l => l[..9]));
        Assert.Equal((file, "method2", 8, 6), (given!.Job.Scene.Source, given.Job.Kernel, given.Job.Width, given.Job.Height));
    }

    [Fact]
    public void A_scene_renders_with_its_own_kernel_else_the_registrys_default()
    {
        Assert.Equal("method2", RenderJob.DefaultKernel(new Scene("its own") { DefaultKernel = "method2" }));
        Assert.Equal(KernelRegistry.DefaultName, RenderJob.DefaultKernel(new Scene("none of its own")));
        // a kernel this build does not have (the student edition has no pathtracer.nee): the registry's default
        Assert.Equal(KernelRegistry.DefaultName, RenderJob.DefaultKernel(new Scene("another edition's") { DefaultKernel = "pathtracer.not-here" }));
        Assert.Equal("method1", RenderJob.KernelFor(new Scene("named") { DefaultKernel = "method2" }, "METHOD1"));
    }

    [Fact]
    public void The_command_line_and_the_window_pick_the_default_kernel_by_the_one_rule()
    {
        using var folder = new TemporaryFolder();
        string file = folder.File("direct.xml");
        File.WriteAllText(file, DirectScene);
        Scene scene = SceneLibrary.Load(file);
        Assert.Equal("method2", RenderJob.DefaultKernel(scene));

        CliRun run = CliRun.Of("render", "--scene", file, "--out", folder.File("out.pfm"));
        Assert.True(run.ExitCode == 0, run.ToString());
        Assert.StartsWith($"{scene.Name}  method2  8x6  1 spp", run.Out);

        using var window = new LiveSession(scene, null, 8, 6);
        Assert.Equal("method2", window.KernelName);
        using var withoutDefault = new LiveSession(new Scene("none of its own"), null, 8, 6);
        Assert.Equal(KernelRegistry.DefaultName, withoutDefault.KernelName);
    }

    /// <summary>The rule in the renderer's sources: written once, in <see cref="RenderJob.DefaultKernel"/>, which the others call.</summary>
    [Fact]
    public void The_default_kernel_rule_is_written_once()
    {
        string renderer = Path.Combine(WindowsBuild.RepositoryRoot(), "Renderer");
        string[] writing = Directory.EnumerateFiles(renderer, "*.cs", SearchOption.AllDirectories)
            .Select(f => Path.GetRelativePath(renderer, f))
            .Where(f => f.Split(Path.DirectorySeparatorChar)[0] is not ("bin" or "obj"))
            .Where(f => File.ReadAllText(Path.Combine(renderer, f)).Contains(": KernelRegistry.DefaultName", StringComparison.Ordinal))
            .ToArray();
        Assert.Equal(["RenderJob.cs"], writing);
    }
}
