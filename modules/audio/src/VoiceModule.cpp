#include "minnaert/audio/VoiceModule.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "minnaert/audio/WaveBank.h"
#include "minnaert/bubbles/BubblePipeline.h"

namespace mn::audio {

VoiceModule::VoiceModule(AudioStream& stream)
    : stream_(stream), mapping_(BubbleVoiceMapping::fromBank(*stream.bank())) {}

void VoiceModule::registerWith(Registry& registry) {
    World& world = registry.world();
    registry.declareResource("audio.stream");
    if (!world.hasResource("bubbles.pipeline")) return;
    registry.declareResource("bubbles.events");
    const bubbles::BubblePipeline* p = &world.resource<bubbles::BubblePipeline>("bubbles.pipeline");
    // depends on: bubbles.emit (bubbles.events with their acoustics).
    registry.addSystem(Phase::Frame, {"audio.voices", {"bubbles.events"}, {"audio.stream"},
                                      [this, p](SystemContext&) { push(p->frameEvents()); }});
}

void VoiceModule::push(std::span<const bubbles::BubbleEvent> frameEvents) {
    events_.clear();
    releases_.clear();
    spans_.clear();
    const WaveBank& bank = *stream_.bank();
    for (const bubbles::BubbleEvent& e : frameEvents) {
        // The bubble burst or was absorbed: its ring stops (releases go first, so a pop of
        // the same bubble at the same time keeps its own voice).
        VoiceEvent v;
        if (bubbleRelease(e, v)) releases_.push_back(v);
        if (!bubbleVoice(e, mapping_, v)) continue;
        events_.push_back(v);
        const WaveTable& table = bank[v.waveform];
        const double length = table.looped() ? (v.damping > 0 ? std::log(1000.0) / v.damping : 1e9)
                                             : double(table.length()) / table.sampleRate();
        spans_.push_back({e.time, e.time + length});
    }
    if (live_) {
        // Due from the moment the frame is handed over, at the events' spacing in simulation
        // time, whether the simulation keeps pace with the wall clock or not (LiveClock).
        double earliest = std::numeric_limits<double>::infinity();
        for (const VoiceEvent& e : releases_) earliest = std::min(earliest, e.time);
        if (!muted_)
            for (const VoiceEvent& e : events_) earliest = std::min(earliest, e.time);
        live_->beginFrame(earliest, stream_.now());
        for (std::vector<VoiceEvent>* list : {&releases_, &events_})
            for (VoiceEvent& e : *list) {
                e.dueTimeNs = live_->dueNs(e.time);
                e.time = double(e.dueTimeNs) * 1e-9;  // the stream's time base: its clock
            }
    }
    if (!releases_.empty()) stream_.push(std::span<const VoiceEvent>(releases_));
    if (muted_ || events_.empty()) {
        spans_.clear();
        return;
    }
    const std::size_t accepted = stream_.push(std::span<const VoiceEvent>(events_));
    requested_ += accepted;
    spans_.resize(std::min(spans_.size(), accepted));
}

}  // namespace mn::audio
