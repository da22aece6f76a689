using System.Runtime.CompilerServices;

namespace PathTracing;

/// <summary>
/// Counts rays traced on the current thread, for rays-per-second figures; and stops a kernel whose
/// recursion never ends (a path tracer without Russian roulette or a depth limit, in a closed room)
/// with an <see cref="InsufficientExecutionStackException"/> that says so, before the stack overflows:
/// an overflow ends the whole process, a window, a command or a grading run with it, where an exception
/// is reported (the window pauses with the message, the command line prints it, the grader fails the check).
/// </summary>
public static class RayCounter
{
    /// <summary>What <see cref="InsufficientExecutionStackException"/> says when a kernel's recursion is stopped.</summary>
    public const string EndlessRecursion =
        "the kernel's recursion went so deep that the stack is nearly used up: a path that never ends? (end it with Russian roulette or a depth limit)";

    /// <summary>
    /// How much deeper the stack may grow between two looks at how much of it is left: half the 64 KB the
    /// runtime keeps in reserve on 32-bit systems (128 KB on 64-bit ones).
    /// </summary>
    private const int StackStep = 32 * 1024;

    // Thread-static primitives, which the JIT reaches through the thread's static block directly (a struct
    // would be boxed there, a pointer chase more). markComplement is the bitwise complement of the stack address
    // below which the stack is looked at again: 0, the initial value, stands for the highest address, so a
    // thread's first ray looks and sets the mark.
    [ThreadStatic] private static long count;
    [ThreadStatic] private static nuint markComplement;

    /// <summary>Rays traced so far on the calling thread.</summary>
    public static long OnThisThread => count;

    internal static long Count => count;

    /// <summary>
    /// Counts one ray; and, each time the stack has grown by another <see cref="StackStep"/>, asks the
    /// runtime whether enough of it is left (a comparison per ray, a call per 32 KB of recursion).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static unsafe void Add()
    {
        count++;
        byte here;
        if ((nuint)(&here) < ~markComplement) LookAtTheStack((nuint)(&here));
    }

    [MethodImpl(MethodImplOptions.NoInlining)]
    private static void LookAtTheStack(nuint here)
    {
        // False when less is left than the runtime keeps in reserve (128 KB on 64-bit systems, 64 KB on 32-bit
        // ones). The last look was at most StackStep plus one recursion level's frames higher, so when it fails
        // at least the reserve less that is left: enough to throw and unwind. (A kernel whose every level took
        // tens of kilobytes of stack could step past the reserve; none written as the slides' are comes close.)
        if (!RuntimeHelpers.TryEnsureSufficientExecutionStack()) throw new InsufficientExecutionStackException(EndlessRecursion);
        markComplement = ~(here > StackStep ? here - StackStep : 0);
    }
}
