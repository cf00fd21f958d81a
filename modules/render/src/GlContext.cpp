#include "minnaert/render/GlContext.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include <SDL.h>
#include <epoxy/gl.h>

#include "minnaert/render/RenderError.h"

namespace mn::render {

namespace {

void initVideo(bool headless) {
    // Headless: SDL's offscreen driver (EGL + Mesa, no display) unless the
    // user chose a driver; it only applies when video is not up yet.
    bool hinted = false;
    if (headless && !SDL_WasInit(SDL_INIT_VIDEO)) {
        const char* env = std::getenv("SDL_VIDEODRIVER");
        if (!env || !*env) hinted = SDL_SetHint(SDL_HINT_VIDEODRIVER, "offscreen");
    }
    if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0)
        throw RenderError(std::string("cannot initialise SDL video (") +
                          (headless ? "offscreen driver" : "window") + "): " + SDL_GetError());
    if (hinted) SDL_SetHint(SDL_HINT_VIDEODRIVER, "");  // later windows pick their own driver
}

void setCoreAttributes() {
    SDL_GL_ResetAttributes();
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_FLAGS, SDL_GL_CONTEXT_FORWARD_COMPATIBLE_FLAG);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
}

void* createContext(SDL_Window* window, const char* what) {
    SDL_GLContext ctx = SDL_GL_CreateContext(window);
    if (!ctx) {
        std::string msg = std::string("cannot create an OpenGL 3.3 core context (") + what + "): " + SDL_GetError();
        SDL_DestroyWindow(window);
        SDL_QuitSubSystem(SDL_INIT_VIDEO);
        throw RenderError(msg);
    }
    SDL_GL_MakeCurrent(window, ctx);
    if (epoxy_gl_version() < 33) {
        const int v = epoxy_gl_version();
        SDL_GL_DeleteContext(ctx);
        SDL_DestroyWindow(window);
        SDL_QuitSubSystem(SDL_INIT_VIDEO);
        throw RenderError("OpenGL " + std::to_string(v / 10) + "." + std::to_string(v % 10) +
                          " context; 3.3 core or newer is needed");
    }
    return ctx;
}

Image readFramebuffer(GLuint fbo, GLenum buffer, int width, int height) {
    Image image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4)};
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glReadBuffer(buffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    // GL rows go bottom-up; Image rows top-down.
    const std::size_t row = std::size_t(width) * 4;
    std::vector<std::uint8_t> tmp(row);
    for (int y = 0; y < height / 2; ++y) {
        std::uint8_t* a = &image.rgba[y * row];
        std::uint8_t* b = &image.rgba[(height - 1 - y) * row];
        std::memcpy(tmp.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, tmp.data(), row);
    }
    return image;
}

}  // namespace

void RenderContext::finish() { glFinish(); }

std::string RenderContext::glDescription() const {
    const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string(r ? r : "?") + " | " + (v ? v : "?");
}

// --- HeadlessContext ---

HeadlessContext::HeadlessContext(int width, int height, int samples)
    : width_(width), height_(height), samples_(std::max(1, samples)) {
    if (width <= 0 || height <= 0) throw RenderError("HeadlessContext: size must be positive");
    initVideo(true);
    setCoreAttributes();
    window_ = SDL_CreateWindow("minnaert (headless)", 0, 0, 16, 16, SDL_WINDOW_OPENGL | SDL_WINDOW_HIDDEN);
    if (!window_) {
        std::string msg = std::string("cannot create an offscreen SDL window: ") + SDL_GetError();
        SDL_QuitSubSystem(SDL_INIT_VIDEO);
        throw RenderError(msg);
    }
    context_ = createContext(window_, "headless; is Mesa (libgl1-mesa-dri, libegl1) installed?");
    GLint maxSamples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    samples_ = std::clamp(samples_, 1, std::max(1, int(maxSamples)));
    createFramebuffers();
}

HeadlessContext::~HeadlessContext() {
    if (context_) {
        SDL_GL_MakeCurrent(window_, context_);
        destroyFramebuffers();
        SDL_GL_DeleteContext(static_cast<SDL_GLContext>(context_));
    }
    if (window_) SDL_DestroyWindow(window_);
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

void HeadlessContext::createFramebuffers() {
    auto check = [](const char* what) {
        const GLenum s = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (s != GL_FRAMEBUFFER_COMPLETE)
            throw RenderError(std::string("HeadlessContext: ") + what + " framebuffer incomplete (0x" +
                              std::to_string(s) + ")");
    };
    glGenFramebuffers(1, &drawFbo_);
    glGenRenderbuffers(1, &colorRb_);
    glGenRenderbuffers(1, &depthRb_);
    glBindRenderbuffer(GL_RENDERBUFFER, colorRb_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_ > 1 ? samples_ : 0, GL_RGBA8, width_, height_);
    glBindRenderbuffer(GL_RENDERBUFFER, depthRb_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_ > 1 ? samples_ : 0, GL_DEPTH24_STENCIL8, width_,
                                     height_);
    glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorRb_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depthRb_);
    check("draw");
    if (samples_ > 1) {
        glGenFramebuffers(1, &resolveFbo_);
        glGenRenderbuffers(1, &resolveRb_);
        glBindRenderbuffer(GL_RENDERBUFFER, resolveRb_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
        glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolveRb_);
        check("resolve");
    }
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void HeadlessContext::destroyFramebuffers() {
    const GLuint fbos[] = {drawFbo_, resolveFbo_};
    const GLuint rbs[] = {colorRb_, depthRb_, resolveRb_};
    glDeleteFramebuffers(2, fbos);
    glDeleteRenderbuffers(3, rbs);
    drawFbo_ = colorRb_ = depthRb_ = resolveFbo_ = resolveRb_ = 0;
}

void HeadlessContext::resize(int width, int height) {
    if (width <= 0 || height <= 0) throw RenderError("HeadlessContext::resize: size must be positive");
    makeCurrent();
    destroyFramebuffers();
    width_ = width;
    height_ = height;
    createFramebuffers();
}

RenderTarget HeadlessContext::target() const { return {drawFbo_, width_, height_}; }

void HeadlessContext::makeCurrent() { SDL_GL_MakeCurrent(window_, static_cast<SDL_GLContext>(context_)); }

void HeadlessContext::present() {
    if (samples_ <= 1) return;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Image HeadlessContext::capture() {
    present();
    return readFramebuffer(samples_ > 1 ? resolveFbo_ : drawFbo_, GL_COLOR_ATTACHMENT0, width_, height_);
}

// --- WindowContext ---

WindowContext::WindowContext(const std::string& title, int width, int height, int samples, bool vsync) {
    initVideo(false);
    setCoreAttributes();
    const Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_SHOWN | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI;
    int x = SDL_WINDOWPOS_CENTERED, y = SDL_WINDOWPOS_CENTERED;
    if (width <= 0 || height <= 0) {
        SDL_Rect area{};
        if (SDL_GetDisplayUsableBounds(0, &area) != 0 || area.w <= 0 || area.h <= 0) {
            std::string msg = std::string("WindowContext: no display size to fill: ") + SDL_GetError();
            SDL_QuitSubSystem(SDL_INIT_VIDEO);
            throw RenderError(msg);
        }
        x = area.x;
        y = area.y;
        width = area.w;
        height = area.h;
    }
    if (samples > 1) {
        SDL_GL_SetAttribute(SDL_GL_MULTISAMPLEBUFFERS, 1);
        SDL_GL_SetAttribute(SDL_GL_MULTISAMPLESAMPLES, samples);
    }
    window_ = SDL_CreateWindow(title.c_str(), x, y, width, height, flags);
    if (!window_ && samples > 1) {  // no multisampled visual: go without
        SDL_GL_SetAttribute(SDL_GL_MULTISAMPLEBUFFERS, 0);
        SDL_GL_SetAttribute(SDL_GL_MULTISAMPLESAMPLES, 0);
        window_ = SDL_CreateWindow(title.c_str(), x, y, width, height, flags);
    }
    if (!window_) {
        std::string msg = std::string("cannot create an SDL window: ") + SDL_GetError();
        SDL_QuitSubSystem(SDL_INIT_VIDEO);
        throw RenderError(msg);
    }
    context_ = createContext(window_, "window");
    SDL_GL_SetSwapInterval(vsync ? 1 : 0);
}

WindowContext::~WindowContext() {
    if (context_) SDL_GL_DeleteContext(static_cast<SDL_GLContext>(context_));
    if (window_) SDL_DestroyWindow(window_);
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

RenderTarget WindowContext::target() const {
    int w = 0, h = 0;
    SDL_GL_GetDrawableSize(window_, &w, &h);
    return {0, w, h};
}

void WindowContext::makeCurrent() { SDL_GL_MakeCurrent(window_, static_cast<SDL_GLContext>(context_)); }

void WindowContext::present() { SDL_GL_SwapWindow(window_); }

Image WindowContext::capture() {
    const RenderTarget t = target();
    return readFramebuffer(0, GL_BACK, t.width, t.height);
}

}  // namespace mn::render
