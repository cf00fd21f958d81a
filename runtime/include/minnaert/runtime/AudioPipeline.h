#pragma once
// Sound of a run: the stream, its consumer and its output. The engine's frame
// system audio.voices (mn::audio::VoiceModule, attached with attach()) maps the
// bubbles module's typed events to VoiceEvents into the mn::audio::AudioStream,
// whose SpscRing is the one sim -> audio thread hand-off.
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
//     (or OpenAL, or the clock-paced device, as audio.output says). Each
//     frame's events are due from the moment audio.voices hands them over, at their
//     spacing in simulation time (audio::LiveClock), so a simulation slower or
//     faster than real time neither makes them late nor piles them up; the
//     stream plays each `latency` after it is due. The audio thread gets the
//     priority policy (audio.threadPriority: SCHED_FIFO where allowed), and
//     the run's worker count leaves it a core where that is refused
//     (liveWorkerPolicy).
// Either thread records its zones into the Trace given (the engine's).
// Without the audio module the pipeline renders silence of the right length.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace mn {
class Trace;
}
namespace mn::audio {
class AudioStream;
class VoiceModule;
}

namespace mn::runtime {

struct Scene;

// How many workers a run's job system gets, and why (docs/AUDIO.md "Under load"):
// the scene's `threads` (0: every hardware thread), except that with live sound
// and `threads` 0, when the audio thread cannot have real-time priority here
// (probed), one hardware thread is left to it. With SCHED_FIFO the audio thread
// preempts the workers, and every core works.
struct WorkerPolicy {
    unsigned workers = 0;   // for makeJobSystem (0: every hardware thread)
    unsigned hardware = 1;  // hardware threads
    bool liveSound = false;
    bool reserved = false;  // one hardware thread left to the audio thread
    std::string audioThread;  // the priority the audio thread gets (live sound), as PriorityResult::text
    std::string text() const;  // one line for --check and the run's start
};
WorkerPolicy liveWorkerPolicy(const Scene& scene, bool liveSound);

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

    // The stream the engine's audio.voices system pushes into (null with Mode::None or
    // without the audio module). A new one after each reset().
    audio::AudioStream* stream();
    // The engine's voice module for this stream (null: none): it gets the live clock
    // and the mute state. Call after each reset(), once the engine is built.
    void attach(audio::VoiceModule* voices);
    // When each voice of the last frame sounds: from its event time until its ring
    // has decayed 60 dB (ln 1000 / damping) or its one-shot table ends [s].
    struct VoiceSpan {
        double start = 0, end = 0;
    };
    std::vector<VoiceSpan> lastVoiceSpans() const;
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

    std::uint64_t voicesRequested() const;
    std::size_t activeVoices() const;
    std::uint64_t voicesStarted() const;
    // Output frames the limiter changed: the mixer's (MixerStats::limitedFrames), or offline
    // through OpenAL the one after it. 0 live through OpenAL (no limiter there).
    std::uint64_t limitedFrames() const;

    // Live: how the audio path is holding up (the loaded benchmark, the window's panel).
    struct LiveFigures {
        bool live = false;              // a live output is running
        std::string device, priority;   // description(); the audio thread's priority (PriorityResult::text)
        double bufferSeconds = 0, latencySeconds = 0;
        bool paced = false;             // the clock-paced device: xruns are known
        std::uint64_t callbacks = 0, overruns = 0;
        std::uint64_t xruns = 0;          // paced device: a buffer not ready when the device needed it (a dropout)
        std::uint64_t lateCallbacks = 0;  // a callback started more than 1.5 periods after the previous one
                                          // (StreamStats::underruns: a warning, a dropout only without queued buffers)
        // Dropouts: the paced device's xruns; for another device (not observable) the late callbacks.
        std::uint64_t underruns() const { return paced ? xruns : lateCallbacks; }
        std::uint64_t eventsPushed = 0, eventsDropped = 0, voicesStarted = 0, late = 0, lateShifts = 0;
        std::uint64_t reanchors = 0, clockCorrections = 0, pendingFull = 0;
        std::uint64_t framesBehind = 0, framesAhead = 0;  // LiveClock: frames that started at hand-over / held back
        std::uint64_t latencyCount = 0;
        double latencyP50 = 0, latencyP99 = 0, latencyMax = 0;  // [s] due -> first sample handed to the device
        double pushP50 = 0, pushP99 = 0, pushMax = 0;           // [s] push -> first sample
        double callbackMean = 0, callbackMax = 0;               // [s]
        double wakeMax = 0, wakeP99 = 0, wakeP999 = 0;          // [s] paced device: wake-up after its time
        std::uint64_t wakesOver1ms = 0;
    };
    LiveFigures liveFigures() const;

    struct Impl;

private:
    Mode mode_;
    int sampleRate_ = 48000;
    std::uint64_t rendered_ = 0;
    std::string deviceError_;
    audio::VoiceModule* voices_ = nullptr;
    std::unique_ptr<Impl> impl_;
};

}  // namespace mn::runtime
