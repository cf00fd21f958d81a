#include "FrameBuilder.h"

#include <minnaert/runtime/Scene.h>
#include <minnaert/runtime/SceneRunner.h>

#if MN_HAVE_RENDER && MN_HAVE_SPH
#include <minnaert/runtime/RenderPrep.h>
#endif
#if MN_HAVE_SURFACE
#include <minnaert/surface/SurfaceModule.h>
#endif

namespace mn::app {

void FrameBuilder::bounds(Vec3f& lo, Vec3f& hi) const {
#if MN_HAVE_RENDER && MN_HAVE_SPH
    runtime::sceneBounds(*scene_, lo, hi);
#else
    lo = {-0.5f, 0, -0.5f};
    hi = {0.5f, 1, 0.5f};
#endif
}

double FrameBuilder::takeSprayMs(SceneRunner& runner) {
#if MN_HAVE_SURFACE && MN_HAVE_SPH
    if (surface::SurfaceModule* s = runner.surface()) return s->takeSprayMs();
#else
    (void)runner;
#endif
    return 0;
}

#if MN_HAVE_RENDER
render::OrbitCamera FrameBuilder::initialCamera(float aspect) const {
#if MN_HAVE_SPH
    return runtime::sceneCamera(*scene_, aspect);
#else
    (void)aspect;
    return render::OrbitCamera(scene_->modules.render.camera);
#endif
}

#if MN_HAVE_SPH
namespace {
runtime::RenderPrepModule& prep(SceneRunner& runner) {
    runtime::RenderPrepModule* p = runner.frames();
    if (!p) throw std::logic_error("FrameBuilder: the scene runner was built without frames (RunnerOptions::frames)");
    return *p;
}
}  // namespace
#endif

void FrameBuilder::request(SceneRunner& runner, render::ViewMode view, render::ParticleColoring coloring,
                           bool bubbles, bool wanted) {
#if MN_HAVE_SPH
    prep(runner).request({view, coloring, bubbles}, wanted);
#else
    (void)runner, (void)view, (void)coloring, (void)bubbles, (void)wanted;
#endif
}

const render::FrameInput& FrameBuilder::build(SceneRunner& runner, render::ViewMode view,
                                              render::ParticleColoring coloring, bool bubbles) {
#if MN_HAVE_SPH
    runtime::RenderPrepModule& p = prep(runner);
    const render::FrameInput& in = p.frame(runner.jobs(), runner.engine().stepCount(), {view, coloring, bubbles});
    prepareMs_ = p.lastPrepareMs();
    triangles_ = p.triangles();
    diffuse_ = p.diffuseParticles();
#if MN_HAVE_SURFACE
    if (const surface::SurfaceModule* sm = runner.surface(); sm && view != render::ViewMode::Particles) {
        surfaceMs_ = sm->lastExtractMs();
        const surface::ExtractionStats& es = sm->extractor().stats();
        surfaceCost_ = {es.binMs, es.fieldMeshMs, es.mergeMs, es.smoothMs};
    }
#endif
    return in;
#else
    (void)runner, (void)view, (void)coloring, (void)bubbles;
    static const render::FrameInput none;
    return none;
#endif
}
#endif

}  // namespace mn::app
