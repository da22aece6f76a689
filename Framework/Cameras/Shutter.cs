namespace PathTracing;

/// <summary>
/// When a camera's shutter is open: from <see cref="Open"/> to <see cref="Close"/> (Mitsuba's sensor parameters
/// <c>shutter_open</c> and <c>shutter_close</c>, both 0 unless given). Each camera sample's ray travels at a time drawn
/// uniformly in the interval, so that a shape that moves meanwhile is seen smeared along its path: slide 11's motion
/// blur, "sample the frame time". An empty interval (the default) is an exposure of one instant, <see cref="Open"/>.
/// </summary>
public readonly record struct Shutter
{
    public Shutter(float open, float close)
    {
        if (!float.IsFinite(open) || !float.IsFinite(close))
            throw new ArgumentException($"shutter: the times {open} and {close} must be finite");
        if (!(close >= open))
            throw new ArgumentException($"shutter: it closes at {close}, before it opens at {open} (as in Mitsuba, it may not close earlier than it opens)");
        Open = open;
        Close = close;
    }

    public float Open { get; }
    public float Close { get; }
    /// <summary>How long the shutter is open; 0 for an exposure of one instant.</summary>
    public float Length => Close - Open;

    /// <summary>A shutter that opens and closes at <paramref name="time"/>: the still picture of the scene at that instant.</summary>
    public static Shutter Instant(float time) => new(time, time);

    /// <summary>
    /// A time uniform in the interval, for one camera sample: Open + Length * u, the uniform u drawn from
    /// <paramref name="rng"/>. For an instant, <see cref="Open"/>, and nothing is drawn (as in Mitsuba's integrators).
    /// </summary>
    public float SampleTime(ref Rng rng) => Length > 0 ? Open + Length * rng.RandomFloat() : Open;

    public override string ToString() => Length > 0 ? $"shutter {Open:G4} .. {Close:G4}" : $"shutter closed at {Open:G4}";
}
