#pragma once
// Maps simulation time [s] to an absolute output sample, sample-exactly, with a
// fixed latency. The first event anchors the mapping: an event with time t
// seen while the audio side renders the block starting at sample P plays at
//     sample(t) = round(t sr) + offset,  offset = P + latency sr - round(t0 sr),
// or, when the caller gives its ideal sample (due time + latency on this
// block's clock) and that has not passed, offset = round(ideal) - round(t0 sr),
// so every later event keeps its spacing in simulation time exactly and lands
// `latency` after the moment the simulation produced it (as long as the
// simulation keeps pace with real time).
//
// Corrections (live outputs only):
//  - late events (the producer or the audio thread ran late) play at once, counted
//    late, and keep their spacing: beginBatch() is told the earliest event a
//    callback popped; when it maps to a sample already rendered, the mapping
//    moves forward by that lateness, so the earliest plays at the block's start
//    and the others follow at their own spacing instead of piling up on one
//    sample. The jitter correction below takes the added delay out again;
//  - when the simulation falls behind or jumps ahead by more than maxLead (a
//    stall, a scene restart; ahead: after its ideal sample when the caller
//    gives one, else after the block's start + latency) the mapping re-anchors
//    on that event (re-anchoring
//    on every late event would ratchet the latency up with each hiccup);
//  - jitter of the anchoring moment itself (a callback that ran late just when
//    the first event came) is removed: for each event the caller passes the
//    ideal sample, due (or push) time + latency on the callback's clock; every
//    0.5 s the smallest (placed - ideal) seen is subtracted from the offset when
//    it exceeds a quarter buffer or 0.5 ms, whichever is less. Spacing stays
//    exact between corrections.
// anchor() fixes the mapping for offline rendering (no corrections at all).
// Audio thread only; no allocation.
#include <cstdint>
#include <limits>

namespace mn::audio {

class SimClock {
public:
    SimClock(int sampleRate, double latency, double maxLead, int bufferFrames);
    // Before place() for the events popped in one callback: the earliest of their times.
    // Late (it maps before blockStart, by less than the re-anchor tolerance): the mapping
    // moves forward so that it plays at blockStart; the jitter window starts over.
    void beginBatch(double earliestSimTime, std::int64_t blockStart);
    // Output sample for an event at simTime popped while rendering from blockStart;
    // idealSample: where push + latency falls on this block's clock (NaN: unknown).
    std::int64_t place(double simTime, std::int64_t blockStart,
                       double idealSample = std::numeric_limits<double>::quiet_NaN());
    // Once per block, after its events were placed: applies a due jitter correction.
    void endBlock(std::int64_t blockStart);
    // Fixes the mapping (offline rendering: offset 0 means sample = round(t sr)).
    void anchor(std::int64_t offset);
    bool anchored() const { return anchored_; }
    std::int64_t offset() const { return offset_; }
    std::uint64_t reanchors() const { return reanchors_; }
    std::uint64_t corrections() const { return corrections_; }
    std::uint64_t late() const { return late_; }         // events that mapped to a passed sample
    std::uint64_t lateShifts() const { return shifts_; } // batches that moved the mapping for them
    std::int64_t latencySamples() const { return latency_; }

private:
    double sampleRate_;
    std::int64_t latency_, maxLead_, lateTolerance_, threshold_, window_;
    std::int64_t offset_ = 0;
    bool anchored_ = false, locked_ = false;
    std::uint64_t reanchors_ = 0, corrections_ = 0, late_ = 0, shifts_ = 0;
    std::int64_t batchOffset_ = 0;  // the offset before this batch's shift (late counting)
    bool shifted_ = false;
    std::int64_t windowStart_ = 0;
    double minError_ = 1e300;
};

}  // namespace mn::audio
