using System.Diagnostics;
using System.Numerics;
using OpenTK.Input;

namespace PathTracing.Rendering.Window;

public sealed partial class LiveSession
{
    /// <summary>Acts on one key, as the window's KeyDown event does. Returns false for keys the window does not use.</summary>
    public bool HandleKey(Key key, bool shift = false)
    {
        bool used = true;
        lock (gate)
        {
            switch (key)
            {
                case >= Key.Number1 and <= Key.Number9:
                    used = PickKernel(key - Key.Number1, shift);
                    break;
                case >= Key.Keypad1 and <= Key.Keypad9:
                    used = PickKernel(key - Key.Keypad1, shift);
                    break;
                // 0 comes after 9 on a keyboard's number row: the tenth kernel
                case Key.Number0 or Key.Keypad0:
                    used = PickKernel(9, shift);
                    break;
                case Key.W: Move(new Vector3(0, 0, 1)); break;
                case Key.S: Move(new Vector3(0, 0, -1)); break;
                case Key.A: Move(new Vector3(-1, 0, 0)); break;
                case Key.D: Move(new Vector3(1, 0, 0)); break;
                case Key.Q: Move(new Vector3(0, -1, 0)); break;
                case Key.E: Move(new Vector3(0, 1, 0)); break;
                case Key.Left: Turn(-TurnDegrees, 0); break;
                case Key.Right: Turn(TurnDegrees, 0); break;
                case Key.Up: Turn(0, TurnDegrees); break;
                case Key.Down: Turn(0, -TurnDegrees); break;
                case Key.J: ChangeAperture(wider: false); break;
                case Key.K: ChangeAperture(wider: true); break;
                case Key.N: ChangeFocus(farther: false); break;
                case Key.M: ChangeFocus(farther: true); break;
                case Key.Space:
                    paused = !paused;
                    displayGeneration++; // the readouts say PAUSED
                    break;
                case Key.R: Restart(); break;
                case Key.Home: ResetView(); break;
                case Key.Plus or Key.KeypadPlus:
                    exposure = Math.Min(exposure * ExposureStep, 1 << 16);
                    displayGeneration++;
                    break;
                case Key.Minus or Key.KeypadMinus:
                    exposure = Math.Max(exposure / ExposureStep, 1f / (1 << 16));
                    displayGeneration++;
                    break;
                case Key.BracketLeft or Key.PageDown: samplesPerFrame = Math.Max(1, samplesPerFrame - 1); break;
                case Key.BracketRight or Key.PageUp: samplesPerFrame = Math.Min(MaxSamplesPerFrame, samplesPerFrame + 1); break;
                case Key.P: saveRequested = true; break;
                case Key.V:
                    noiseView = !noiseView;
                    displayGeneration++;
                    break;
                case Key.F:
                    split = !split;
                    // The worker makes the kernels it lacks (after a hot reload, none are made): a constructor that
                    // throws is then a kernel failure on screen, not an exception out of the window's KeyDown.
                    Restart();
                    break;
                case Key.B: ToggleShutter(); break;
                case Key.I: ShowInfo = !ShowInfo; break;
                case Key.O: ShowOverlay = !ShowOverlay; break;
                case Key.H: ShowHelp = !ShowHelp; break;
                case Key.F11: ToggleFullscreen(); break;
                case Key.Escape: CloseRequested = true; break;
                default: used = false; break;
            }
            if (used)
            {
                KeysHandled++;
                idle = false;
            }
        }
        if (used) wake.Set();
        return used;
    }

    private const float TurnDegrees = 5;

    /// <summary>Number key <paramref name="index"/> + 1: the kernel (in the split screen, of the left half, or with Shift the right).</summary>
    private bool PickKernel(int index, bool shift)
    {
        if (index >= Kernels.Count) return false;
        try
        {
            KernelFor(index);
        }
        catch (Exception e) when (e is not OutOfMemoryException)
        {
            // A student's kernel whose constructor throws: keep the current one and say why.
            message = $"kernel {Kernels[index].Name} cannot be made: {e.Message}";
            messageUntil = Stopwatch.GetTimestamp() + 8 * Stopwatch.Frequency;
            Console.Error.WriteLine(message);
            return true;
        }
        if (!split) kernelIndex = index;
        else if (shift) rightKernelIndex = index;
        else leftKernelIndex = index;
        Restart();
        return true;
    }

    /// <summary>The shutter B opens again: the one it closed, or, for a scene whose shutter was closed, one unit of time.</summary>
    private Shutter? openShutter;

    /// <summary>B: motion blur off, the shutter closed at its opening (the still picture then), or on again; restarts.</summary>
    private void ToggleShutter()
    {
        Shutter shutter = camera.Shutter;
        if (shutter.Length > 0) openShutter = shutter;
        camera = camera.WithShutter(shutter.Length > 0 ? Shutter.Instant(shutter.Open) : openShutter ?? new Shutter(shutter.Open, shutter.Open + 1));
        message = $"B: {camera.Shutter}, motion blur {(camera.Shutter.Length > 0 ? "on" : "off")}{(Scene.HasMotion ? "" : " (nothing in this scene moves)")}";
        messageUntil = Stopwatch.GetTimestamp() + 4 * Stopwatch.Frequency;
        Restart();
    }

    private void Move(Vector3 direction)
    {
        // A step of a twentieth of the distance to the point looked at suits any scene's scale.
        float step = MathF.Max(0.01f, 0.05f * (camera.Target - camera.Position).Length());
        camera = camera.Moved(direction * step);
        Restart();
    }

    private void Turn(float yaw, float pitch)
    {
        camera = camera.Turned(yaw, pitch);
        Restart();
    }

    /// <summary>Starts the average over: the frame being rendered is cancelled, the worker resets before the next.</summary>
    private void Restart()
    {
        settingsGeneration++;
        frameCancel.Cancel();
        frameCancel = new CancellationTokenSource();
    }

    /// <summary>The mouse pointer, in image pixels from the top-left; outside the image clears it.</summary>
    public void SetPointer(int x, int y)
    {
        (pointerX, pointerY) = (x, y);
    }

}
