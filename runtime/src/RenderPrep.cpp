#include "minnaert/runtime/RenderPrep.h"

#include <algorithm>
#include <chrono>

#include "minnaert/engine/Trace.h"
#include "minnaert/render/ParticleColors.h"
#include "minnaert/runtime/Scene.h"
#include "minnaert/sph/Simulation.h"
#if MN_HAVE_SURFACE
#include "minnaert/surface/SurfaceModule.h"
#endif
#if MN_HAVE_BUBBLES
#include "minnaert/bubbles/BubblePipeline.h"
#endif

namespace mn::runtime {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
}  // namespace

FrameView sceneFrameView(const Scene& scene) {
    const render::RenderConfig& r = scene.modules.render;
    return {r.view, r.particleColor, r.drawBubbles};
}

void sceneBounds(const Scene& scene, Vec3f& lo, Vec3f& hi) {
    const sph::ContainerConfig& c = scene.modules.sph.container;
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
    for (const sph::Drop& d : scene.modules.sph.drops) {
        const Vec3f r{d.radius, d.radius, d.radius};
        const Vec3f a = d.center - r, b = d.center + r;
        lo = {std::min(lo.x, a.x), std::min(lo.y, a.y), std::min(lo.z, a.z)};
        hi = {std::max(hi.x, b.x), std::max(hi.y, b.y), std::max(hi.z, b.z)};
    }
}

render::OrbitCamera sceneCamera(const Scene& scene, float aspect) {
    render::OrbitCamera cam(scene.modules.render.camera);
    if (scene.modules.render.autoCamera) {
        Vec3f lo, hi;
        sceneBounds(scene, lo, hi);
        cam.frame(lo, hi, aspect);
    }
    return cam;
}

RenderPrepModule::RenderPrepModule(const Scene& scene, sph::Simulation& sim, surface::SurfaceModule* surface,
                                   bubbles::BubblePipeline* bubbles)
    : scene_(scene), sim_(sim), surface_(surface), bubbles_(bubbles), view_(sceneFrameView(scene)) {}

RenderPrepModule::~RenderPrepModule() = default;

void RenderPrepModule::registerWith(Registry& registry) {
    Table& t = registry.world().addTable("particles");
    // Registers or finds them (the sph module registers the same names and types).
    t.addColumn<Vec3f>("position");
    t.addColumn<Vec3f>("velocity");
    t.addColumn<std::uint8_t>("phase");
    t.addColumn<float>("pressure");
    table_ = &t;
    std::vector<std::string> reads = {"particles",          "particles.position", "particles.velocity",
                                      "particles.phase",    "particles.pressure", "sph.container"};
    if (surface_) reads.insert(reads.end(), {"surface.mesh", "surface.spray"});
    if (bubbles_) reads.insert(reads.end(), {"bubbles.set", "bubbles.subgrid"});
    for (const std::string& r : reads) registry.declareResource(r);
    registry.declareResource("render.frame");
    // depends on: surface.extract and surface.spray (their outputs), bubbles.track and
    // bubbles.subgrid (the bubbles).
    registry.addSystem(Phase::Frame, {"render.prepare", reads, {"render.frame"}, [this](SystemContext& c) {
                                          if (wanted_) prepare(c.jobs, c.step, view_);
                                      }});
}

void RenderPrepModule::request(const FrameView& view, bool wanted) {
    view_ = view;
    wanted_ = wanted;
#if MN_HAVE_SURFACE
    if (surface_) {
        surface_->setMeshWanted(wanted && view.view != render::ViewMode::Particles);
        if (wanted && surface_->spray()) surface_->setSprayEnabled(true);
    }
#endif
}

const render::FrameInput& RenderPrepModule::frame(JobSystem& jobs, std::uint64_t steps, const FrameView& view) {
    preparedNow_ = !(prepared_ && preparedSteps_ == steps && preparedView_ == view && preparedRows_ == table_->size());
    if (preparedNow_) {
        MN_TRACE_ZONE(jobs.trace(), "render.prepare");  // in the frame graph, runNode's zone
        prepare(jobs, steps, view);
    }
    return input_;
}

void RenderPrepModule::prepare(JobSystem& jobs, std::uint64_t steps, const FrameView& view) {
    const auto t0 = Clock::now();
    double surfaceMs = 0;
    input_ = {};
    const std::size_t n = table_->size();
    const Column<Vec3f> x = table_->column<Vec3f>("position");

    // Liquid surface (the surface module's mesh of this state) and spray.
    std::size_t diffuseBubbles = 0;
#if MN_HAVE_SURFACE
    const surface::DiffuseParticles* spray = surface_ ? surface_->spray() : nullptr;
    if (view.view != render::ViewMode::Particles && surface_) {
        const auto s0 = Clock::now();
        const surface::Mesh& mesh = surface_->currentMesh(jobs, steps);
        surfaceMs = msSince(s0);
        input_.surface = render::makeMeshView(mesh);
        triangles_ = mesh.triangleCount();
    }
    // Spray and foam as sprites (foam fades out over the last third of its life); the
    // diffuse bubbles join the bubbles below.
    if (spray) {
        surface_->setSprayEnabled(true);
        sprayPositions_.clear();
        sprayOpacity_.clear();
        const auto kinds = spray->kinds();
        for (std::size_t i = 0; i < kinds.size(); ++i) {
            if (kinds[i] == surface::DiffuseKind::Bubble) {
                ++diffuseBubbles;
                continue;
            }
            sprayPositions_.push_back(spray->positions()[i]);
            sprayOpacity_.push_back(kinds[i] == surface::DiffuseKind::Spray
                                        ? 0.5f
                                        : 0.8f * std::min(1.0f, 3.0f * spray->lifeFraction(i)));
        }
        diffuse_ = spray->size();
        input_.spray.positions = sprayPositions_;
        input_.spray.opacity = sprayOpacity_;
        input_.spray.radius = float(scene_.modules.surface.spray.radius);
        input_.spray.depthBias = scene_.modules.sph.spacing;
    }
#endif
    // Particles (copied, so that the frame outlives rows added before it is drawn).
    if (view.view != render::ViewMode::Surface) {
        positions_.assign(x.data(), x.data() + n);
        switch (view.coloring) {
            case render::ParticleColoring::Phase: {
                const Column<std::uint8_t> phase = table_->column<std::uint8_t>("phase");
                colors_ = render::colorByPhase({phase.data(), n});
                break;
            }
            case render::ParticleColoring::Bubble:
                bubbleIds_.assign(n, -1);
#if MN_HAVE_BUBBLES
                if (bubbles_) {
                    const bubbles::BubbleSet& set = bubbles_->bubbles();
                    if (set.particleBubble.size() == n)
                        for (std::size_t i = 0; i < n; ++i) {
                            const std::uint32_t k = set.particleBubble[i];
                            if (k != bubbles::kNoBubble) bubbleIds_[i] = std::int32_t(set.bubbles[k].id);
                        }
                }
#endif
                colors_ = render::colorByBubble(bubbleIds_);
                break;
            case render::ParticleColoring::Pressure: {
                const Column<float> p = table_->column<float>("pressure");
                colors_ = render::colorByScalar({p.data(), n});
                break;
            }
            case render::ParticleColoring::Speed: {
                const Column<Vec3f> v = table_->column<Vec3f>("velocity");
                scalars_ = render::speeds({v.data(), n});
                colors_ = render::colorByScalar(scalars_);
                break;
            }
        }
        input_.particles.positions = positions_;
        input_.particles.colors = colors_;
        const float r = scene_.modules.render.particleRadius;
        input_.particles.radius = r > 0 ? r : 0.5f * scene_.modules.sph.spacing;
    }
    // Bubbles: the resolved ones, the sub-grid ones, the diffuse ones.
    if (view.bubbles && bubbles_) {
        bubbleCenters_.clear();
        bubbleRadii_.clear();
#if MN_HAVE_BUBBLES
        for (const bubbles::Bubble& b : bubbles_->bubbles().bubbles) {
            bubbleCenters_.push_back(b.centre);
            bubbleRadii_.push_back(b.radiusVolume);
        }
        const bubbles::SubgridBubbles& sub = bubbles_->subgridBubbles();
        bubbleCenters_.insert(bubbleCenters_.end(), sub.positions().begin(), sub.positions().end());
        bubbleRadii_.insert(bubbleRadii_.end(), sub.radii().begin(), sub.radii().end());
#endif
#if MN_HAVE_SURFACE
        if (spray && diffuseBubbles > 0) {
            const float r = float(scene_.modules.surface.spray.radius);
            const auto kinds = spray->kinds();
            for (std::size_t i = 0; i < kinds.size(); ++i)
                if (kinds[i] == surface::DiffuseKind::Bubble) {
                    bubbleCenters_.push_back(spray->positions()[i]);
                    bubbleRadii_.push_back(r);
                }
        }
#endif
        input_.bubbles.centers = bubbleCenters_;
        input_.bubbles.radii = bubbleRadii_;
    }
    (void)diffuseBubbles;
    // Container in its current pose (render: centred on its origin; SPH: origin on the floor).
    const sph::ContainerConfig& cc = sim_.config().container;
    const sph::RigidTransform& pose = sim_.container().transform();
    render::ContainerView& cv = input_.container;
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

    prepared_ = true;
    preparedSteps_ = steps;
    preparedRows_ = n;
    preparedView_ = view;
    prepareMs_ = std::max(0.0, msSince(t0) - surfaceMs);
}

}  // namespace mn::runtime
