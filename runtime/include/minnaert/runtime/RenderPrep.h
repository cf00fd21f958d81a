#pragma once
// Render preparation as an engine module: the CPU side of a picture (what the render
// module draws), built in the frame graph. Phase::Frame system:
//   render.prepare  reads particles, particles.position, particles.velocity, particles.phase,
//                   particles.pressure, sph.container, and when present surface.mesh,
//                   surface.spray, bubbles.set, bubbles.subgrid; writes render.frame
//                   (in the frames a host asked for: request)
// Its output is a render::FrameInput whose data it owns: the particles (copied) with their
// colours, the liquid surface (the surface module's mesh), the bubbles (resolved and sub-grid)
// as spheres, the diffuse spray and foam as sprites, and the container in its current pose.
// SceneRunner registers it when frames are asked for (RunnerOptions::frames).
//
// The GL part stays with the host, on its GL thread (render::Renderer::render, present,
// capture): an OpenGL context is current on one thread only, and frame systems run on the
// job system's workers.
#include <cstdint>
#include <memory>
#include <vector>

#include "minnaert/engine/Math.h"
#include "minnaert/engine/Module.h"
#include "minnaert/render/FrameInput.h"
#include "minnaert/render/OrbitCamera.h"
#include "minnaert/render/RenderConfig.h"

namespace mn::sph {
class Simulation;
}
namespace mn::surface {
class SurfaceModule;
}
namespace mn::bubbles {
class BubblePipeline;
}

namespace mn::runtime {

struct Scene;

// What a picture shows.
struct FrameView {
    render::ViewMode view = render::ViewMode::Surface;
    render::ParticleColoring coloring = render::ParticleColoring::Phase;
    bool bubbles = true;  // the bubbles as spheres
    bool operator==(const FrameView&) const = default;
};

// The view the scene's render section asks for.
FrameView sceneFrameView(const Scene& scene);
// World bounds of the container at rest and of the drops' starting spheres [m].
void sceneBounds(const Scene& scene, Vec3f& lo, Vec3f& hi);
// The camera the scene asks for (framed on sceneBounds when render.camera.auto).
render::OrbitCamera sceneCamera(const Scene& scene, float aspect);

class RenderPrepModule final : public Module {
public:
    // surface and bubbles may be null (modules the scene leaves out). They and sim must
    // outlive this module (they are the same engine's).
    RenderPrepModule(const Scene& scene, sph::Simulation& sim, surface::SurfaceModule* surface,
                     bubbles::BubblePipeline* bubbles);
    ~RenderPrepModule() override;
    const char* name() const override { return "render"; }
    void registerWith(Registry& registry) override;

    // The frames from now on build their picture in render.prepare (wanted) or not. A wanted
    // view that shows the surface has the surface module extract its mesh in those frames;
    // the first wanted frame turns the spray on (it steps every frame from then on, so that
    // it follows the liquid between pictures).
    void request(const FrameView& view, bool wanted = true);
    bool wanted() const { return wanted_; }

    // The picture of the current state (`steps`: Engine::stepCount()) for view: render.prepare's
    // output when it is of this state and view, otherwise prepared now on the caller's thread
    // (the initial state, a single step, another view, particles added since). Valid until
    // the next frame or call.
    const render::FrameInput& frame(JobSystem& jobs, std::uint64_t steps, const FrameView& view);

    std::size_t triangles() const { return triangles_; }
    std::size_t diffuseParticles() const { return diffuse_; }
    // Wall time of the last preparation [ms], without the surface extraction it started (if any).
    double lastPrepareMs() const { return prepareMs_; }
    // Whether the last frame() call prepared the picture itself (not in the frame graph).
    bool lastFramePreparedNow() const { return preparedNow_; }

private:
    void prepare(JobSystem& jobs, std::uint64_t steps, const FrameView& view);

    const Scene& scene_;
    sph::Simulation& sim_;
    surface::SurfaceModule* surface_;
    bubbles::BubblePipeline* bubbles_;
    Table* table_ = nullptr;  // "particles"
    FrameView view_;
    bool wanted_ = false;
    // What the frame holds, and of which state.
    render::FrameInput input_;
    std::vector<Vec3f> positions_, colors_, bubbleCenters_, sprayPositions_;
    std::vector<float> bubbleRadii_, scalars_, sprayOpacity_;
    std::vector<std::int32_t> bubbleIds_;
    bool prepared_ = false, preparedNow_ = false;
    std::uint64_t preparedSteps_ = 0;
    std::size_t preparedRows_ = 0;
    FrameView preparedView_;
    std::size_t triangles_ = 0, diffuse_ = 0;
    double prepareMs_ = 0;
};

}  // namespace mn::runtime
