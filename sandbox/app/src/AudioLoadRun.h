#pragma once
// The loaded audio benchmark (bench_audio --loaded, and its short form in the
// tests): live sound fed by a real simulation that keeps every worker busy.
//
// A shipped scene steps on the main thread and its job system's workers, as
// fast as it can, for `seconds` of wall time; it starts again from its initial
// state whenever it reaches its duration. After each frame, the frame's bubble
// events go into a live AudioPipeline (the window app's path: LiveClock, the
// priority policy, the worker policy), whose device is the clock-paced one
// ("paced": a sound card's pacing, xruns counted) or SDL's ("sdl"; headless
// with SDL_AUDIODRIVER=dummy, whose SDL_Delay pacing runs faster than the
// sample rate, so its latencies are not a device's). The figures: underruns,
// xruns, late events, latency from each event's due moment to its first sample
// (p50/p99/max), the machine's load average over the run.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <minnaert/runtime/AudioPipeline.h>

namespace mn::app {

using runtime::AudioPipeline;

struct AudioLoadOptions {
    std::string scene = "scenes/dam_break.json";
    double seconds = 10;              // wall time of the loaded run
    std::optional<int> threads;       // workers (none: liveWorkerPolicy of the scene)
    std::string device = "paced";     // "paced" or "sdl"
    std::string priority;             // "realtime", "raised", "normal" ("": the scene's audio.threadPriority)
    std::optional<int> bufferFrames;  // audio.bufferFrames
    std::optional<double> latency;    // audio.latency [s]
    // Called about every `reportEvery` seconds of wall time with the figures so far.
    std::function<void(double wall, const AudioPipeline::LiveFigures&)> report;
    double reportEvery = 10;
};

struct AudioLoadResult {
    AudioPipeline::LiveFigures audio;
    std::string scene, policy;  // policy: WorkerPolicy::text()
    unsigned workers = 0, hardware = 0;
    double wall = 0, simulated = 0;  // [s] the loaded run; simulated time over all restarts
    std::uint64_t frames = 0, restarts = 0;
    double loadStart = 0, loadEnd = 0, loadMean = 0, loadMax = 0;  // 1-minute load average (/proc/loadavg)
    double lateFraction() const {
        return audio.eventsPushed ? double(audio.late) / double(audio.eventsPushed) : 0.0;
    }
};

// Throws ConfigError for a bad scene, OutputError when the device cannot be opened.
AudioLoadResult runAudioLoad(const AudioLoadOptions& options);

}  // namespace mn::app
