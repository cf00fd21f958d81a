#pragma once
// When events are due, for a live producer that hands its events over a frame at
// a time and need not keep pace with the wall clock (a simulation slower or
// faster than real time, a game that steps in frames).
//
// A frame's events keep their spacing in simulation time: live(t) = t + offset.
// At each frame the offset is the previous one, moved just enough that the
// frame's earliest event is due no earlier than the hand-over (the producer is
// behind: the frame starts playing when it arrives, not in the past) and no more
// than maxLead after it (the producer is ahead: its lead stays bounded). Every
// `window` of wall time the smallest lead seen is taken out of the offset again,
// so a producer that catches up once does not keep the extra delay.
//
// The results go into VoiceEvent::time (seconds on the stream's clock) and
// VoiceEvent::dueTimeNs; the stream then plays each event `latency` after it is
// due (AudioStream). One thread (the producer); no allocation.
//
// Not chosen: stamping the events with simulation time (a simulation at 0.03 x
// real time makes every frame late or re-anchored, and a fast one piles frames
// up), or with the hand-over time alone (a frame's events, spread over 33 ms of
// simulation, would all start on one sample: a click at the frame rate).
#include <cstdint>

namespace mn::audio {

class LiveClock {
public:
    explicit LiveClock(double maxLead = 0.05, double window = 0.5);

    // A frame whose earliest event is at simulation time earliest [s], handed over at nowNs
    // (the stream's clock, AudioStream::now()).
    void beginFrame(double earliest, std::int64_t nowNs);
    // The due moment [ns, stream clock] of an event of the current frame.
    std::int64_t dueNs(double simTime) const;

    std::uint64_t frames() const { return frames_; }
    std::uint64_t behind() const { return behind_; }  // frames that started at their hand-over
    std::uint64_t ahead() const { return ahead_; }    // frames held back to maxLead
    std::uint64_t corrections() const { return corrections_; }
    void reset() { started_ = false; }

private:
    std::int64_t maxLead_, window_, threshold_;
    std::int64_t offset_ = 0;  // [ns]: due = round(t 1e9) + offset
    bool started_ = false;
    std::int64_t windowStart_ = 0, minLead_ = 0;
    std::uint64_t frames_ = 0, behind_ = 0, ahead_ = 0, corrections_ = 0;
};

}  // namespace mn::audio
