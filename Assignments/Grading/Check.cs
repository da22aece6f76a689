namespace PathTracing.Assignments.Grading;

/// <summary>An exercise of the assignment: its number, title, the slides it follows and where its code lives.</summary>
public sealed record Exercise(int Number, string Title, string Slides, string File)
{
    /// <summary>"slide 37" for one slide, "slides 13-16, 21" for more.</summary>
    public string SlidesText => Slides.IndexOfAny([',', '-']) >= 0 ? $"slides {Slides}" : $"slide {Slides}";
}

/// <summary>
/// One grader: it runs a part of a <see cref="Submission"/> with a seed and says whether it behaves as
/// the lecture says it must. Worth <see cref="Points"/> when passed, nothing otherwise.
/// </summary>
public sealed record Check(Exercise Exercise, string Name, int Points, Func<Submission, uint, CheckOutcome> Run)
{
    /// <summary>A name unique over the assignment: "exercise number. check name".</summary>
    public string Id => $"{Exercise.Number}. {Name}";

    public override string ToString() => Id;
}
