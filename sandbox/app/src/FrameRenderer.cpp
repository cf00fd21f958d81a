#include "FrameRenderer.h"

#include <algorithm>
#include <chrono>

#include "FrameBuilder.h"
#include <minnaert/runtime/Scene.h>
#include <minnaert/runtime/SceneRunner.h>
#include <minnaert/runtime/OutputError.h>

#if MN_HAVE_RENDER
#include <minnaert/render/GlContext.h>
#include <minnaert/render/Image.h>
#include <minnaert/render/RenderError.h>
#include <minnaert/render/Renderer.h>
#endif

namespace mn::app {
using namespace mn::runtime;

#if MN_HAVE_RENDER
namespace {

class HeadlessFrameRenderer final : public FrameRenderer {
public:
    explicit HeadlessFrameRenderer(const Scene& scene)
        : config_(scene.modules.render),
          context_(config_.width, config_.height, config_.samples),
          renderer_(config_),
          builder_(scene),
          camera_(builder_.initialCamera(float(config_.width) / float(config_.height))) {}

    void renderAndSave(SceneRunner& runner, const std::string& pngPath) override {
        using Clock = std::chrono::steady_clock;
        auto ms = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
        context_.makeCurrent();
        const render::FrameInput& in =
            builder_.build(runner, config_.view, config_.particleColor, config_.drawBubbles);
        const auto t1 = Clock::now();
        {
            MN_TRACE_ZONE(runner.jobs().trace(), "render.frame");
            renderer_.render(context_.target(), camera_, in);
            context_.present();
        }
        const auto t2 = Clock::now();
        const render::Image img = context_.capture();
        const auto t3 = Clock::now();
        try {
            render::writePng(pngPath, img);
        } catch (const render::RenderError& e) {
            throw OutputError(e.what());
        }
        const auto t4 = Clock::now();
        const double surface = config_.view != render::ViewMode::Particles ? builder_.lastSurfaceMs() : 0.0;
        if (config_.view != render::ViewMode::Particles) {
            const FrameBuilder::SurfaceCost s = builder_.lastSurfaceCost();
            cost_.add("surface", surface);
            cost_.add("surface.bin", s.binMs);
            cost_.add("surface.field+mesh", s.fieldMeshMs);
            cost_.add("surface.merge", s.mergeMs);
            cost_.add("surface.smooth", s.smoothMs);
        }
        cost_.add("spray", builder_.takeSprayMs(runner));
        // render.prepare (in the frame graph, or in build() for a state it did not prepare).
        cost_.add("build", builder_.lastPrepareMs());
        cost_.add("render", ms(t1, t2));
        cost_.add("capture", ms(t2, t3));
        cost_.add("png", ms(t3, t4));
        cost_.endFrame();
    }
    void beforeFrame(SceneRunner& runner, bool picture) override {
        builder_.request(runner, config_.view, config_.particleColor, config_.drawBubbles, picture);
    }
    std::size_t diffuseParticles() const override { return builder_.diffuseParticles(); }
    const FrameCost& cost() const override { return cost_; }

private:
    render::RenderConfig config_;
    render::HeadlessContext context_;
    render::Renderer renderer_;
    FrameBuilder builder_;
    render::OrbitCamera camera_;
    FrameCost cost_;
};

}  // namespace
#endif

std::unique_ptr<FrameRenderer> FrameRenderer::createHeadless(const Scene& scene, std::string* why) {
#if MN_HAVE_RENDER
    try {
        return std::make_unique<HeadlessFrameRenderer>(scene);
    } catch (const std::exception& e) {
        if (why) *why = std::string("no OpenGL context for headless frames: ") + e.what();
        return nullptr;
    }
#else
    (void)scene;
    if (why) *why = "the render module is not built";
    return nullptr;
#endif
}

}  // namespace mn::app
