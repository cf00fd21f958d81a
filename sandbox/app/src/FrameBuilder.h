#pragma once
// What the render module draws for the runner's current state: the liquid
// surface (surface module, sparse Marching Cubes of the liquid particles), the
// particles coloured by phase / bubble / pressure / speed, the bubbles as
// spheres, the diffuse spray/foam/bubbles (surface.spray) and the container in
// its current pose. Owns the scratch that the
// render module's FrameInput spans point into (valid until the next build()).
#include <memory>
#include <vector>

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
    explicit FrameBuilder(const Scene& scene);
    ~FrameBuilder();
    FrameBuilder(const FrameBuilder&) = delete;
    FrameBuilder& operator=(const FrameBuilder&) = delete;

    // World bounds of the container at rest and the drops' starting spheres (for framing
    // the camera).
    void bounds(Vec3f& lo, Vec3f& hi) const;
    // The last extraction's wall time [ms] (in the engine's frame systems, or in build() when
    // the frame did not want the mesh), and the part of it inside the last build().
    double lastSurfaceMs() const { return surfaceMs_; }
    double lastSurfaceInBuildMs() const { return surfaceInBuildMs_; }
    // The last surface extraction's stages [ms] (SurfaceExtractor's ExtractionStats).
    struct SurfaceCost {
        double binMs = 0, fieldMeshMs = 0, mergeMs = 0, smoothMs = 0;
    };
    SurfaceCost lastSurfaceCost() const { return surfaceCost_; }
    std::size_t triangles() const;
    // Diffuse particles (spray, foam, bubbles: surface.spray) alive.
    std::size_t diffuseParticles() const;
    // Turns on the surface module's spray system (it steps them every frame from the next
    // one on, so they follow the liquid between pictures) and collects its cost; build()
    // does too.
    void advanceSpray(SceneRunner& runner);
    // Their cost [ms] since the last call (steps and gathering for the picture), and the
    // part of it inside the last build().
    double takeSprayMs();
    double lastBuildSprayMs() const { return buildSprayMs_; }

#if MN_HAVE_RENDER
    // Builds the frame for view (surface needs the surface module).
    const render::FrameInput& build(SceneRunner& runner, render::ViewMode view,
                                    render::ParticleColoring coloring, bool bubbles);
    // The camera the scene asks for (framed on the container when camera.auto).
    render::OrbitCamera initialCamera(float aspect) const;
#endif

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
    double surfaceMs_ = 0, surfaceInBuildMs_ = 0;
    double sprayMs_ = 0, buildSprayMs_ = 0;
    SurfaceCost surfaceCost_;
};

}  // namespace mn::app
