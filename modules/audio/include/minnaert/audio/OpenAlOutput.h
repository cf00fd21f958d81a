#pragma once
// OpenAL Soft output: a source per voice, placed in 3D at the bubble's
// position, pitch through AL_PITCH (the tone is a looped one-cycle buffer),
// damping and attack through AL_GAIN updated every chunk, pitch glide through
// AL_PITCH updated every chunk; HRTF on request (ALC_SOFT_HRTF).
//
// Two modes:
//  - device: OpenAL's own output device (headless: ALSOFT_DRIVERS=null) with an
//    update thread every ~2.5 ms;
//  - loopback (ALC_SOFT_loopback): no OpenAL device; renderLoopback() pulls
//    mixed stereo float samples (a test, a file), or start() plays it live
//    through an SDL device whose callback calls renderLoopback(). It
//    renders in chunks of at most 64 frames (the gain and pitch updates) and
//    ends a chunk early where a pending event starts, so a voice starts on
//    its own sample (alcRenderSamplesSOFT takes any frame count).
//    Offline (the sandbox's headless WAV) the caller anchors simClock() at 0:
//    sample n is simulation time n / sampleRate, as in the mixer path.
// With a Trace on the stream, the consumer thread names its lane "audio" and
// records "audio.callback" per renderLoopback() call (device mode: "audio.update"
// per update).
// The AL calls lock inside OpenAL Soft, so this output is not bound by the
// mixer's real-time rules; the SDL/WAV mixer path is. Events come from the
// AudioStream's ring (popEvents); the stream's own mixer is then unused.
#include <cstdint>
#include <memory>
#include <string>

#include "minnaert/audio/AudioOutput.h"
#include "minnaert/audio/SimClock.h"

namespace mn::audio {

struct OpenAlStats {
    std::uint64_t started = 0, stolen = 0, culled = 0, ended = 0;
    int sources = 0;       // AL sources allocated (the pool)
    bool hrtf = false;     // HRTF actually in use
    std::string hrtfName;  // ALC_HRTF_SPECIFIER_SOFT when in use
};

class OpenAlOutput final : public AudioOutput {
public:
    OpenAlOutput(AudioStream& stream, bool loopback);
    ~OpenAlOutput() override;
    OpenAlOutput(const OpenAlOutput&) = delete;
    OpenAlOutput& operator=(const OpenAlOutput&) = delete;

    void start() override;  // device mode: the update thread; loopback: an SDL device pulling renderLoopback
    void stop() override;
    std::string description() const override;

    // Loopback mode: renders frames of interleaved stereo float (the consumer thread).
    void renderLoopback(float* stereo, int frames);
    OpenAlStats stats() const;
    // Sim time -> output sample of this output (it has its own, on its 64-frame chunks).
    // Before start() / on the consumer thread only; offline: simClock().anchor(0).
    SimClock& simClock();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace mn::audio
