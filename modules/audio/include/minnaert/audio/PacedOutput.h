#pragma once
// A live output without a sound card: a device thread paced by the steady clock,
// as a sound card's period interrupt paces its driver (audio.output "paced").
// Live timing where there is no device: the loaded benchmark, headless tests.
//
// Buffer k (bufferFrames frames, period P) is asked for at T0 + k P and starts
// playing at T0 + (k + 1) P: one period is queued (double buffering), so a
// sample reaches the "speaker" one period after the callback hands it over.
// A render that ends after its buffer was due to play is an xrun: the device
// plays silence meanwhile and its schedule starts again from that moment (as
// ALSA restarts after an xrun), counted in stats().xruns. The samples are discarded.
// The thread applies the priority policy to itself before its first buffer
// (priority() once start() has returned), sleeps to absolute times
// (clock_nanosleep TIMER_ABSTIME), and calls AudioStream::render, which keeps
// the real-time rules.
// Not chosen as the model: SDL's dummy driver, which sleeps SDL_Delay(whole ms)
// after each callback and so runs faster than the sample rate (6 % at 512
// frames) and never misses a deadline it does not have.
#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

#include "minnaert/audio/AudioOutput.h"
#include "minnaert/audio/LatencyHistogram.h"

namespace mn::audio {

struct PacedStats {
    std::uint64_t buffers = 0;
    std::uint64_t xruns = 0;    // renders that ended after their buffer was due to play
    double wakeMaxSeconds = 0;  // the latest wake-up after its scheduled time
    double wakeMeanSeconds = 0;
    double wakeP99Seconds = 0, wakeP999Seconds = 0;
    std::uint64_t wakesOver1ms = 0;  // wake-ups more than 1 ms late
    double periodSeconds = 0;
};

class PacedOutput final : public AudioOutput {
public:
    explicit PacedOutput(AudioStream& stream);
    ~PacedOutput() override;
    PacedOutput(const PacedOutput&) = delete;
    PacedOutput& operator=(const PacedOutput&) = delete;
    void start() override;
    void stop() override;
    std::string description() const override;
    PacedStats stats() const;  // any thread

private:
    void run();
    AudioStream& stream_;
    int frames_;
    std::vector<float> buffer_;
    std::thread thread_;
    std::atomic<bool> running_{false}, ready_{false};
    std::atomic<std::uint64_t> buffers_{0}, xruns_{0}, wakesOver1ms_{0};
    std::atomic<double> wakeMax_{0}, wakeSum_{0};
    LatencyHistogram wake_;  // wake-up lateness per buffer
};

}  // namespace mn::audio
