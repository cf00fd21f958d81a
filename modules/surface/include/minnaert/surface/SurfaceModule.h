#pragma once
// Surface extraction and the diffuse spray as an engine module. Phase::Frame systems:
//   surface.extract  reads particles, particles.position, particles.phase, sph.grid; writes
//                    surface.mesh (in the frames whose mesh a host draws: setMeshWanted). The
//                    field reads the sph module's neighbour grid (world resource "sph.grid",
//                    PointGrid.h) while the table's rows are those it was built over; without
//                    it (no sph module, or rows added or removed since) the extractor bins.
//   surface.spray    reads particles, particles.position, particles.velocity, particles.phase;
//                    writes surface.spray (every frame once enabled, so that the spray follows
//                    the liquid between the pictures)
// Particles come from the "particles" table (columns "position", "velocity", "phase": 0 is
// liquid), as the sph module fills it. Neither system costs anything until a host asks for
// its output: a run without pictures extracts nothing.
// The container is the host's to describe (this module knows none): setSmoothingScale (no
// smoothing of the free surface next to a wall) and setInside (where spray may live), each
// called with the current state.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "minnaert/engine/Module.h"
#include "minnaert/surface/DiffuseParticles.h"
#include "minnaert/surface/Mesh.h"
#include "minnaert/surface/SurfaceExtractor.h"

namespace mn::surface {

class SurfaceModule final : public Module {
public:
    // spray: the diffuse particles' settings (none: no spray).
    SurfaceModule(const Settings& settings, std::optional<DiffuseSettings> spray);
    ~SurfaceModule() override;
    const char* name() const override { return "surface"; }
    void registerWith(Registry& registry) override;

    void setSmoothingScale(std::function<float(Vec3f position, Vec3f normal)> f) { smoothingScale_ = std::move(f); }
    const std::function<float(Vec3f, Vec3f)>& smoothingScale() const { return smoothingScale_; }
    void setInside(std::function<bool(Vec3f)> f) { inside_ = std::move(f); }
    // Extract the mesh in each frame from now on (true) or not.
    void setMeshWanted(bool wanted) { meshWanted_ = wanted; }
    void setSprayEnabled(bool enabled) { sprayEnabled_ = enabled; }

    // The mesh of the particles after `steps` simulation steps (Engine::stepCount()): the
    // frame system's, or extracted now when it is of another state (the initial one, a
    // frame that did not want it, a single step).
    const Mesh& currentMesh(JobSystem& jobs, std::uint64_t steps);
    const Mesh& mesh() const { return mesh_; }
    const SurfaceExtractor& extractor() const { return extractor_; }
    double lastExtractMs() const { return extractMs_; }  // wall time of the last extraction
    // Spray, foam and bubbles (null without spray), and the wall time of its steps since
    // the last call [ms].
    const DiffuseParticles* spray() const { return spray_.get(); }
    double takeSprayMs();

private:
    void extract(JobSystem& jobs, std::uint64_t steps);
    void stepSpray(JobSystem& jobs, float dt);

    SurfaceExtractor extractor_;
    std::unique_ptr<DiffuseParticles> spray_;
    std::function<float(Vec3f, Vec3f)> smoothingScale_;
    std::function<bool(Vec3f)> inside_;
    Table* table_ = nullptr;  // "particles"
    World* world_ = nullptr;
    Mesh mesh_;
    std::vector<std::uint8_t> meshLiquid_, sprayLiquid_;  // one each: the two systems may run at once
    bool meshWanted_ = false, sprayEnabled_ = false;
    std::uint64_t meshSteps_ = ~std::uint64_t(0);  // the step count the mesh is of
    double extractMs_ = 0, sprayMs_ = 0;
};

}  // namespace mn::surface
