#pragma once
// Sound of a run: bubble events -> the audio module's VoiceEvents -> an
// mn::audio::AudioStream (its SpscRing is the sim -> audio hand-off).
//   Offline (headless): the main thread renders exactly the samples of each
//     simulated frame (sample n is simulation time n / sampleRate), which the
//     app writes to sound.wav as it goes, aligned with the PNG frames.
//   Live (window): an SDL2 output pulls the stream from its callback thread.
// Without the audio module the pipeline renders silence of the right length.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "output/BubbleEventCsv.h"

namespace mn::app {

struct Scene;

class AudioPipeline {
public:
    enum class Mode { Offline, Live, None };
    // Throws ConfigError for bad audio settings; a missing live device is not
    // fatal (deviceError() says why, the run goes on silent).
    AudioPipeline(const Scene& scene, Mode mode);
    ~AudioPipeline();
    AudioPipeline(const AudioPipeline&) = delete;
    AudioPipeline& operator=(const AudioPipeline&) = delete;

    Mode mode() const { return mode_; }
    int sampleRate() const { return sampleRate_; }
    int channels() const { return 2; }
    const std::string& deviceError() const { return deviceError_; }
    std::string description() const;

    // Simulation thread: voices for this frame's audible bubble events
    // (rows are marked audible when a voice was requested).
    void push(std::span<BubbleEventRow> rows);
    // Offline: the samples of [previous end, simTime) into out (interleaved stereo).
    void renderTo(double simTime, std::vector<float>& out);
    void setListener(const float position[3], const float forward[3], const float up[3]);
    void setMuted(bool muted);
    // Back to time 0 (window reset).
    void reset();

    std::uint64_t voicesRequested() const { return requested_; }
    std::size_t activeVoices() const;
    std::uint64_t voicesStarted() const;
    // Output frames the mixer's limiter changed (MixerStats::limitedFrames; 0 without the mixer).
    std::uint64_t limitedFrames() const;

    struct Impl;

private:
    Mode mode_;
    int sampleRate_ = 48000;
    std::uint64_t rendered_ = 0, requested_ = 0;
    std::string deviceError_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace mn::app
