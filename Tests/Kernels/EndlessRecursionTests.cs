using System.Numerics;
using PathTracing.Assignments.Grading;
using PathTracing.Kernels;
using PathTracing.Rendering;
using PathTracing.Scenes.BuiltIn;
using Xunit;
using static PathTracing.RTTools;

namespace PathTracing.Tests.Kernels;

/// <summary>
/// A path tracer that forgot both Russian roulette and its depth limit, and the lights too: every path
/// bounces for ever (a ray that leaves the scene turns back). Without a guard its recursion overflows the
/// stack, which ends the process: the window, the command or the whole grading run, with no word of why.
/// </summary>
internal sealed class EndlessPathTracer(Scene scene) : Kernel(scene)
{
    public override Vector3 Sample(Ray ray, ref Rng rng)
    {
        Scene.Intersect(ref ray);
        if (!ray.Hit) return 0.5f * Sample(new Ray(ray.O, -ray.D), ref rng);
        Vector3 R = DiffuseReflection(ray.N, ref rng);
        return 0.5f * Sample(new Ray(ray.I + R * EPSILON, R), ref rng);
    }
}

/// <summary>
/// <see cref="RayCounter"/> stops a recursion that never ends with an exception that says what is wrong,
/// whatever the thread's stack size, and rendering goes on normally afterwards. (Without the guard these
/// tests do not fail politely: the test process dies of a stack overflow.)
/// </summary>
public class EndlessRecursionTests
{
    [Fact]
    public void A_path_that_never_ends_stops_with_an_exception_that_says_so()
    {
        Scene scene = Cornell.Create();
        var e = Assert.Throws<InsufficientExecutionStackException>(() =>
            FrameRenderer.Render(new EndlessPathTracer(scene), scene.Camera, 8, 8, 1));
        Assert.Equal(RayCounter.EndlessRecursion, e.Message);
    }

    [Theory]
    [InlineData(256 * 1024)]
    [InlineData(16 * 1024 * 1024)]
    [InlineData(64 * 1024 * 1024)] // the grader's threads
    public void It_is_stopped_on_a_thread_of_any_stack_size_and_the_thread_renders_on(int stackBytes)
    {
        Scene scene = Cornell.Create();
        Exception? caught = null, afterwardsFailed = null;
        Vector3 afterwards = default;
        var thread = new Thread(() =>
        {
            var rng = new Rng(1, 0, 0);
            Ray ray = scene.Camera.ForImage(8, 8).Generate(4, 4, ref rng);
            try
            {
                new EndlessPathTracer(scene).Sample(ray, ref rng);
            }
            catch (InsufficientExecutionStackException e)
            {
                caught = e;
            }
            // The same thread, its stack unwound: ordinary paths are traced as if nothing had happened. (Caught
            // here, so that a guard that wrongly went on throwing fails this test instead of ending the test run.)
            try
            {
                for (int i = 0; i < 100; i++) afterwards += new PathTracer(scene).Sample(ray, ref rng);
            }
            catch (Exception e)
            {
                afterwardsFailed = e;
            }
        }, stackBytes);
        thread.Start();
        thread.Join();
        Assert.Equal(RayCounter.EndlessRecursion, caught?.Message);
        Assert.Null(afterwardsFailed);
        Assert.True(float.IsFinite(afterwards.X) && afterwards.X >= 0, $"100 paths after the guard: {afterwards}");
    }

    [Fact]
    public void The_grader_fails_the_check_and_says_why()
    {
        Submission endless = Submission.Reference with { Name = "endless", PathTracer = scene => new EndlessPathTracer(scene) };
        Check check = Graders.All.First(c => c.Exercise == Graders.PathTracer);
        // A time limit far above the guard's second (the default's 10 s floor was reached once in CI, while a full parallel test
        // run loaded both cores): what this test asks is which of the two stops the recursion, not how fast.
        CheckResult result = Graders.Run(check, endless, seed: 1, TimeSpan.FromSeconds(120));
        Assert.Equal(CheckStatus.Failed, result.Status);
        // The guard's own words (the grader's time limit, which also speaks of paths that never end, is not what stopped it).
        Assert.Contains(nameof(InsufficientExecutionStackException), result.Message);
        Assert.Contains(RayCounter.EndlessRecursion, result.Message);
    }
}
