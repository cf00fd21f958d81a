#pragma once
// Sound of a run: bubble events -> the audio module's VoiceEvents -> an
// mn::audio::AudioStream (its SpscRing is the sim -> audio hand-off).
//   Offline (headless): a thread of the pipeline's own (named "audio" in the
//     trace) is the stream's consumer, as a device callback would be.
//     renderTo(simTime) hands it the frames of [previous end, simTime) and
//     waits for them, so the WAV gets exactly the samples of each simulated
//     frame (sample n is simulation time n / sampleRate, no latency), aligned
//     with the PNG frames. It renders them through one of two paths:
//       - the mixer (every output but "openal"): equal-power pan and
//         inverse-distance gain, then the soft limiter;
//       - OpenAL Soft's loopback device (output "openal"; "hrtf" picks HRTF or
//         OpenAL's own panning), as a listener hears it live, then the same
//         soft limiter as the mixer's bus (OpenAL Soft does not limit float
//         output; the limiter is transparent below its threshold).
//     It renders in calls of at most bufferFrames frames, like a callback,
//     except that a frame's last call is shorter: rendering past simTime would
//     play the next frame's events late. With bufferFrames a multiple of the
//     mixer's 256-frame block this gives the same samples as one call per frame.
//   Live (window): an SDL2 output pulls the stream from its callback thread
//     (or OpenAL, as audio.output says).
// Either thread records its zones into the Trace given (the engine's).
// Without the audio module the pipeline renders silence of the right length.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "output/BubbleEventCsv.h"

namespace mn {
class Trace;
}

namespace mn::app {

struct Scene;

class AudioPipeline {
public:
    enum class Mode { Offline, Live, None };
    // Throws ConfigError for bad audio settings; a missing live device is not
    // fatal (deviceError() says why, the run goes on silent). Offline through
    // OpenAL, an output that cannot be opened (no loopback, HRTF unavailable)
    // throws OutputError. trace (may be null): the audio thread's lane goes there.
    AudioPipeline(const Scene& scene, Mode mode, Trace* trace = nullptr);
    ~AudioPipeline();
    AudioPipeline(const AudioPipeline&) = delete;
    AudioPipeline& operator=(const AudioPipeline&) = delete;

    Mode mode() const { return mode_; }
    int sampleRate() const { return sampleRate_; }
    int channels() const { return 2; }
    const std::string& deviceError() const { return deviceError_; }
    // The path the sound takes: "offline (WAV): mixer, ..." / "offline (WAV): OpenAL Soft loopback (...)",
    // the live device, or "off".
    std::string description() const;

    // Simulation thread: voices for this frame's audible bubble events
    // (rows are marked audible when a voice was requested).
    void push(std::span<BubbleEventRow> rows);
    // When each voice of the last push() sounds: from its event time until its ring
    // has decayed 60 dB (ln 1000 / damping) or its one-shot table ends [s].
    struct VoiceSpan {
        double start = 0, end = 0;
    };
    const std::vector<VoiceSpan>& lastVoiceSpans() const { return spans_; }
    // Offline: the samples of [previous end, simTime) into out (interleaved stereo);
    // the audio thread renders them while this waits.
    void renderTo(double simTime, std::vector<float>& out);
    void setListener(const float position[3], const float forward[3], const float up[3]);
    void setMuted(bool muted);
    // Back to time 0 (window reset), the audio thread recording into trace (may be null).
    void reset(Trace* trace);
    // Stops the audio thread (live output or offline renderer) until the next reset():
    // before the trace it records into is destroyed.
    void stop();

    std::uint64_t voicesRequested() const { return requested_; }
    std::size_t activeVoices() const;
    std::uint64_t voicesStarted() const;
    // Output frames the limiter changed: the mixer's (MixerStats::limitedFrames), or offline
    // through OpenAL the one after it. 0 live through OpenAL (no limiter there).
    std::uint64_t limitedFrames() const;

    struct Impl;

private:
    Mode mode_;
    int sampleRate_ = 48000;
    std::uint64_t rendered_ = 0, requested_ = 0;
    std::string deviceError_;
    std::vector<VoiceSpan> spans_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace mn::app
