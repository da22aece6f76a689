using System.Diagnostics;
using OpenTK;
using OpenTK.Graphics;
using OpenTK.Graphics.OpenGL;
using OpenTK.Input;

namespace PathTracing.Rendering.Window;

/// <summary>
/// The OpenTK window around a <see cref="LiveSession"/>: it forwards keys, mouse and resizes to the
/// session, and shows the session's frame as one texture upload per frame drawn on a window-filling quad.
/// All GL calls happen on the thread that opened the window; the rendering itself runs on the session's worker.
/// </summary>
internal sealed class WindowHost : IDisposable
{
    /// <summary>Every window title starts with this (the tests find the window by it).</summary>
    public const string TitlePrefix = "PathTracer live";

    private readonly GameWindow window;
    private readonly LiveSession session;
    private readonly DisplayFrame frame = new();
    private readonly WindowCapture? capture = WindowCapture.FromEnvironment();
    private readonly int texture;
    private int textureWidth, textureHeight;
    private long nextTitle, nextRedraw;
    private bool closed;
    private readonly KeyRouter keys;
    private readonly MouseLook look;

    private WindowHost(GameWindow window, LiveSession session)
    {
        this.window = window;
        this.session = session;
        keys = new KeyRouter(session);
        look = new MouseLook(session);
        window.KeyDown += (_, e) => OnKeyDown(e.Key, e.Shift, e.IsRepeat, e.Alt || e.Control);
        window.KeyPress += (_, e) => OnKeyPress(e.KeyChar);
        window.MouseDown += (_, e) => OnMouseButton(e.Button, e.IsPressed, e.X, e.Y);
        window.MouseUp += (_, e) => OnMouseButton(e.Button, e.IsPressed, e.X, e.Y);
        window.MouseMove += (_, e) => OnMouseMove(e.X, e.Y);
        // A button released while the window had no focus never reaches it: losing focus ends the drag.
        window.FocusedChanged += (_, _) => { if (!window.Focused) look.Release(); };
        window.Resize += (_, _) => session.Resize(window.ClientSize.Width, window.ClientSize.Height);
        window.Closing += (_, _) => closed = true;
        window.Visible = true;
        texture = GL.GenTexture();
        GL.BindTexture(TextureTarget.Texture2D, texture);
        // Nearest: the window shows the image's own pixels, unblurred (it is the image size unless resized mid-frame).
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMinFilter, (int)TextureMinFilter.Nearest);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureMagFilter, (int)TextureMagFilter.Nearest);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureWrapS, (int)TextureWrapMode.ClampToEdge);
        GL.TexParameter(TextureTarget.Texture2D, TextureParameterName.TextureWrapT, (int)TextureWrapMode.ClampToEdge);
        GL.PixelStore(PixelStoreParameter.UnpackAlignment, 1);
        GL.PixelStore(PixelStoreParameter.PackAlignment, 1);
    }

    /// <summary>
    /// Opens a window of <paramref name="width"/> by <paramref name="height"/> pixels with an OpenGL 2.1
    /// context (what Mesa's llvmpipe and every desktop driver offer). Throws when no window can open.
    /// </summary>
    public static WindowHost Open(LiveSession session, int width, int height)
    {
        NativeLibraries.Register();
        Toolkit.Init(new ToolkitOptions { Backend = PlatformBackend.Default });
        var window = new GameWindow(width, height, GraphicsMode.Default, TitlePrefix, GameWindowFlags.Default,
            DisplayDevice.Default, 2, 1, GraphicsContextFlags.Default);
        try
        {
            return new WindowHost(window, session);
        }
        catch
        {
            window.Dispose();
            throw;
        }
    }

    public LiveSession Session => session;
    public int ClientWidth => window.ClientSize.Width;
    public int ClientHeight => window.ClientSize.Height;
    public bool IsOpen => !closed && window.Exists && !window.IsExiting;

    /// <summary>
    /// What the KeyDown event calls: the session acts on the key (through <see cref="KeyRouter"/>, which
    /// leaves + - [ ] to the character typed), Esc closes.
    /// </summary>
    internal void OnKeyDown(Key key, bool shift, bool isRepeat = false, bool altOrControl = false)
    {
        keys.KeyDown(key, shift, isRepeat, altOrControl);
        if (session.CloseRequested) Close();
        else if ((window.WindowState == WindowState.Fullscreen) != session.Fullscreen)
            window.WindowState = session.Fullscreen ? WindowState.Fullscreen : WindowState.Normal; // F11
    }

    /// <summary>What the KeyPress event calls: the typed character, unless its key's KeyDown already acted.</summary>
    internal void OnKeyPress(char typed) => keys.KeyPress(typed);

    /// <summary>The left button starts and ends a drag that turns the camera; a right click focuses the lens there.</summary>
    internal void OnMouseButton(MouseButton button, bool pressed, int x, int y)
    {
        if (button == MouseButton.Right && pressed) session.FocusAtWindowPoint(x, y);
        if (button != MouseButton.Left) return;
        if (pressed) look.Press(x, y, window.ClientSize.Width, window.ClientSize.Height);
        else look.Release();
    }

    internal void OnMouseMove(int x, int y)
    {
        int cw = Math.Max(1, window.ClientSize.Width), ch = Math.Max(1, window.ClientSize.Height);
        session.SetWindowPointer(x, y); // through the letterbox to image pixels
        look.Move(x, y, cw, ch);
    }

    /// <summary>Sets the client area, as a user dragging the border would; the Resize event tells the session.</summary>
    public void Resize(int width, int height) => window.ClientSize = new System.Drawing.Size(width, height);

    /// <summary>
    /// One pass of the window's loop: handle events, upload the session's frame if it changed, draw it,
    /// let <paramref name="readBack"/> read the drawn pixels (before the swap: afterwards the back buffer
    /// is undefined), swap. Sleeps briefly when there was nothing new, so the loop does not take a core
    /// from the renderer. Returns false once the window is closed.
    /// </summary>
    public bool Tick(Action<byte[], int, int>? readBack = null)
    {
        window.ProcessEvents();
        if (!IsOpen) return false;
        bool changed = session.Compose(frame);
        if (changed) Upload();
        long now = Stopwatch.GetTimestamp();
        if (changed || readBack is not null || now >= nextRedraw)
        {
            Draw();
            if (readBack is not null)
            {
                (byte[] pixels, int w, int h) = ReadPixels();
                readBack(pixels, w, h);
            }
            else if (capture is { Due: true })
            {
                (byte[] pixels, int w, int h) = ReadPixels();
                capture.Write(pixels, w, h);
            }
            window.SwapBuffers();
            // Redrawn now and then even without news, since a window uncovered by another needs its pixels again.
            nextRedraw = now + Stopwatch.Frequency / 5;
        }
        if (now >= nextTitle)
        {
            window.Title = session.Title();
            nextTitle = now + Stopwatch.Frequency / 4;
        }
        if (!changed) Thread.Sleep(5);
        return IsOpen;
    }

    private void Upload()
    {
        GL.BindTexture(TextureTarget.Texture2D, texture);
        if (frame.Width != textureWidth || frame.Height != textureHeight)
        {
            GL.TexImage2D(TextureTarget.Texture2D, 0, PixelInternalFormat.Rgba8, frame.Width, frame.Height, 0,
                PixelFormat.Rgba, PixelType.UnsignedByte, frame.Rgba);
            (textureWidth, textureHeight) = (frame.Width, frame.Height);
        }
        else
        {
            GL.TexSubImage2D(TextureTarget.Texture2D, 0, 0, 0, frame.Width, frame.Height, PixelFormat.Rgba, PixelType.UnsignedByte, frame.Rgba);
        }
    }

    private void Draw()
    {
        GL.Viewport(0, 0, window.ClientSize.Width, window.ClientSize.Height);
        GL.ClearColor(0, 0, 0, 1);
        GL.Clear(ClearBufferMask.ColorBufferBit);
        if (textureWidth == 0) return;
        GL.MatrixMode(MatrixMode.Projection);
        GL.LoadIdentity();
        GL.MatrixMode(MatrixMode.Modelview);
        GL.LoadIdentity();
        GL.Enable(EnableCap.Texture2D);
        GL.BindTexture(TextureTarget.Texture2D, texture);
        GL.Color4(1f, 1f, 1f, 1f);
        // The frame's first row is the image's top, and texture row 0 is t = 0: so t = 0 goes at the top of the window.
        GL.Begin(PrimitiveType.Quads);
        GL.TexCoord2(0f, 1f);
        GL.Vertex2(-1f, -1f);
        GL.TexCoord2(1f, 1f);
        GL.Vertex2(1f, -1f);
        GL.TexCoord2(1f, 0f);
        GL.Vertex2(1f, 1f);
        GL.TexCoord2(0f, 0f);
        GL.Vertex2(-1f, 1f);
        GL.End();
        GL.Disable(EnableCap.Texture2D);
    }

    /// <summary>The back buffer as RGBA rows from the top (GL returns them from the bottom).</summary>
    private (byte[] Pixels, int Width, int Height) ReadPixels()
    {
        int w = window.ClientSize.Width, h = window.ClientSize.Height;
        var bottomUp = new byte[4 * w * h];
        GL.ReadBuffer(ReadBufferMode.Back);
        GL.ReadPixels(0, 0, w, h, PixelFormat.Rgba, PixelType.UnsignedByte, bottomUp);
        var topDown = new byte[bottomUp.Length];
        for (int y = 0; y < h; y++)
            bottomUp.AsSpan(4 * w * (h - 1 - y), 4 * w).CopyTo(topDown.AsSpan(4 * w * y));
        return (topDown, w, h);
    }

    public void Close()
    {
        if (closed) return;
        closed = true;
        if (window.Exists) window.Close();
    }

    public void Dispose()
    {
        if (window.Exists)
        {
            GL.DeleteTexture(texture);
            window.Close();
        }
        window.Dispose();
    }
}
