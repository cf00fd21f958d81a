#pragma once
// Where the mixed sound goes. Each output consumes the AudioStream's event
// ring (exactly one output per stream). Construction opens the device and
// throws AudioDeviceError with a clear reason when there is none; start()
// begins pulling, stop() halts it (idempotent; the destructor stops too).
#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>

#include "minnaert/audio/AudioConfig.h"
#include "minnaert/audio/Realtime.h"

namespace mn::audio {

class AudioStream;

class AudioDeviceError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class AudioOutput {
public:
    virtual ~AudioOutput() = default;
    virtual void start() = 0;
    virtual void stop() = 0;
    virtual std::string description() const = 0;
    // Offline outputs render up to simTime from the caller's thread; live ones ignore it.
    virtual void advanceTo(double /*simTime*/) {}
    // Flushes files; called at the end of a run.
    virtual void finish() { stop(); }
    // Live outputs: what the audio thread's priority policy (AudioConfig::threadPriority)
    // gave, once start() has returned. Offline outputs: not applied.
    const PriorityResult& priority() const { return priority_; }

protected:
    // start() of an output whose audio thread is someone else's (SDL, OpenAL): that thread
    // stores its id in `tid` on its first call (currentThreadId(), once); this waits for it
    // (at most timeout seconds) and applies the policy from the calling thread.
    void applyPriorityWhenSeen(const std::atomic<long>& tid, const AudioConfig& config, double timeout = 0.5);
    PriorityResult priority_;
};

// Builds config.output: "sdl" (SdlOutput), "openal" (OpenAlOutput, device or
// loopback), "wav" (WavFileOutput to config.wavPath), "none" (nullptr).
std::unique_ptr<AudioOutput> makeAudioOutput(AudioStream& stream);

}  // namespace mn::audio
