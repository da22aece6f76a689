using PathTracing.Assignments.Handout;

// dotnet run --project Assignments/Handout -- --out DIR
const string Usage = "usage: dotnet run --project Assignments/Handout -- --out DIR   (DIR must not exist, or be empty)";
string? output = null;
for (int i = 0; i < args.Length; i++)
{
    switch (args[i])
    {
        case "--out" when i + 1 < args.Length: output = args[++i]; break;
        case "--help" or "-h": Console.WriteLine(Usage); return 0;
        default: Console.Error.WriteLine($"unknown option '{args[i]}'\n{Usage}"); return 2;
    }
}
if (output is null)
{
    Console.Error.WriteLine($"--out DIR is needed\n{Usage}");
    return 2;
}
try
{
    HandoutReport report = HandoutWriter.Write(HandoutWriter.FindRepository(AppContext.BaseDirectory), output);
    Console.WriteLine($"wrote the student edition to {Path.GetFullPath(output)}: {report.Copied} files, " +
        $"{report.Solutions.Count} solution files left out, {report.Fenced.Count} files with solution parts removed, {report.InstructorOnly} instructor-only files left out");
    return 0;
}
catch (Exception e) when (e is IOException or InvalidDataException or UnauthorizedAccessException or InvalidOperationException)
{
    Console.Error.WriteLine($"handout: {e.Message}");
    return 1;
}
