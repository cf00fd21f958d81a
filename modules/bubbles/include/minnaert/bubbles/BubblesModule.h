#pragma once
// The bubbles pipeline as an engine module. registerWith adds a world resource
// "bubbles.pipeline" (a BubblePipeline) and these Phase::Frame systems:
//   bubbles.cluster  reads particles, particles.{position,velocity,phase,pressure,air.volume};
//                    writes bubbles.set
//   bubbles.track    writes bubbles.set (ids written into it), bubbles.events
//   bubbles.subgrid  reads bubbles.set, particles, particles.{position,velocity};
//                    writes bubbles.subgrid, bubbles.events, air.handovers (drains it)
//   bubbles.emit     reads bubbles.subgrid; writes bubbles.events (their acoustics)
// Particles come from the "particles" table of the sph module (columns
// "position", "velocity", "phase" uint8 0 liquid / 1 air, "pressure"); stable
// ids are the table's entities. Resource names it reads are declared here too,
// so the module also runs on a table filled by something else (tests).
#include "minnaert/bubbles/BubblePipeline.h"
#include "minnaert/engine/Module.h"

namespace mn::bubbles {

class BubblesModule final : public Module {
public:
    explicit BubblesModule(const BubblesConfig& config) : config_(config) {}
    const char* name() const override { return "bubbles"; }
    void registerWith(Registry& registry) override;

    // Valid after registerWith (Engine::addModule).
    BubblePipeline& pipeline() { return *pipeline_; }

private:
    BubblesConfig config_;
    BubblePipeline* pipeline_ = nullptr;
};

}  // namespace mn::bubbles
