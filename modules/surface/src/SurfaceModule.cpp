#include "minnaert/surface/SurfaceModule.h"

#include <algorithm>
#include <chrono>

#include "minnaert/engine/Trace.h"

namespace mn::surface {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
// out[i] = 1 where the particle is liquid (phase 0).
void liquidMask(const Column<std::uint8_t>& phase, std::size_t n, std::vector<std::uint8_t>& out) {
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = phase[i] == 0 ? 1 : 0;
}
}  // namespace

SurfaceModule::SurfaceModule(const Settings& settings, std::optional<DiffuseSettings> spray) : extractor_(settings) {
    if (spray) spray_ = std::make_unique<DiffuseParticles>(*spray);
}

SurfaceModule::~SurfaceModule() = default;

void SurfaceModule::registerWith(Registry& registry) {
    Table& t = registry.world().addTable("particles");
    // Registers or finds them (the sph module registers the same names and types).
    t.addColumn<Vec3f>("position");
    t.addColumn<Vec3f>("velocity");
    t.addColumn<std::uint8_t>("phase");
    table_ = &t;
    world_ = &registry.world();
    for (const char* r : {"particles", "particles.position", "particles.velocity", "particles.phase", "sph.grid",
                          "surface.mesh", "surface.spray"})
        registry.declareResource(r);
    // depends on: the step's integrate (particles.position) and emit (particles), and the
    // step's grid (sph.grid, when an sph module publishes one).
    registry.addSystem(Phase::Frame, {"surface.extract", {"particles", "particles.position", "particles.phase", "sph.grid"},
                                      {"surface.mesh"}, [this](SystemContext& c) {
                                          if (meshWanted_) extract(c.jobs, c.step);
                                      }});
    if (spray_)
        registry.addSystem(Phase::Frame,
                           {"surface.spray", {"particles", "particles.position", "particles.velocity", "particles.phase"},
                            {"surface.spray"}, [this](SystemContext& c) {
                                if (sprayEnabled_) stepSpray(c.jobs, float(std::min(c.dt, 0.1)));
                            }});
}

const Mesh& SurfaceModule::currentMesh(JobSystem& jobs, std::uint64_t steps) {
    if (steps != meshSteps_) extract(jobs, steps);
    return mesh_;
}

void SurfaceModule::extract(JobSystem& jobs, std::uint64_t steps) {
    MN_TRACE_ZONE(jobs.trace(), "surface.extract");
    const auto t0 = Clock::now();
    const Column<Vec3f> x = table_->column<Vec3f>("position");
    const Column<std::uint8_t> phase = table_->column<std::uint8_t>("phase");
    liquidMask(phase, table_->size(), meshLiquid_);
    Particles p;
    p.positions = x.span();
    p.liquid = meshLiquid_;
    p.smoothingScale = smoothingScale_;
    // The sph module's grid of this table's rows, when there is one (used while current).
    if (world_->hasResource("sph.grid")) {
        const PointGridView& g = world_->resource<PointGridView>("sph.grid");
        if (g.table == table_) p.grid = &g;
    }
    extractor_.extract(jobs, p, mesh_);
    meshSteps_ = steps;
    extractMs_ = msSince(t0);
}

void SurfaceModule::stepSpray(JobSystem& jobs, float dt) {
    if (!(dt > 0)) return;
    MN_TRACE_ZONE(jobs.trace(), "spray.step");
    const auto t0 = Clock::now();
    const Column<Vec3f> x = table_->column<Vec3f>("position");
    const Column<Vec3f> v = table_->column<Vec3f>("velocity");
    const Column<std::uint8_t> phase = table_->column<std::uint8_t>("phase");
    liquidMask(phase, table_->size(), sprayLiquid_);
    DiffuseInput in;
    in.positions = x.span();
    in.velocities = v.span();
    in.liquid = sprayLiquid_;
    in.inside = inside_;
    spray_->step(jobs, in, dt);
    sprayMs_ += msSince(t0);
}

double SurfaceModule::takeSprayMs() {
    const double ms = sprayMs_;
    sprayMs_ = 0;
    return ms;
}

}  // namespace mn::surface
