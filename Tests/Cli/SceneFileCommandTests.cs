namespace PathTracing.Tests.Cli;

/// <summary><c>--scene</c> with a Mitsuba file: warnings for what is harmlessly ignored, exit 3 for what is wrong.</summary>
public sealed class SceneFileCommandTests
{
    private const string Scene = """
        <scene version="3.0.0">
          <sensor type="perspective">
            <float name="fov" value="40"/>
            <boolean name="sample_border" value="true"/>
            <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
            <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="12"/></film>
          </sensor>
          <shape type="sphere"><bsdf type="diffuse"/></shape>
          <emitter type="constant"><rgb name="radiance" value="1, 1, 1"/></emitter>
        </scene>
        """;

    [Fact]
    public void A_scene_file_renders_and_its_warnings_are_printed()
    {
        using var folder = new TemporaryFolder();
        string file = folder.File("scene.xml");
        File.WriteAllText(file, Scene);
        CliRun run = CliRun.Of("render", "--scene", file, "--spp", "2", "--out", folder.File("out.pfm"));
        Assert.True(run.ExitCode == 0, run.ToString());
        Assert.Contains("warning:", run.Error);
        Assert.Contains("sample_border", run.Error);
    }

    [Fact]
    public void A_broken_scene_file_exits_3_naming_the_file_and_line()
    {
        using var folder = new TemporaryFolder();
        string file = folder.File("broken.xml");
        File.WriteAllText(file, Scene.Replace("<shape type=\"sphere\">", "<shape type=\"teapot\">"));
        CliRun run = CliRun.Of("render", "--scene", file, "--spp", "1", "--out", folder.File("out.pfm"));
        Assert.Equal(3, run.ExitCode);
        Assert.Contains($"{file}:8", run.Error);
        Assert.False(File.Exists(folder.File("out.pfm")));
    }
}
