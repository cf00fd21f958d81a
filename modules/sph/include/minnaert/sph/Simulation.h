#pragma once
// The SPH simulation without the Engine: owns (or uses) the "particles" table of
// a World and steps it with a JobSystem& passed to every call (the host owns
// the threads). Tests and other modules drive it directly; SphModule registers
// the same step systems in an Engine.
//
//   mn::SerialJobSystem jobs;
//   auto config = mn::sph::readSphConfig(scene);
//   mn::sph::Simulation sim(config);          // or Simulation(world, config)
//   sim.initialize(jobs);                      // container, fluid blocks
//   sim.advance(jobs, 1.0 / 60);               // adaptive substeps to the frame end
//   const auto& d = sim.diagnostics();
//
// One step is a list of job-graph systems (stepSystems()), in this order:
//   sph.emit -> sph.grid -> sph.density -> sph.forces -> sph.divergence -> sph.pressure
//   -> sph.integrate, then the systems other code added (addStepSystem, e.g.
//   twophase.afterStep).
// Under an Engine, SphModule registers them in the engine's step graph; without
// one, step() runs them through a JobGraph of its own. Either way JobGraph::runNode
// is the one driver: each system is timed (StepTimings) and traced once, and its
// declared access is checked (minnaert/engine/Access.h).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "minnaert/engine/JobGraph.h"
#include "minnaert/engine/JobSystem.h"
#include "minnaert/engine/StepTimings.h"
#include "minnaert/engine/Storage.h"
#include "minnaert/engine/Trace.h"
#include "minnaert/sph/Container.h"
#include "minnaert/sph/Diagnostics.h"
#include "minnaert/sph/Force.h"
#include "minnaert/sph/Kernels.h"
#include "minnaert/engine/PointGrid.h"
#include "minnaert/sph/NeighbourGrid.h"
#include "minnaert/sph/NeighbourLists.h"
#include "minnaert/sph/Particles.h"
#include "minnaert/sph/PressureSolver.h"
#include "minnaert/sph/SceneConfig.h"

namespace mn::sph {

class BoundaryListCache;

// Volume of one particle of a cubic lattice of `spacing` so that the lattice at
// rest has density rho0 exactly: V0 = 1 / sum_lattice W(|n| spacing).
float latticeVolume(const Kernels& kernels, float spacing);

class Simulation {
public:
    // Uses world.addTable("particles") (creating the SPH columns on it).
    Simulation(World& world, const SceneConfig& config);
    // Owns a World of its own.
    explicit Simulation(const SceneConfig& config);
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    // Builds the container and the scene's fluid blocks (drops come later, at
    // their time). Derives particle masses (rho0 spacing^3) and WCSPH stiffness
    // where the config leaves them 0. Call once before stepping.
    void initialize(JobSystem& jobs);

    // Appends particles (rows of the table); returns the first new row.
    std::size_t addParticles(std::span<const Vec3f> positions, Vec3f velocity, std::uint8_t phase);
    std::size_t addParticles(std::span<const Vec3f> positions, std::span<const Vec3f> velocities,
                             std::uint8_t phase);

    // ---- stepping ----
    // Adaptive step length for the current state, at most maxDt [s] (also sets
    // diagnostics().dtLimit). When maxDt (the time left to a frame end) is more than
    // one step but less than two, half of it, so that no sliver of a step is left.
    // Needs a current neighbour grid; computes one if stale.
    float nextTimeStep(JobSystem& jobs, float maxDt);
    // One step of exactly dt [s] (dt > 0, finite): runs stepSystems() and the added
    // systems. Throws SimulationError on non-finite state, naming step and particle. A
    // step shorter than timeStep.min only moves the particles with their velocities (no
    // forces, no pressure solve), under an Engine too.
    void step(JobSystem& jobs, float dt);
    // nextTimeStep then step; returns dt.
    float stepAdaptive(JobSystem& jobs, float maxDt);
    // Substeps until `duration` [s] has passed (the last one shortened); returns the count.
    int advance(JobSystem& jobs, double duration);

    // ---- the step as job-graph systems ----
    // The stages as systems with their declared reads and writes (dt from the context).
    std::vector<SystemDesc> stepSystems();
    // The systems step() runs, as declared so far: the stages with what the forces added
    // at construction declared (Force::declare), then any addStepSystem.
    const std::vector<SystemDesc>& declaredStepSystems() const { return systems_; }
    // The resources the stages name (columns of "particles" and the module's own).
    static const std::vector<std::string>& stepResources();
    // Adds a system that step() runs after the stages (under an Engine its module
    // registers it there). Before the first step.
    void addStepSystem(SystemDesc system);
    // Adds to a stage's declared access, for code plugged into it (forces in sph.forces).
    void extendStepSystem(const std::string& name, const std::vector<std::string>& reads,
                          const std::vector<std::string>& writes);
    // True when a step of dt only coasts (dt < timeStep.min): the stages before
    // sph.integrate do nothing.
    bool coasts(float dt) const { return dt < config_.timeStep.minStep; }

    // ---- stages of one step (what the systems run, in order) ----
    void stageEmit(JobSystem& jobs);          // drops due at time(); reorder by cell when due
    void stageGrid(JobSystem& jobs);          // container pose, grid, neighbour lists
    void stageDensity(JobSystem& jobs);       // density (fluid + boundary), solver.prepare
    void stageForces(JobSystem& jobs, float dt);      // acceleration = sum of forces
    void stageDivergence(JobSystem& jobs, float dt);  // v += dt a; solver.divergenceSolve
    void stagePressure(JobSystem& jobs, float dt);    // solver.pressureSolve
    void stageIntegrate(JobSystem& jobs, float dt);   // x += dt v, projection, checks, diagnostics

    // ---- extension points ----
    // Runs after the forces added before it; what its Force::declare names extends
    // sph.forces (so a force that declares columns comes before the first step).
    void addForce(std::unique_ptr<Force> force);
    // An extra time-step limit [s] (e.g. air displacement per step); name shows in dtLimit.
    void addTimeStepLimit(std::string name, std::function<float(const ForceContext&)> limit);
    const std::vector<std::unique_ptr<Force>>& forces() const { return forces_; }

    // ---- access ----
    World& world() { return *world_; }
    Table& table() { return *table_; }
    const Table& table() const { return *table_; }
    const ParticleColumns& columns() const { return cols_; }
    ParticleView view() const { return viewOf(cols_); }
    std::size_t particleCount() const { return table_->size(); }
    const SceneConfig& config() const { return config_; }
    PhaseTable& phases() { return config_.phases; }
    const Kernels& kernels() const { return kernels_; }
    float supportRadius() const { return kernels_.supportRadius; }
    Container& container() { return container_; }
    const NeighbourGrid& grid() const { return grid_; }
    // Keeps *view describing grid() (this step's, with the step count and the table's
    // rowsVersion at its build) from the next sph.grid stage on, for readers outside the
    // step (SphModule publishes it as the world resource "sph.grid"). Null: none.
    void publishGrid(PointGridView* view) { published_ = view; }
    const NeighbourLists& neighbours() const { return fluidNb_; }
    const NeighbourLists& boundaryNeighbours() const { return boundaryNb_; }
    PressureSolver& solver() { return *solver_; }
    const Diagnostics& diagnostics() const { return diag_; }
    // Milliseconds per system of the steps step() ran (not those an Engine ran: see
    // Engine::timings()); stageTimes() sums the SPH stages' share.
    const StepTimings& timings() const { return timings_; }
    StageTimes stageTimes() const;
    void resetStageTimes() { timings_.reset(); }
    double time() const { return time_; }
    std::uint64_t stepCount() const { return steps_; }
    void setTrace(Trace* trace) { trace_ = trace; }
    // Makes a ForceContext for the current state (valid until the next structural change).
    ForceContext context(JobSystem& jobs, float dt);

private:
    void setup();
    void computeDensity(JobSystem& jobs);
    void reorder(JobSystem& jobs);

    std::unique_ptr<World> ownedWorld_;
    World* world_ = nullptr;
    Table* table_ = nullptr;
    ParticleColumns cols_{};
    SceneConfig config_;
    Kernels kernels_;
    Container container_;
    NeighbourGrid grid_;
    PointGridView* published_ = nullptr;  // publishGrid
    NeighbourLists fluidNb_, boundaryNb_;
    std::vector<Vec3f> localScratch_;
    std::unique_ptr<BoundaryListCache> boundaryCache_;  // the walls' lists between steps
    std::unique_ptr<PressureSolver> solver_;
    std::vector<std::unique_ptr<Force>> forces_;
    std::vector<std::pair<std::string, std::function<float(const ForceContext&)>>> extraLimits_;
    std::vector<bool> dropDone_;
    Diagnostics diag_{};
    // The step's systems: stages with extensions, then added systems; the graph that
    // step() runs is built from them on first use.
    std::vector<SystemDesc> systems_;
    std::unique_ptr<JobGraph> graph_;
    StepTimings timings_;
    bool gridFresh_ = false;  // grid_ already built on the current positions (by a reorder)
    Trace* trace_ = nullptr;
    double time_ = 0;
    std::uint64_t steps_ = 0;
    bool initialized_ = false;
};

}  // namespace mn::sph
