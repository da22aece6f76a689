using System.Numerics;

namespace PathTracing;

/// <summary>Along which image extent a camera's field of view is measured (Mitsuba's <c>fov_axis</c>).</summary>
public enum FovAxis
{
    X,
    Y,
    Diagonal,
    Smaller,
    Larger,
}

/// <summary>
/// A pinhole camera at <see cref="Position"/> looking at <see cref="Target"/>, with a field of view in
/// degrees along <see cref="Axis"/>. It is Mitsuba's <c>perspective</c> sensor with a <c>lookat</c>
/// transform: image x runs to the camera's right (Cross(forward, up)), image y runs down, and each
/// pixel is sampled as its <see cref="Filter"/> weighs the image (uniformly over its area unless told otherwise).
/// With an <see cref="ApertureRadius"/> it is Mitsuba's <c>thinlens</c>: a lens focused at <see cref="FocusDistance"/>.
/// </summary>
public sealed class Camera
{
    public Vector3 Position { get; }
    public Vector3 Target { get; }
    public Vector3 Up { get; }
    public float FovDegrees { get; }
    public FovAxis Axis { get; }
    /// <summary>How a pixel weighs the image around it (its film's <c>rfilter</c>); the box unless told otherwise.</summary>
    public PixelFilter Filter { get; init; } = PixelFilter.Box;
    /// <summary>True when the image is mirrored left to right (a scene file's sensor whose to_world mirrors, as Mitsuba draws it).</summary>
    public bool Mirrored { get; init; }
    /// <summary>
    /// The clipping planes, as distances along the view direction (a scene file's <c>near_clip</c> and <c>far_clip</c>,
    /// 0.01 and 10,000 unless it says otherwise, as in Mitsuba): a camera ray starts on the near plane and ends on the far
    /// one, so nothing nearer or farther is seen. 0 and infinity (no clipping) unless set.
    /// </summary>
    public float NearClip { get; init; }
    /// <inheritdoc cref="NearClip"/>
    public float FarClip { get; init; } = float.PositiveInfinity;
    /// <summary>When the shutter is open (a scene file's <c>shutter_open</c> and <c>shutter_close</c>): one instant, time 0, unless set.</summary>
    public Shutter Shutter { get; init; }

    /// <summary>
    /// The radius of the lens, in scene units (Mitsuba's <c>thinlens</c> <c>aperture_radius</c>): 0, the default, is the
    /// pinhole, where everything is sharp; a larger lens blurs what lies nearer or farther than <see cref="FocusDistance"/>.
    /// </summary>
    public float ApertureRadius
    {
        get;
        init => field = value >= 0 && float.IsFinite(value) ? value
            : throw new ArgumentException($"camera: aperture radius {value} must be a finite distance of 0 or more");
    }

    /// <summary>
    /// How far in front of the lens the plane that is sharp lies, measured along the view direction (Mitsuba's
    /// <c>focus_distance</c>): the distance to <see cref="Target"/> unless set. Only a lens (<see cref="ApertureRadius"/> above 0) shows it.
    /// </summary>
    public float FocusDistance
    {
        get;
        init => field = value > 0 && float.IsFinite(value) ? value
            : throw new ArgumentException($"camera: focus distance {value} must be a positive finite distance");
    }

    public Camera(Vector3 position, Vector3 target, Vector3 up, float fovDegrees, FovAxis axis = FovAxis.X)
    {
        if (!(fovDegrees > 0 && fovDegrees < 180))
            throw new ArgumentException($"camera: field of view {fovDegrees} must be between 0 and 180 degrees");
        Vector3 forward = target - position;
        if (!(forward.Length() > 0) || !float.IsFinite(forward.Length()))
            throw new ArgumentException("camera: position and target must be distinct finite points");
        if (!(Vector3.Cross(forward, up).Length() > 1e-12f * forward.Length() * up.Length()))
            throw new ArgumentException("camera: the up vector is parallel to the viewing direction");
        Position = position;
        Target = target;
        Up = up;
        FovDegrees = fovDegrees;
        Axis = axis;
        FocusDistance = forward.Length();
    }

    public Vector3 Forward => Vector3.Normalize(Target - Position);
    public Vector3 Right => Vector3.Normalize(Vector3.Cross(Forward, Up));

    /// <summary>The camera moved by <paramref name="local"/> (x right on the image, y up, z forward) in its own frame.</summary>
    public Camera Moved(Vector3 local)
    {
        Vector3 right = Right, forward = Forward, up = Vector3.Cross(right, forward);
        // On a mirrored image the image's right is the camera's left.
        Vector3 delta = local.X * (Mirrored ? -right : right) + local.Y * up + local.Z * forward;
        return Placed(Position + delta, Target + delta);
    }

    /// <summary>The camera turned by <paramref name="yawDegrees"/> about its up vector (to the image's right) and <paramref name="pitchDegrees"/> about its right.</summary>
    public Camera Turned(float yawDegrees, float pitchDegrees)
    {
        if (Mirrored) yawDegrees = -yawDegrees;
        Vector3 forward = Forward;
        float distance = (Target - Position).Length();
        Vector3 up = Vector3.Normalize(Up);
        forward = Vector3.Transform(forward, Quaternion.CreateFromAxisAngle(up, -yawDegrees * MathF.PI / 180));
        Vector3 right = Vector3.Normalize(Vector3.Cross(forward, up));
        Vector3 pitched = Vector3.Transform(forward, Quaternion.CreateFromAxisAngle(right, pitchDegrees * MathF.PI / 180));
        if (MathF.Abs(Vector3.Dot(pitched, up)) < 0.99f) forward = pitched;
        return Placed(Position, Position + forward * distance);
    }

    /// <summary>This camera with its shutter open over <paramref name="shutter"/>, all else kept (the window's B key).</summary>
    public Camera WithShutter(Shutter shutter) => Placed(Position, Target, shutter, ApertureRadius, FocusDistance);

    /// <summary>This camera with a lens of radius <paramref name="apertureRadius"/> focused at <paramref name="focusDistance"/> (0: the pinhole).</summary>
    public Camera WithLens(float apertureRadius, float focusDistance) => Placed(Position, Target, Shutter, apertureRadius, focusDistance);

    /// <summary>This camera at <paramref name="position"/>, looking at <paramref name="target"/>, with all else kept.</summary>
    private Camera Placed(Vector3 position, Vector3 target) => Placed(position, target, Shutter, ApertureRadius, FocusDistance);

    private Camera Placed(Vector3 position, Vector3 target, Shutter shutter, float apertureRadius, float focusDistance) =>
        new(position, target, Up, FovDegrees, Axis)
        {
            Filter = Filter,
            Mirrored = Mirrored,
            NearClip = NearClip,
            FarClip = FarClip,
            Shutter = shutter,
            ApertureRadius = apertureRadius,
            FocusDistance = focusDistance,
        };

    /// <summary>The precomputed ray generator for an image of <paramref name="width"/> by <paramref name="height"/> pixels.</summary>
    public CameraView ForImage(int width, int height)
    {
        if (width <= 0 || height <= 0) throw new ArgumentException($"camera: image size {width}x{height} must be positive");
        float aspect = (float)width / height;
        float tanHalf = MathF.Tan(FovDegrees * MathF.PI / 360f);
        float tanX = Axis switch
        {
            FovAxis.X => tanHalf,
            FovAxis.Y => tanHalf * aspect,
            FovAxis.Diagonal => tanHalf * aspect / MathF.Sqrt(1 + aspect * aspect),
            FovAxis.Smaller => aspect >= 1 ? tanHalf * aspect : tanHalf,
            _ => aspect >= 1 ? tanHalf : tanHalf * aspect,
        };
        float tanY = tanX / aspect;
        Vector3 forward = Forward, right = Right, up = Vector3.Cross(right, forward);
        if (Mirrored) right = -right;
        return new CameraView(Position, forward, right * (2 * tanX / width), up * (-2 * tanY / height),
            forward - right * tanX + up * tanY, width, height, Filter, NearClip, FarClip, ApertureRadius, FocusDistance, right, up);
    }
}

/// <summary>Generates primary rays for one image size; a small struct so the render loop allocates nothing.</summary>
public readonly struct CameraView
{
    private readonly Vector3 position, pixelRight, pixelDown, topLeft;
    private readonly float nearClip, farClip;
    /// <summary>The lens: its radius (0 for the pinhole), the distance to the plane of focus, and its disk's axes scaled by the radius.</summary>
    private readonly float apertureRadius, focusDistance;
    private readonly Vector3 lensRight, lensUp;
    /// <summary>The camera's filter, or null for the box (the commonest case, then a single test per sample).</summary>
    private readonly PixelFilter? filter;
    public readonly int Width, Height;
    public readonly Vector3 Forward;

    internal CameraView(Vector3 position, Vector3 forward, Vector3 pixelRight, Vector3 pixelDown, Vector3 topLeft, int width, int height,
        PixelFilter filter, float nearClip, float farClip, float apertureRadius, float focusDistance, Vector3 right, Vector3 up)
    {
        this.apertureRadius = apertureRadius;
        this.focusDistance = focusDistance;
        lensRight = apertureRadius * right;
        lensUp = apertureRadius * up;
        this.nearClip = nearClip;
        this.farClip = farClip;
        this.filter = filter.IsBox ? null : filter;
        this.position = position;
        Forward = forward;
        this.pixelRight = pixelRight;
        this.pixelDown = pixelDown;
        this.topLeft = topLeft;
        Width = width;
        Height = height;
    }

    /// <summary>
    /// The pinhole's ray through image position (<paramref name="x"/>, <paramref name="y"/>) in pixels from the top-left
    /// corner: from the centre of the lens, whatever its aperture.
    /// </summary>
    public Ray Generate(float x, float y)
    {
        Vector3 d = topLeft + x * pixelRight + y * pixelDown;
        // normalised by hand, not by Vector3.Normalize (SPEEDTRIX: docs/PERFORMANCE.md, "Dot products")
        float length = MathF.Sqrt(d.X * d.X + d.Y * d.Y + d.Z * d.Z);
        // d is 1 along the view direction, so the clipping planes are nearClip * d and farClip * d away (without
        // clipping, 0 * d adds nothing to the position and the ray has no end: the rays of before, to the bit).
        return new(position + nearClip * d, d / length, farClip == float.PositiveInfinity ? Ray.NoLimit : (farClip - nearClip) * length);
    }

    /// <summary>
    /// The ray through image position (<paramref name="x"/>, <paramref name="y"/>) that leaves the lens at
    /// <paramref name="lens"/>, a point of the unit disk (scaled by the aperture): it is aimed at the point where the
    /// pinhole's ray meets the plane of focus, so what lies on that plane is sharp and the rest is blurred.
    /// </summary>
    public Ray Generate(float x, float y, Vector2 lens)
    {
        Vector3 d = topLeft + x * pixelRight + y * pixelDown;
        Vector3 offset = lens.X * lensRight + lens.Y * lensUp;
        // The pinhole's d is 1 along the view direction, so focusDistance * d lies on the plane of focus; from the lens
        // point that is focusDistance * toFocus away, and toFocus is also 1 along the view direction (clipping as above).
        Vector3 toFocus = d - offset / focusDistance;
        float length = toFocus.Length();
        return new(position + offset + nearClip * toFocus, toFocus / length,
            farClip == float.PositiveInfinity ? Ray.NoLimit : (farClip - nearClip) * length);
    }

    /// <summary>
    /// The ray through a random point for pixel (<paramref name="px"/>, <paramref name="py"/>): uniform over the
    /// pixel (the box), or distributed as the camera's <see cref="Camera.Filter"/> around its centre; with a lens
    /// (<see cref="Camera.ApertureRadius"/>), from a random point of the lens.
    /// </summary>
    public Ray Generate(int px, int py, ref Rng rng)
    {
        float jx = rng.RandomFloat(), jy = rng.RandomFloat();
        // The box and the pinhole, the commonest camera, first (SPEEDTRIX: one test per sample, docs/PERFORMANCE.md)
        if (filter is null && apertureRadius == 0) return Generate(px + jx, py + jy);
        // No filter is the box (also for a default CameraView, which no camera made).
        float x = filter is null ? px + jx : filter.Position(px, Width, jx);
        float y = filter is null ? py + jy : filter.Position(py, Height, jy);
        // The pinhole draws no more random numbers: without a lens the rays are those of before, to the bit.
        if (apertureRadius == 0) return Generate(x, y);
        // Depth of field (slide 11): sample the aperture, a uniform point of the lens.
        return Generate(x, y, RTTools.RandomPointOnDisk(ref rng));
    }
}
