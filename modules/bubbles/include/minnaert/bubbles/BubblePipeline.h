#pragma once
// The per-frame bubble work without the Engine: cluster -> track -> sub-grid
// -> acoustics. BubblesModule runs the same four stages as frame systems; tests,
// benchmarks and tools call them directly.
//
//   mn::bubbles::BubblePipeline p(config);
//   p.runFrame(jobs, time, dt, {positions, phases, velocities, pressures}, ids);
//   for (const auto& e : p.frameEvents()) ...;   // this frame's events (with acoustics)
//
// The events reach the audio thread through the audio module's frame system
// audio.voices (mn::audio::VoiceModule), which maps them to voices into the
// AudioStream's lock-free ring: the one hand-off between the threads.
// Thread safety: stages from one thread at a time (they run parallel loops
// themselves).
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "minnaert/acoustics/BubbleAcoustics.h"
#include "minnaert/bubbles/BubbleClusterer.h"
#include "minnaert/bubbles/BubbleEvent.h"
#include "minnaert/bubbles/BubbleTracker.h"
#include "minnaert/bubbles/BubblesConfig.h"
#include "minnaert/bubbles/SubgridBubbles.h"
#include "minnaert/engine/Storage.h"

namespace mn::bubbles {

struct PipelineStats {
    std::uint64_t events = 0;   // all events made
    std::uint64_t audible = 0;  // of them with kAudible (acoustics: a voice someone hears)
};

class BubblePipeline {
public:
    explicit BubblePipeline(const BubblesConfig& config = {});
    const BubblesConfig& config() const { return config_; }

    // Stages (in this order each frame). With ids (the particles' stable ids),
    // cluster() gives the clusterer which particles were in a bubble last frame
    // (its hysteresis); without, every component is judged afresh.
    void cluster(JobSystem& jobs, const ClusterInput& input, std::span<const Entity> ids = {});
    // dt > 0: the frame's length; each resolved event is placed inside the frame
    // (at a time drawn from its identity), not at its end.
    void track(double time, std::span<const Entity> ids, double dt = 0);
    void subgrid(JobSystem& jobs, double time, double dt, std::span<const Vec3f> positions,
                 std::span<const Entity> ids);
    // The frame's new events get their acoustics (frequency, decay, amplitude, kAudible).
    void emit();
    // Bubbles handed over by the resolved model (after cluster, before subgrid): each a
    // sub-grid bubble of that volume's radius (SubgridBubbles::adopt).
    struct Handover {
        Vec3f position{};
        float volume = 0;  // [m^3]
        double time = 0;
        bool born = false;
    };
    void adopt(std::span<const Handover> handovers);
    // All four.
    void runFrame(JobSystem& jobs, double time, double dt, const ClusterInput& input, std::span<const Entity> ids);

    const BubbleSet& bubbles() const { return clusterer_.result(); }
    const std::vector<BubbleEvent>& frameEvents() const { return events_; }
    const PipelineStats& stats() const { return stats_; }
    BubbleClusterer& clusterer() { return clusterer_; }
    BubbleTracker& tracker() { return tracker_; }
    SubgridBubbles& subgridBubbles() { return subgrid_; }
    const acoustics::BubbleAcoustics& acoustics() const { return acoustics_; }
    const Excitation& excitation() const { return excitation_; }
    // Scratch for hosts that gather ids from a Table.
    std::vector<Entity>& idScratch() { return ids_; }

private:
    BubblesConfig config_;
    BubbleClusterer clusterer_;
    BubbleTracker tracker_;
    SubgridBubbles subgrid_;
    acoustics::BubbleAcoustics acoustics_;
    Excitation excitation_;
    std::vector<BubbleEvent> events_;
    std::size_t emitted_ = 0;  // events_ already emitted this frame
    std::vector<Entity> ids_;
    std::vector<std::uint8_t> wasTrapped_;
    PipelineStats stats_;
};

}  // namespace mn::bubbles
