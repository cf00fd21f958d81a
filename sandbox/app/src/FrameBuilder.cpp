#include "FrameBuilder.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <minnaert/engine/Trace.h>

#include <minnaert/runtime/Scene.h>
#include <minnaert/runtime/SceneRunner.h>

#if MN_HAVE_RENDER
#include <minnaert/render/ParticleColors.h>
#endif
#if MN_HAVE_SURFACE
#include <minnaert/surface/SurfaceModule.h>
#endif
#if MN_HAVE_SPH
#include <minnaert/sph/Simulation.h>
#endif
#include <minnaert/runtime/BubblePipeline.h>

namespace mn::app {
using namespace mn::runtime;

struct FrameBuilder::Impl {
    const Scene* scene = nullptr;
#if MN_HAVE_SURFACE
    std::size_t triangles = 0, diffuse = 0;
    std::vector<Vec3f> sprayPositions;
    std::vector<float> sprayOpacity;
#endif
#if MN_HAVE_RENDER
    render::FrameInput input;
    std::vector<Vec3f> colors, bubbleCenters;
    std::vector<float> bubbleRadii, scalars;
    std::vector<std::int32_t> bubbleIds;
#endif
};

FrameBuilder::FrameBuilder(const Scene& scene) : impl_(std::make_unique<Impl>()) { impl_->scene = &scene; }

FrameBuilder::~FrameBuilder() = default;

void FrameBuilder::advanceSpray(SceneRunner& runner) {
#if MN_HAVE_SPH && MN_HAVE_SURFACE
    surface::SurfaceModule* s = runner.surface();
    if (!s || !s->spray()) return;
    s->setSprayEnabled(true);  // its frame system steps it from the next frame on
    sprayMs_ += s->takeSprayMs();
#else
    (void)runner;
#endif
}

double FrameBuilder::takeSprayMs() {
    const double ms = sprayMs_;
    sprayMs_ = 0;
    return ms;
}

std::size_t FrameBuilder::diffuseParticles() const {
#if MN_HAVE_SURFACE
    return impl_->diffuse;
#else
    return 0;
#endif
}

std::size_t FrameBuilder::triangles() const {
#if MN_HAVE_SURFACE
    return impl_->triangles;
#else
    return 0;
#endif
}

void FrameBuilder::bounds(Vec3f& lo, Vec3f& hi) const {
    lo = {-0.5f, 0, -0.5f};
    hi = {0.5f, 1, 0.5f};
#if MN_HAVE_SPH
    const sph::ContainerConfig& c = impl_->scene->modules.sph.container;
    if (c.shape == sph::ContainerShape::Box) {
        lo = {-c.size.x / 2, 0, -c.size.z / 2};
        hi = {c.size.x / 2, c.size.y, c.size.z / 2};
    } else {
        lo = {-c.radius, 0, -c.radius};
        hi = {c.radius, c.height, c.radius};
    }
    lo = lo + c.position;
    hi = hi + c.position;
    // Drops that start above the container are in the picture too.
    for (const sph::Drop& d : impl_->scene->modules.sph.drops) {
        const Vec3f r{d.radius, d.radius, d.radius};
        const Vec3f a = d.center - r, b = d.center + r;
        lo = {std::min(lo.x, a.x), std::min(lo.y, a.y), std::min(lo.z, a.z)};
        hi = {std::max(hi.x, b.x), std::max(hi.y, b.y), std::max(hi.z, b.z)};
    }
#endif
}

#if MN_HAVE_RENDER
render::OrbitCamera FrameBuilder::initialCamera(float aspect) const {
    render::OrbitCamera cam(impl_->scene->modules.render.camera);
    if (impl_->scene->modules.render.autoCamera) {
        Vec3f lo, hi;
        bounds(lo, hi);
        cam.frame(lo, hi, aspect);
    }
    return cam;
}

const render::FrameInput& FrameBuilder::build(SceneRunner& runner, render::ViewMode view,
                                              render::ParticleColoring coloring, bool bubbles) {
    Impl& m = *impl_;
    m.input = {};
    surfaceInBuildMs_ = 0;
#if MN_HAVE_SPH
    const sph::Simulation& sim = *runner.simulation();
    const sph::ParticleView v = sim.view();
    const std::span<const Vec3f> positions(v.position, v.count);

    // Liquid surface (the surface module's mesh of this state) and spray.
#if MN_HAVE_SURFACE
    surface::SurfaceModule* sm = runner.surface();
    if (view != render::ViewMode::Particles && sm) {
        const auto t0 = std::chrono::steady_clock::now();
        const surface::Mesh& mesh = sm->currentMesh(runner.jobs(), runner.engine().stepCount());
        surfaceInBuildMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        surfaceMs_ = sm->lastExtractMs();
        const surface::ExtractionStats& es = sm->extractor().stats();
        surfaceCost_ = {es.binMs, es.fieldMeshMs, es.mergeMs, es.smoothMs};
        m.input.surface = render::makeMeshView(mesh);
        m.triangles = mesh.triangleCount();
    }
    // Spray and foam as sprites (foam fades out over the last third of its life); the
    // diffuse bubbles join the bubbles below.
    std::size_t diffuseBubbles = 0;
    const surface::DiffuseParticles* spray = sm ? sm->spray() : nullptr;
    if (spray) {
        const auto t0 = std::chrono::steady_clock::now();
        advanceSpray(runner);
        m.sprayPositions.clear();
        m.sprayOpacity.clear();
        const auto kinds = spray->kinds();
        for (std::size_t i = 0; i < kinds.size(); ++i) {
            if (kinds[i] == surface::DiffuseKind::Bubble) {
                ++diffuseBubbles;
                continue;
            }
            m.sprayPositions.push_back(spray->positions()[i]);
            m.sprayOpacity.push_back(kinds[i] == surface::DiffuseKind::Spray
                                         ? 0.5f
                                         : 0.8f * std::min(1.0f, 3.0f * spray->lifeFraction(i)));
        }
        m.diffuse = spray->size();
        m.input.spray.positions = m.sprayPositions;
        m.input.spray.opacity = m.sprayOpacity;
        m.input.spray.radius = float(m.scene->modules.surface.spray.radius);
        m.input.spray.depthBias = m.scene->modules.sph.spacing;
        buildSprayMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        sprayMs_ += buildSprayMs_;
    }
#endif
    // Particles.
    if (view != render::ViewMode::Surface) {
        switch (coloring) {
            case render::ParticleColoring::Phase:
                m.colors = render::colorByPhase({v.phase, v.count});
                break;
            case render::ParticleColoring::Bubble:
                runner.bubbles()->particleBubbles(v.count, m.bubbleIds);
                m.colors = render::colorByBubble(m.bubbleIds);
                break;
            case render::ParticleColoring::Pressure:
                m.colors = render::colorByScalar({v.pressure, v.count});
                break;
            case render::ParticleColoring::Speed:
                m.scalars = render::speeds({v.velocity, v.count});
                m.colors = render::colorByScalar(m.scalars);
                break;
        }
        m.input.particles.positions = positions;
        m.input.particles.colors = m.colors;
        const float r = m.scene->modules.render.particleRadius;
        m.input.particles.radius = r > 0 ? r : 0.5f * m.scene->modules.sph.spacing;
    }
    // Bubbles.
    if (bubbles && runner.bubbles()) {
        const auto& c = runner.bubbles()->bubbleCenters();
        m.bubbleCenters.resize(c.size() / 3);
        for (std::size_t i = 0; i < m.bubbleCenters.size(); ++i)
            m.bubbleCenters[i] = {c[3 * i], c[3 * i + 1], c[3 * i + 2]};
        m.bubbleRadii = runner.bubbles()->bubbleRadii();
#if MN_HAVE_SURFACE
        if (spray && diffuseBubbles > 0) {
            const float r = float(m.scene->modules.surface.spray.radius);
            const auto kinds = spray->kinds();
            for (std::size_t i = 0; i < kinds.size(); ++i)
                if (kinds[i] == surface::DiffuseKind::Bubble) {
                    m.bubbleCenters.push_back(spray->positions()[i]);
                    m.bubbleRadii.push_back(r);
                }
        }
#endif
        m.input.bubbles.centers = m.bubbleCenters;
        m.input.bubbles.radii = m.bubbleRadii;
    }
    // Container in its current pose (render: centred on its origin; SPH: origin on the floor).
    const sph::ContainerConfig& cc = sim.config().container;
    const sph::RigidTransform& pose = const_cast<sph::Simulation&>(sim).container().transform();
    render::ContainerView& cv = m.input.container;
    float halfHeight = 0;
    if (cc.shape == sph::ContainerShape::Box) {
        cv.shape = render::ContainerShape::Box;
        cv.halfExtents = cc.size * 0.5f;
        halfHeight = cc.size.y / 2;
    } else {
        cv.shape = render::ContainerShape::Cylinder;
        cv.radius = cc.radius;
        cv.height = cc.height;
        halfHeight = cc.height / 2;
    }
    cv.open = !cc.closed;
    Eigen::Matrix4f t = Eigen::Matrix4f::Identity();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) t(r, c) = pose.R[r][c];
    const Vec3f centre = pose.apply(Vec3f{0, halfHeight, 0});
    t(0, 3) = centre.x;
    t(1, 3) = centre.y;
    t(2, 3) = centre.z;
    cv.transform = t;
#else
    (void)runner, (void)view, (void)coloring, (void)bubbles;
#endif
    return m.input;
}
#endif

}  // namespace mn::app
