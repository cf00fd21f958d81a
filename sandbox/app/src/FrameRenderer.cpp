#include "FrameRenderer.h"

#include "FrameBuilder.h"
#include "Scene.h"
#include "SceneRunner.h"
#include "output/OutputError.h"

#if MN_HAVE_RENDER
#include <minnaert/render/GlContext.h>
#include <minnaert/render/Image.h>
#include <minnaert/render/RenderError.h>
#include <minnaert/render/Renderer.h>
#endif

namespace mn::app {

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
        context_.makeCurrent();
        const render::FrameInput& in =
            builder_.build(runner, config_.view, config_.particleColor, config_.drawBubbles);
        {
            MN_TRACE_ZONE(runner.jobs().trace(), "render.frame");
            renderer_.render(context_.target(), camera_, in);
            context_.present();
        }
        const render::Image img = context_.capture();
        try {
            render::writePng(pngPath, img);
        } catch (const render::RenderError& e) {
            throw OutputError(e.what());
        }
    }

private:
    render::RenderConfig config_;
    render::HeadlessContext context_;
    render::Renderer renderer_;
    FrameBuilder builder_;
    render::OrbitCamera camera_;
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
