using System.Numerics;
using PathTracing.Imaging;
using PathTracing.Kernels;
using PathTracing.Rendering;

namespace PathTracing.Tests.Rendering;

/// <summary>
/// Depth of field measured against thin-lens geometry: a small sphere light on the view axis, before black, rendered out
/// of focus, is a disc of uniform brightness whose radius the lens, the focus and the light's distance give, and it sends
/// the camera as much light as in focus.
/// </summary>
public class DepthOfFieldTests(ITestOutputHelper output)
{
    private const int Size = 64, Spp = 1024;
    private const float Fov = 20, LightDistance = 8, LightRadius = 0.09f, Aperture = 0.5f, Focus = 4, Radiance = 10;

    /// <summary>
    /// A lens point l (across the view direction) aims at focus distance f, so its ray through image point p (at unit distance
    /// along the view) is l + z (p - l / f) at depth z; it meets the light's centre, at depth z_l on the axis, where
    /// p = l (1 / f - 1 / z_l). Over the lens's disk of radius R, p covers a disc of radius b = R |1 / f - 1 / z_l| at unit
    /// distance: W / (2 tan(fov / 2)) pixels per unit. Each lens point sees the light's own disc, of radius
    /// rho / sqrt(z_l^2 - rho^2), around its p: so the image is the two discs convolved, its second moment about the centroid
    /// (b^2 + rho'^2) / 2, and a pixel's box adds 1/12 along each axis (Sheppard's correction: the moment is taken at the
    /// pixels' centres). Measured here at 1024 spp (the light covers 14 pixels in focus, so about 14,000 camera rays hit it):
    /// <list type="bullet">
    /// <item>the radius sqrt(2 (m2 - 1/6) - rho'^2) within 2% of b: the second moment of 14,000 uniform hits has a relative
    /// standard error of about 0.5%, its square root half that, so 2% is 8 standard errors and off-axis cosines (R / z_l = 1/16:
    /// under 0.4%) are well inside; a lens of twice the radius doubles it;</item>
    /// <item>the disc's pixels well inside it (more than rho' + 1.5 pixels from the rim) at the level of a light seen through
    /// (rho' / b)^2 of the lens, within 6%, and its inner half and outer ring within 10% of each other: about 32 hits a pixel
    /// over 200 pixels, a standard error of 1.3% on the mean and 2.6% on the ratio;</item>
    /// <item>the total, the sum of the pixels, within 4% of the in-focus image's and of the light's solid angle times its
    /// radiance: 1 / sqrt(14,000) = 0.85% of sampling error on each, so the difference has a standard error of 1.2%.</item>
    /// </list>
    /// </summary>
    [Fact]
    public void An_out_of_focus_point_light_is_a_uniform_disc_of_the_thin_lens_radius_with_the_power_it_has_in_focus()
    {
        double pixelsPerUnit = Size / (2 * Math.Tan(Fov * Math.PI / 360));
        double blur = Aperture * Math.Abs(1.0 / Focus - 1.0 / LightDistance) * pixelsPerUnit;
        double light = LightRadius / Math.Sqrt(LightDistance * LightDistance - LightRadius * LightRadius) * pixelsPerUnit;

        Disc sharp = Measure(Render(LightDistance));
        Disc blurred = Measure(Render(Focus));
        double radius = Math.Sqrt(2 * (blurred.SecondMoment - 1.0 / 6) - light * light);
        double level = Radiance * light * light / (blur * blur);
        double solidAngle = Radiance * Math.PI * light * light;
        var (inner, outer, flat) = Levels(blurred, blur - light - 1.5);
        output.WriteLine($"radius {radius:F3} px, thin lens {blur:F3} (light {light:F3} px): {100 * (radius / blur - 1):+0.00;-0.00}%");
        output.WriteLine($"level {flat:F4}, expected {level:F4}: {100 * (flat / level - 1):+0.00;-0.00}%; inner / outer {inner / outer:F4}");
        output.WriteLine($"total {blurred.Total:F2}, in focus {sharp.Total:F2}, the light's solid angle x radiance {solidAngle:F2}");

        Assert.True(Math.Abs(radius / blur - 1) < 0.02, $"the blur disc's radius is {radius:F3} pixels, the thin lens gives {blur:F3}");
        Assert.True(Math.Abs(flat / level - 1) < 0.06, $"the disc's brightness is {flat:F4}, a uniform disc of that radius has {level:F4}");
        Assert.True(Math.Abs(inner / outer - 1) < 0.10, $"the disc's inner half is {inner:F4}, its outer ring {outer:F4}: not uniform");
        Assert.True(Math.Abs(blurred.Total / sharp.Total - 1) < 0.04, $"out of focus the image holds {blurred.Total:F2}, in focus {sharp.Total:F2}");
        Assert.True(Math.Abs(sharp.Total / solidAngle - 1) < 0.04, $"in focus the image holds {sharp.Total:F2}, the light gives {solidAngle:F2}");
        Assert.True(Math.Sqrt(2 * (sharp.SecondMoment - 1.0 / 6)) < light + 0.5, "in focus the light is as small as it is");
    }

    /// <summary>The light alone on the view axis, before black, through the lens focused at <paramref name="focus"/>.</summary>
    private static Image Render(float focus)
    {
        var scene = new Scene("a point light out of focus")
        {
            Camera = new Camera(Vector3.Zero, -Vector3.UnitZ, Vector3.UnitY, Fov) { Filter = PixelFilter.Box }.WithLens(Aperture, focus),
        };
        scene.Add(new Sphere(new Vector3(0, 0, -LightDistance), LightRadius), Material.Light(new Vector3(Radiance)));
        scene.Prepare();
        return FrameRenderer.Render(KernelRegistry.Create("method2", scene), scene.Camera, Size, Size, Spp, seed: 41).ToImage();
    }

    private sealed record Disc(Image Image, double CentreX, double CentreY, double SecondMoment, double Total);

    /// <summary>The green channel's sum, centroid and second moment about it, at the pixels' centres, in pixels.</summary>
    private static Disc Measure(Image image)
    {
        double total = 0, sx = 0, sy = 0;
        for (int y = 0; y < Size; y++)
            for (int x = 0; x < Size; x++)
            {
                double g = image[x, y].Y;
                (total, sx, sy) = (total + g, sx + g * (x + 0.5), sy + g * (y + 0.5));
            }
        double cx = sx / total, cy = sy / total, m2 = 0;
        for (int y = 0; y < Size; y++)
            for (int x = 0; x < Size; x++)
                m2 += image[x, y].Y * ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy));
        return new Disc(image, cx, cy, m2 / total, total);
    }

    /// <summary>The mean brightness of the disc's pixels within <paramref name="flatRadius"/> of its centre: of the inner half, of the rest, and of all.</summary>
    private static (double Inner, double Outer, double All) Levels(Disc disc, double flatRadius)
    {
        double inner = 0, outer = 0;
        int innerCount = 0, outerCount = 0;
        for (int y = 0; y < Size; y++)
            for (int x = 0; x < Size; x++)
            {
                double r = Math.Sqrt((x + 0.5 - disc.CentreX) * (x + 0.5 - disc.CentreX) + (y + 0.5 - disc.CentreY) * (y + 0.5 - disc.CentreY));
                if (r < flatRadius / Math.Sqrt(2)) (inner, innerCount) = (inner + disc.Image[x, y].Y, innerCount + 1);
                else if (r < flatRadius) (outer, outerCount) = (outer + disc.Image[x, y].Y, outerCount + 1);
            }
        return (inner / innerCount, outer / outerCount, (inner + outer) / (innerCount + outerCount));
    }
}
