using PathTracing.Rendering.Figures;
using PathTracing.Scenes;

namespace PathTracing.Tests.Rendering;

/// <summary>Mitsuba's own error against time on cbox-boxes, kept beside its reference as data for the figures.</summary>
public sealed class MitsubaTimingsTests
{
    [Fact]
    public void The_file_beside_cbox_boxes_path_pfm_gives_mitsubas_three_runs_and_says_where_they_come_from()
    {
        MitsubaTimings? timings = MitsubaTimingsFile.Beside(Path.Combine(SceneLibrary.DataFolder, "mitsuba", "cbox-boxes.path.pfm"));
        Assert.NotNull(timings);
        Assert.Equal([(0.49, 0.032), (1.94, 0.016), (8.2, 0.0096)], timings.Points);
        Assert.StartsWith("Mitsuba 3 path on cbox-boxes.xml", timings.Source);
    }

    [Fact]
    public void A_line_that_is_not_two_positive_numbers_is_named_with_its_file_and_line()
    {
        string file = Path.Combine(Path.GetTempPath(), $"pathtracer-{Guid.NewGuid():N}.times.csv");
        File.WriteAllLines(file, ["# a source", "seconds,block_rel_rmse", "0.5,0.03", "two,0.01"]);
        try
        {
            var e = Assert.Throws<InvalidDataException>(() => MitsubaTimingsFile.Read(file));
            Assert.Contains($"{file}:4:", e.Message);
        }
        finally
        {
            File.Delete(file);
        }
    }
}
