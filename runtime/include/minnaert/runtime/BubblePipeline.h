#pragma once
// The app's side of the bubbles module (mn::bubbles::BubblesModule, frame
// systems cluster -> track -> subgrid -> emit, then audio.voices): after each
// frame it turns the frame's events (with their acoustic parameters) into
// BubbleEventRows for the CSV and keeps per-particle bubble ids for snapshots
// and the render.
// Without the bubbles module (or with "bubbles": {"enabled": false}) it
// reports nothing.
#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>


namespace mn::bubbles {
class BubblePipeline;
struct BubbleEvent;
}

namespace mn::runtime {

// One bubble event as the CSV writes it (kind as bubbles::kindName gives it).
struct BubbleEventRow {
    double time = 0;            // simulated time [s]
    const char* kind = "";      // created, merged, split, popped, subgrid...
    std::int64_t bubble = -1;   // bubble id
    std::int64_t other = -1;    // the other bubble of a merge/split (-1: none)
    double radius = 0;          // [m]
    double x = 0, y = 0, z = 0;  // position [m]
    double depth = 0;           // below the free surface [m]
    double frequency = 0;       // Minnaert frequency [Hz] (0: not computed / culled)
    double damping = 0;         // amplitude decay rate [1/s]
    double glide = 0;           // van den Doel's xi [-]
    double amplitude = 0;       // relative amplitude [-]
    bool subgrid = false;       // a sub-grid (unresolved) bubble
    bool audible = false;       // acoustics says it is heard: a voice is asked for
    std::int64_t ends = -1;     // the bubble whose ring it ends (burst, absorbed; -1: none)
};


class BubblePipeline {
public:
    // module: the bubbles module's pipeline (null: none).
    explicit BubblePipeline(bubbles::BubblePipeline* module);
    ~BubblePipeline();
    BubblePipeline(const BubblePipeline&) = delete;
    BubblePipeline& operator=(const BubblePipeline&) = delete;

    // After Engine::frame: appends this frame's events to rows.
    void update(std::size_t particles, std::vector<BubbleEventRow>& rows);

    bool active() const { return module_ != nullptr; }
    // The last frame's typed events, with acoustics (empty without the module).
    std::span<const bubbles::BubbleEvent> frameEvents() const;
    std::size_t liveBubbles() const;
    std::size_t subgridBubbles() const;
    // Bubble id per particle row of the last update (-1: none), for snapshots.
    void particleBubbles(std::size_t particles, std::vector<std::int32_t>& out) const;
    // Centres (xyz) and radii of the last frame's bubbles (render): the resolved ones, then
    // the sub-grid ones (too small for the particles, bubbles module's SubgridBubbles).
    const std::vector<float>& bubbleCenters() const { return centers_; }
    const std::vector<float>& bubbleRadii() const { return radii_; }
    const std::map<std::string, std::uint64_t>& eventCounts() const { return counts_; }
    // Times [s] of the last update's drop impacts that entrained air someone hears (an
    // audible sub-grid bubble born at the impact).
    const std::vector<double>& impactTimes() const { return impactTimes_; }
    double lastMs() const { return lastMs_; }

private:
    bubbles::BubblePipeline* module_;
    std::vector<float> centers_, radii_;
    std::vector<std::int32_t> particleBubble_;
    std::vector<double> impactTimes_;
    std::map<std::string, std::uint64_t> counts_;
    double lastMs_ = 0;
};

}  // namespace mn::runtime
