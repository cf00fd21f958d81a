#pragma once
// The module interface. A module registers its tables, columns, resources and
// systems; when its systems run they get an explicit SystemContext. The engine
// never includes a module: modules include the engine.
#include <cstdint>
#include <string>

#include "minnaert/engine/JobGraph.h"
#include "minnaert/engine/JobSystem.h"
#include "minnaert/engine/StepTimings.h"
#include "minnaert/engine/Storage.h"
#include "minnaert/engine/Trace.h"

namespace mn {

// Which schedule a system belongs to: the simulation step (several per frame,
// adaptive dt) or the per-frame work (clustering, surface, audio hand-off).
enum class Phase { Step, Frame };

struct SystemContext {
    JobSystem& jobs;
    World& world;
    Trace* trace;          // may be null
    StepTimings& timings;
    double time = 0;       // simulated time at the start of this run [s]
    double dt = 0;         // step length for Phase::Step [s]; frame length for Phase::Frame
    std::uint64_t step = 0;   // steps run so far
    std::uint64_t frame = 0;  // frames run so far
};

class Registry {
public:
    Registry(World& world, JobGraph& step, JobGraph& frame)
        : world_(world), step_(step), frame_(frame) {}
    World& world() { return world_; }
    // Declares a resource name that systems may read or write.
    void declareResource(const std::string& name) {
        step_.declareResource(name);
        frame_.declareResource(name);
    }
    void addSystem(Phase phase, SystemDesc system) {
        (phase == Phase::Step ? step_ : frame_).add(std::move(system));
    }
    // Adds to another module's system's declared access (JobGraph::extend).
    void extendSystem(Phase phase, const std::string& name, const std::vector<std::string>& reads,
                      const std::vector<std::string>& writes) {
        (phase == Phase::Step ? step_ : frame_).extend(name, reads, writes);
    }

private:
    World& world_;
    JobGraph& step_;
    JobGraph& frame_;
};

class Module {
public:
    virtual ~Module() = default;
    virtual const char* name() const = 0;
    // Tables, columns, resources and systems. Called once, in add order.
    virtual void registerWith(Registry& registry) = 0;
};

}  // namespace mn
