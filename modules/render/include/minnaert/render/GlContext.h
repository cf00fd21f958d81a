#pragma once
// OpenGL contexts the renderer draws into. Both give an OpenGL 3.3+ core
// context through SDL2; the renderer does not care which one it draws into.
//
// HeadlessContext: no display needed. Uses SDL's "offscreen" video driver
// (Mesa llvmpipe through EGL, no X server) unless SDL_VIDEODRIVER says
// otherwise, and draws into its own framebuffer object (optionally
// multisampled) that capture() reads back into an Image.
// WindowContext: a visible, resizable SDL window; the renderer draws into the
// default framebuffer and present() swaps. The sandbox owns the event loop
// (SDL_PollEvent) and may hand window()/glContext() to ImGui's backends.
//
// One context is current per thread; construct the Renderer after the context
// and destroy it before. Creation failures throw RenderError with SDL's message.
#include <string>

#include "minnaert/render/Image.h"

struct SDL_Window;

namespace mn::render {

// Where a frame goes: a GL framebuffer object (0 = a window's) and its size.
struct RenderTarget {
    unsigned framebuffer = 0;
    int width = 0;
    int height = 0;
};

class RenderContext {
public:
    virtual ~RenderContext() = default;
    virtual RenderTarget target() const = 0;
    virtual void makeCurrent() = 0;
    // Window: swap buffers. Headless: resolve the multisampled buffer.
    virtual void present() = 0;
    // Waits until the GPU has finished all submitted work (for timing).
    void finish();
    // "llvmpipe (LLVM 15.0.6, 256 bits) | 4.5 (Core Profile) Mesa 22.3.6"
    std::string glDescription() const;
};

class HeadlessContext final : public RenderContext {
public:
    // samples: MSAA samples (1 = none); clamped to GL_MAX_SAMPLES.
    HeadlessContext(int width, int height, int samples = 4);
    ~HeadlessContext() override;
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    RenderTarget target() const override;
    void makeCurrent() override;
    void present() override;
    // Resolves and reads the last frame (top row first). Waits for the GPU.
    Image capture();
    void resize(int width, int height);
    int samples() const { return samples_; }

private:
    void createFramebuffers();
    void destroyFramebuffers();
    SDL_Window* window_ = nullptr;
    void* context_ = nullptr;  // SDL_GLContext
    int width_, height_, samples_;
    unsigned drawFbo_ = 0, colorRb_ = 0, depthRb_ = 0;       // multisampled (or the only one)
    unsigned resolveFbo_ = 0, resolveRb_ = 0;                // when samples > 1
};

class WindowContext final : public RenderContext {
public:
    // width, height <= 0: the display's usable area (the window fills the screen, the 3D view
    // fills the window).
    WindowContext(const std::string& title, int width, int height, int samples = 4, bool vsync = true);
    ~WindowContext() override;
    WindowContext(const WindowContext&) = delete;
    WindowContext& operator=(const WindowContext&) = delete;

    RenderTarget target() const override;  // framebuffer 0, drawable size (HiDPI aware)
    void makeCurrent() override;
    void present() override;
    // Reads the back buffer (call before present()).
    Image capture();
    SDL_Window* window() const { return window_; }
    void* glContext() const { return context_; }

private:
    SDL_Window* window_ = nullptr;
    void* context_ = nullptr;
};

}  // namespace mn::render
