#pragma once
// The app's reader of the runtime's frame system render.prepare (RenderPrepModule): it asks
// for the pictures it will draw, takes the prepared render::FrameInput (the liquid surface,
// the particles coloured by phase / bubble / pressure / speed, the bubbles as spheres, the
// diffuse spray and foam, the container in its current pose), and collects the surface and
// spray costs for the frame-cost table.
#include <memory>
#include <stdexcept>

#include <minnaert/engine/Math.h>

#if MN_HAVE_RENDER
#include <minnaert/render/FrameInput.h>
#include <minnaert/render/OrbitCamera.h>
#include <minnaert/render/RenderConfig.h>
#endif

namespace mn::runtime {
class SceneRunner;
struct Scene;
}  // namespace mn::runtime

namespace mn::app {

using runtime::Scene;
using runtime::SceneRunner;

class FrameBuilder {
public:
    explicit FrameBuilder(const Scene& scene) : scene_(&scene) {}

    // World bounds of the container at rest and the drops' starting spheres (for framing
    // the camera).
    void bounds(Vec3f& lo, Vec3f& hi) const;
    // The last extraction's wall time [ms] (in the engine's frame systems, or in build() when
    // the frame did not ask for it).
    double lastSurfaceMs() const { return surfaceMs_; }
    // The last surface extraction's stages [ms] (SurfaceExtractor's ExtractionStats).
    struct SurfaceCost {
        double binMs = 0, fieldMeshMs = 0, mergeMs = 0, smoothMs = 0;
    };
    SurfaceCost lastSurfaceCost() const { return surfaceCost_; }
    // The last picture's preparation (render.prepare, or build() itself) without the surface [ms].
    double lastPrepareMs() const { return prepareMs_; }
    std::size_t triangles() const { return triangles_; }
    // Diffuse particles (spray, foam, bubbles: surface.spray) alive.
    std::size_t diffuseParticles() const { return diffuse_; }
    // The spray's steps since the last call [ms].
    double takeSprayMs(SceneRunner& runner);

#if MN_HAVE_RENDER
    // Before SceneRunner::advanceFrame: whether that frame's render.prepare builds the picture
    // for this view (a frame that is drawn), or builds none.
    void request(SceneRunner& runner, render::ViewMode view, render::ParticleColoring coloring, bool bubbles,
                 bool wanted = true);
    // The picture of the runner's current state for view: the frame system's, or prepared now.
    // Throws std::logic_error when the runner was built without frames (RunnerOptions::frames).
    const render::FrameInput& build(SceneRunner& runner, render::ViewMode view, render::ParticleColoring coloring,
                                    bool bubbles);
    // The camera the scene asks for (framed on the container when camera.auto).
    render::OrbitCamera initialCamera(float aspect) const;
#endif

private:
    const Scene* scene_;
    double surfaceMs_ = 0, prepareMs_ = 0;
    SurfaceCost surfaceCost_;
    std::size_t triangles_ = 0, diffuse_ = 0;
};

}  // namespace mn::app
