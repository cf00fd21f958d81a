#include "WindowApp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include <minnaert/engine/Config.h>

#include "AppOptions.h"
#include "ExitCode.h"
#include "Interrupt.h"
#include <minnaert/runtime/Scene.h>
#include <minnaert/runtime/SceneRunner.h>

#if MN_HAVE_RENDER && MN_HAVE_SPH
#include <SDL.h>
#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>

#include <minnaert/render/GlContext.h>
#include <minnaert/render/RenderError.h>
#include <minnaert/render/Renderer.h>

#include <minnaert/runtime/BubblePipeline.h>

#include "FrameBuilder.h"
#if MN_HAVE_SURFACE && MN_HAVE_SPH
#include <minnaert/surface/SurfaceModule.h>
#endif
#include "WindowUi.h"
#endif

namespace mn::app {
using namespace mn::runtime;

#if MN_HAVE_RENDER && MN_HAVE_SPH
namespace {

using Clock = std::chrono::steady_clock;

std::vector<std::string> listSceneFiles(const std::string& current) {
    namespace fs = std::filesystem;
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(defaultScenesDir(), ec))
        if (e.path().extension() == ".json") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    const auto same = [&](const std::string& f) {
        return fs::weakly_canonical(f, ec) == fs::weakly_canonical(current, ec);
    };
    if (std::none_of(files.begin(), files.end(), same)) files.insert(files.begin(), current);
    return files;
}

// The point where the mouse ray meets the horizontal plane y = height.
bool pickOnPlane(const render::OrbitCamera& cam, int mx, int my, int w, int h, float height, Vec3f& out) {
    const float aspect = float(w) / float(h);
    const float tanHalf = std::tan(cam.config().fovY * 0.5f);
    const float ndcX = (2.0f * (float(mx) + 0.5f) / float(w) - 1.0f) * tanHalf * aspect;
    const float ndcY = (1.0f - 2.0f * (float(my) + 0.5f) / float(h)) * tanHalf;
    const Vec3f dir = cam.forward() + cam.right() * ndcX + cam.up() * ndcY;
    const Vec3f eye = cam.eye();
    if (std::fabs(dir.y) < 1e-6f) return false;
    const float t = (height - eye.y) / dir.y;
    if (t <= 0) return false;
    out = eye + dir * t;
    return true;
}

class WindowRun {
public:
    WindowRun(Scene scene, const AppOptions& options)
        : options_(options), scene_(std::move(scene)) {}

    int run() {
        render::RenderConfig rc = scene_.modules.render;
        // The window fills the display's usable area (render.width/height size the
        // headless frames); the camera's aspect follows the window.
        context_ = std::make_unique<render::WindowContext>("Minnaert - " + scene_.run.name, 0, 0, rc.samples, true);
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;
        ImGui::StyleColorsDark();
        ImGui_ImplSDL2_InitForOpenGL(context_->window(), context_->glContext());
        ImGui_ImplOpenGL3_Init("#version 330");
        ui_.scenes = listSceneFiles(scene_.path);
        for (std::size_t i = 0; i < ui_.scenes.size(); ++i)
            if (std::filesystem::path(ui_.scenes[i]).filename() == std::filesystem::path(scene_.path).filename())
                ui_.sceneIndex = int(i);
        startScene();

        int code = kExitOk;
        try {
            loop();
        } catch (const SimulationError& e) {
            std::cerr << "minnaert-sandbox: simulation failed: " << e.what() << '\n';
            code = kExitSimulationFailed;
        }
        if (interruptRequested()) code = kExitInterrupted;
        runner_.reset();
        renderer_.reset();
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplSDL2_Shutdown();
        ImGui::DestroyContext();
        context_.reset();
        return code;
    }

private:
    void startScene() {
        renderer_ = std::make_unique<render::Renderer>(scene_.modules.render);
        builder_ = std::make_unique<FrameBuilder>(scene_);
        const render::RenderTarget t = context_->target();
        camera_ = builder_->initialCamera(float(t.width) / float(std::max(t.height, 1)));
        if (!runner_)
            runner_ = std::make_unique<SceneRunner>(scene_, RunnerOptions{.audio = AudioPipeline::Mode::Live, .frames = true});
        else
            runner_->reset(scene_);
        uiFromScene(ui_, scene_);
        ui_.audioDevice = runner_->audio().description();
        runner_->audio().setMuted(!ui_.soundOn);
        containerOffset_ = {};
        SDL_SetWindowTitle(context_->window(), ("Minnaert - " + scene_.run.name).c_str());
    }

    void loadScene(const std::string& path) {
        try {
            Scene s = mn::app::loadScene(path, &options_);
            scene_ = std::move(s);
            startScene();
            ui_.message.clear();
        } catch (const std::exception& e) {
            ui_.message = e.what();
        }
    }

    void handleEvent(const SDL_Event& e, bool& quit) {
        ImGui_ImplSDL2_ProcessEvent(&e);
        const ImGuiIO& io = ImGui::GetIO();
        switch (e.type) {
            case SDL_QUIT: quit = true; break;
            case SDL_KEYDOWN:
                if (io.WantCaptureKeyboard) break;
                switch (e.key.keysym.sym) {
                    case SDLK_ESCAPE: quit = true; break;
                    case SDLK_SPACE: ui_.playing = !ui_.playing; break;
                    case SDLK_n: ui_.playing = false; ui_.stepOnce = true; break;
                    case SDLK_r: ui_.resetRequested = true; break;
                    case SDLK_v: ui_.view = (ui_.view + 1) % 3; break;
                    default: break;
                }
                break;
            case SDL_MOUSEBUTTONDOWN:
                if (io.WantCaptureMouse) break;
                dragging_ = e.button.button;
                dragMoved_ = 0;
                break;
            case SDL_MOUSEBUTTONUP:
                if (dragging_ == SDL_BUTTON_LEFT && dragMoved_ < 4 && !io.WantCaptureMouse)
                    dropAt(e.button.x, e.button.y);
                dragging_ = 0;
                break;
            case SDL_MOUSEMOTION:
                if (!dragging_) break;
                dragMoved_ += std::abs(e.motion.xrel) + std::abs(e.motion.yrel);
                if (dragging_ == SDL_BUTTON_LEFT)
                    camera_.orbit(-0.008f * float(e.motion.xrel), 0.008f * float(e.motion.yrel));
                else if (dragging_ == SDL_BUTTON_RIGHT)
                    camera_.pan(-0.002f * float(e.motion.xrel), 0.002f * float(e.motion.yrel));
                break;
            case SDL_MOUSEWHEEL:
                if (!io.WantCaptureMouse) camera_.zoom(std::pow(0.9f, float(e.wheel.y)));
                break;
            default: break;
        }
    }

    void dropAt(int mx, int my) {
        int w = 0, h = 0;
        SDL_GetWindowSize(context_->window(), &w, &h);
        Vec3f lo, hi;
        builder_->bounds(lo, hi);
        Vec3f hit;
        const float releaseHeight = lo.y + 0.8f * (hi.y - lo.y);
        if (!pickOnPlane(camera_, mx, my, w, h, releaseHeight, hit)) return;
        const float r = ui_.dropRadius;
        hit.x = std::clamp(hit.x, lo.x + r, hi.x - r) + containerOffset_.x;
        hit.z = std::clamp(hit.z, lo.z + r, hi.z - r) + containerOffset_.z;
        const float c[3] = {hit.x, std::min(hit.y, hi.y - 1.5f * r), hit.z};
        const float v[3] = {0, -1.0f, 0};
        runner_->dropDrop(c, r, v);
    }

    // Arrow keys / WASD move the container in x and z (held keys, smooth).
    void moveContainer(double dt) {
        const Uint8* k = SDL_GetKeyboardState(nullptr);
        if (ImGui::GetIO().WantCaptureKeyboard) return;
        Vec3f dir{};
        if (k[SDL_SCANCODE_LEFT] || k[SDL_SCANCODE_A]) dir.x -= 1;
        if (k[SDL_SCANCODE_RIGHT] || k[SDL_SCANCODE_D]) dir.x += 1;
        if (k[SDL_SCANCODE_UP] || k[SDL_SCANCODE_W]) dir.z -= 1;
        if (k[SDL_SCANCODE_DOWN] || k[SDL_SCANCODE_S]) dir.z += 1;
        const float speed = 0.25f;  // [m/s]
        const Vec3f velocity = dir * speed;
        const Vec3f before = containerOffset_;
        containerOffset_ = containerOffset_ + velocity * float(dt);
        const float limit = 0.3f;
        containerOffset_.x = std::clamp(containerOffset_.x, -limit, limit);
        containerOffset_.z = std::clamp(containerOffset_.z, -limit, limit);
        if (containerOffset_ == before && !moved_) return;
        moved_ = !(containerOffset_ == before);
        const float o[3] = {containerOffset_.x, containerOffset_.y, containerOffset_.z};
        const float vv[3] = {moved_ ? velocity.x : 0, 0, moved_ ? velocity.z : 0};
        runner_->setContainerOffset(o, vv);
    }

    void loop() {
        bool quit = false;
        auto last = Clock::now();
        double fpsAccum = 0, simAccum = 0;
        int fpsFrames = 0;
        while (!quit && !interruptRequested()) {
            SDL_Event e;
            while (SDL_PollEvent(&e)) handleEvent(e, quit);

            if (ui_.sceneChosen) {
                ui_.sceneChosen = false;
                loadScene(ui_.scenes[std::size_t(ui_.sceneIndex)]);
            }
            if (ui_.applyRequested) {
                ui_.applyRequested = false;
                const Scene previous = scene_;
                sceneFromUi(ui_, scene_);
                try {
                    startScene();
                    ui_.message.clear();
                } catch (const std::exception& ex) {  // e.g. the air phase with dfsph: keep the running scene
                    const std::string why = std::string("not applied: ") + ex.what();
                    scene_ = previous;
                    startScene();
                    ui_.message = why;
                }
            }
            if (ui_.resetRequested) {
                ui_.resetRequested = false;
                runner_->reset();
                containerOffset_ = {};
            }

            const auto t0 = Clock::now();
            const double simBefore = runner_->time();
            // Every frame is drawn: render.prepare builds it in the engine's frame graph.
            builder_->request(*runner_, render::ViewMode(ui_.view), render::ParticleColoring(ui_.coloring),
                              ui_.showBubbles);
            try {
                if (ui_.playing) {
                    moveContainer(runner_->frameDt());
                    runner_->advanceFrame();
                } else if (ui_.stepOnce) {
                    ui_.stepOnce = false;
                    runner_->singleStep();
                }
            } catch (const SimulationError& ex) {
                ui_.playing = false;
                ui_.message = std::string("simulation failed: ") + ex.what() + " (Reset to go on)";
            }
            simAccum += runner_->time() - simBefore;

            // Listener at the camera.
            const Vec3f eye = camera_.eye(), fwd = camera_.forward(), up = camera_.up();
            const float p[3] = {eye.x, eye.y, eye.z}, f[3] = {fwd.x, fwd.y, fwd.z}, u[3] = {up.x, up.y, up.z};
            runner_->audio().setListener(p, f, u);

            const auto t1 = Clock::now();
            const render::RenderTarget target = context_->target();
            const render::FrameInput& in = builder_->build(*runner_, render::ViewMode(ui_.view),
                                                           render::ParticleColoring(ui_.coloring),
                                                           ui_.showBubbles);
            renderer_->setViewMode(render::ViewMode(ui_.view));
            renderer_->render(target, camera_, in);
            const auto t2 = Clock::now();

            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplSDL2_NewFrame();
            ImGui::NewFrame();
            drawUi(ui_, *runner_);
            ImGui::Render();
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            context_->present();

            const auto now = Clock::now();
            ui_.frameMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
            ui_.renderMs = std::chrono::duration<double, std::milli>(t2 - t1).count();
            ui_.surfaceMs = builder_->lastSurfaceMs();
            ui_.sprayMs = builder_->takeSprayMs(*runner_);
            ui_.sprayParticles = builder_->diffuseParticles();
            ui_.bubblesMs = runner_->bubbles() ? runner_->bubbles()->lastMs() : 0;
            fpsAccum += std::chrono::duration<double>(now - last).count();
            last = now;
            if (++fpsFrames >= 10) {
                ui_.fps = fpsFrames / fpsAccum;
                ui_.simPerReal = simAccum / fpsAccum;
                fpsFrames = 0;
                fpsAccum = simAccum = 0;
            }
            if (options_.duration && runner_->time() >= *options_.duration) quit = true;
        }
    }

    AppOptions options_;
    Scene scene_;
    std::unique_ptr<render::WindowContext> context_;
    std::unique_ptr<render::Renderer> renderer_;
    std::unique_ptr<FrameBuilder> builder_;
    std::unique_ptr<SceneRunner> runner_;
    render::OrbitCamera camera_;
    UiState ui_;
    int dragging_ = 0, dragMoved_ = 0;
    Vec3f containerOffset_{};
    bool moved_ = false;
};

}  // namespace
#endif

int runWindow(const std::string& scenePath, const AppOptions& options, bool* noWindow) {
    if (noWindow) *noWindow = false;
#if MN_HAVE_RENDER && MN_HAVE_SPH
    Scene scene = loadScene(scenePath, &options);  // ConfigError: exit 2 in main
    try {
        WindowRun w(std::move(scene), options);
        return w.run();
    } catch (const render::RenderError& e) {
        if (noWindow) *noWindow = true;
        std::cerr << "minnaert-sandbox: cannot open a window: " << e.what() << '\n';
        return kExitDeviceOrOutput;
    }
#else
    (void)scenePath, (void)options;
    if (noWindow) *noWindow = true;
    std::cerr << "minnaert-sandbox: window mode needs the sph and render modules\n";
    return kExitDeviceOrOutput;
#endif
}

}  // namespace mn::app
