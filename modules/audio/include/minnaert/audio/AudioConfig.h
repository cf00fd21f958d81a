#pragma once
// Audio settings with defaults (miniaudio's config/init pattern), and the
// reader for the scene file's "audio" section. Every field maps onto one key.
#include <string>
#include <vector>

#include "minnaert/audio/Realtime.h"

namespace mn {
class ConfigReader;
}

namespace mn::audio {

// Paced: a device thread paced by the steady clock that discards the samples (live timing
// without a sound card: the loaded benchmark, headless tests; PacedOutput.h).
enum class OutputKind { None, Sdl, OpenAl, Wav, Paced };

// How a voice reads its wave table between samples (docs/AUDIO.md, docs/BENCHMARKS.md
// chart the error of each against its cost):
//  - None: the nearest table sample (zero-order hold; cheapest, noisiest);
//  - Linear: straight line between two samples (the default);
//  - Cubic: 4-point Catmull-Rom (third-order Hermite) through four samples.
enum class Interpolation { None, Linear, Cubic };

struct LimiterConfig {
    bool enabled = true;
    float threshold = 0.5f;  // [-] bus level above which the gain rides down
    float ceiling = 0.98f;   // [-] the soft clipper's asymptote; |output| < ceiling always
    float release = 0.25f;   // [s] gain recovery time constant
    float dcBlock = 5.0f;    // [Hz] corner of the DC blocker before the limiter (0: none)
};

struct PopFile {
    std::string path;              // WAV file (any rate, mono or first channel used)
    float naturalFrequency = 0;    // [Hz] the pitch the recording has (0: events play it at rate 1)
};

struct AudioConfig {
    OutputKind output = OutputKind::Sdl;
    int voices = 1024;              // voice pool size (active voices at once)
    int sampleRate = 48000;         // [Hz]
    // Chosen under load (docs/AUDIO.md "Under load"): a period of 10.7 ms rides out the
    // few-ms scheduling stalls of a busy machine, and a latency of at least one period
    // means no event is late while the device keeps its pace.
    int bufferFrames = 512;         // frames per callback (10.7 ms at 48 kHz; a multiple of the mixer's block)
    double latency = 0.012;         // [s] fixed delay from an event's due moment to its first sample
    double maxLead = 0.05;          // [s] events further ahead than latency + this re-anchor the clock
    float masterGain = 1.0f;        // [-]
    float attackTime = 0.001f;      // [s] raised-cosine attack
    float stealFadeTime = 0.002f;   // [s] fade of a stolen voice
    float cullLevel = 1e-5f;        // [-] voices quieter than this (at the listener) end or are not started
    float referenceDistance = 1.0f; // [m] distance with gain 1 (inverse-distance clamped)
    Interpolation interpolation = Interpolation::Linear;  // wave-table read between samples
    int eventCapacity = 16384;      // sim -> audio ring size
    int pendingCapacity = 8192;     // events waiting for their start sample
    bool hrtf = false;              // OpenAL: request HRTF
    bool openalLoopback = false;    // OpenAL: render through the loopback device into the SDL callback
    // Live outputs: the audio thread's priority (Realtime.h): SCHED_FIFO at realtimePriority
    // where the system allows it, else nice -10, else unchanged (the result says why).
    ThreadPriority threadPriority = ThreadPriority::Realtime;
    int realtimePriority = 70;      // SCHED_FIFO priority [1, 99]
    std::string wavPath = "out/audio.wav";  // output "wav": offline render target
    std::string recordPath;         // non-empty: record the live output to this WAV file
    std::vector<PopFile> popFiles;  // recorded pop waveforms, after the modelled ones in the WaveBank
    LimiterConfig limiter;

    // Throws std::invalid_argument naming the field when a value is out of range.
    void validate() const;
};

const char* outputName(OutputKind kind);
const char* interpolationName(Interpolation mode);
// The mode named "none", "linear" or "cubic" (interpolationName's inverse); false for any other name.
bool interpolationFromName(const std::string& name, Interpolation& mode);

// Reads the "audio" key of the scene root (absent: defaults); calls finish() on it.
AudioConfig readAudioConfig(ConfigReader& scene);

}  // namespace mn::audio
