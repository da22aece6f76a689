using OpenTK.Input;

namespace PathTracing.Rendering.Window;

/// <summary>
/// Routes the window's two keyboard events to the session so that every key press acts once, whatever
/// the keyboard layout. Key codes name a key's position (OpenTK's <see cref="Key.BracketRight"/> is the
/// key right of P, which types <c>+</c> on a German layout), so the keys that mean a character, <c>+ - [ ]</c>,
/// are decided by the character typed (the KeyPress event); every other key, keypad + and -, PageUp and
/// PageDown by its key code (KeyDown).
/// </summary>
/// <remarks>
/// A window sends KeyDown first and then, for a key that types, KeyPress. A key whose KeyDown the session
/// acted on (a number key, or W, which types <c>w</c>; on a French layout the 6 key types <c>-</c>) has its
/// character ignored, so no key does two things. KeyDown with Alt or Ctrl held (AltGr+8 and AltGr+9 type
/// <c>[</c> and <c>]</c> on a German layout) is left to the character.
/// </remarks>
public sealed class KeyRouter(LiveSession session)
{
    private bool keyDownActed;

    /// <summary>The key codes whose meaning is the character they type: on a US layout = (+), -, [ and ].</summary>
    public static bool TypedCharacterDecides(Key key) => key is Key.Plus or Key.Minus or Key.BracketLeft or Key.BracketRight;

    /// <summary>What <paramref name="key"/> types on a US layout, for the keys whose character decides (a test without a real keyboard).</summary>
    public static char? UsCharacter(Key key) => key switch
    {
        Key.Plus => '=',
        Key.Minus => '-',
        Key.BracketLeft => '[',
        Key.BracketRight => ']',
        _ => null,
    };

    /// <summary>
    /// The KeyDown event. Held keys repeat only for movement, exposure and samples per frame; a held Space
    /// or F would flicker. Returns whether the session acted on it.
    /// </summary>
    public bool KeyDown(Key key, bool shift, bool isRepeat = false, bool altOrControl = false)
    {
        keyDownActed = false;
        if (isRepeat && key is Key.Space or Key.B or Key.F or Key.V or Key.I or Key.O or Key.H or Key.P or Key.R or Key.Home or Key.F11) return false;
        if (TypedCharacterDecides(key) || (altOrControl && key != Key.Escape)) return false;
        keyDownActed = session.HandleKey(key, shift);
        return keyDownActed;
    }

    /// <summary>The KeyPress event: the character typed, unless the KeyDown just before it already did something.</summary>
    public bool KeyPress(char typed)
    {
        if (keyDownActed)
        {
            keyDownActed = false;
            return false;
        }
        return session.HandleChar(typed);
    }
}
