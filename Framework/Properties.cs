// The traversal stacks are stackalloc'ed per ray and always written before they are read:
// zeroing them first is wasted work on the hot path.
[module: System.Runtime.CompilerServices.SkipLocalsInit]
