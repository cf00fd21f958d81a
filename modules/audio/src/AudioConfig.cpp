#include "minnaert/audio/AudioConfig.h"

#include <stdexcept>

#include "minnaert/engine/Config.h"

namespace mn::audio {

namespace {
void require(bool ok, const char* field, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("audio config: ") + field + " " + what);
}
}  // namespace

void AudioConfig::validate() const {
    require(voices >= 1 && voices <= 65536, "voices", "must be in [1, 65536]");
    require(sampleRate >= 8000 && sampleRate <= 192000, "sampleRate", "must be in [8000, 192000] Hz");
    require(bufferFrames >= 16 && bufferFrames <= 16384, "bufferFrames", "must be in [16, 16384]");
    require(latency >= 0 && latency <= 1.0, "latency", "must be in [0, 1] s");
    require(maxLead > 0 && maxLead <= 10.0, "maxLead", "must be in (0, 10] s");
    require(masterGain >= 0 && masterGain <= 100, "masterGain", "must be in [0, 100]");
    require(attackTime >= 0 && attackTime <= 0.05f, "attackTime", "must be in [0, 0.05] s");
    require(stealFadeTime > 0 && stealFadeTime <= 0.05f, "stealFadeTime", "must be in (0, 0.05] s");
    require(cullLevel >= 0 && cullLevel < 1, "cullLevel", "must be in [0, 1)");
    require(referenceDistance > 0, "referenceDistance", "must be > 0 m");
    require(eventCapacity >= 2, "eventCapacity", "must be >= 2");
    require(pendingCapacity >= 1, "pendingCapacity", "must be >= 1");
    require(limiter.threshold > 0 && limiter.threshold <= 1, "limiter.threshold", "must be in (0, 1]");
    require(limiter.ceiling > limiter.threshold && limiter.ceiling <= 1, "limiter.ceiling",
            "must be in (threshold, 1]");
    require(limiter.release > 0, "limiter.release", "must be > 0 s");
    require(realtimePriority >= 1 && realtimePriority <= 99, "realtimePriority", "must be in [1, 99]");
}

const char* outputName(OutputKind kind) {
    switch (kind) {
        case OutputKind::None: return "none";
        case OutputKind::Sdl: return "sdl";
        case OutputKind::OpenAl: return "openal";
        case OutputKind::Wav: return "wav";
        case OutputKind::Paced: return "paced";
    }
    return "?";
}

const char* interpolationName(Interpolation mode) {
    switch (mode) {
        case Interpolation::None: return "none";
        case Interpolation::Linear: return "linear";
        case Interpolation::Cubic: return "cubic";
    }
    return "?";
}

bool interpolationFromName(const std::string& name, Interpolation& mode) {
    for (Interpolation m : {Interpolation::None, Interpolation::Linear, Interpolation::Cubic})
        if (name == interpolationName(m)) {
            mode = m;
            return true;
        }
    return false;
}

AudioConfig readAudioConfig(ConfigReader& scene) {
    AudioConfig c;
    ConfigReader a = scene.object("audio");
    const std::string out = a.choice("output", "sdl", {"sdl", "openal", "wav", "paced", "none"});
    c.output = out == "none" ? OutputKind::None
             : out == "openal" ? OutputKind::OpenAl
             : out == "wav" ? OutputKind::Wav
             : out == "paced" ? OutputKind::Paced
                            : OutputKind::Sdl;
    c.voices = a.integer("voices", c.voices, {.min = 1, .max = 65536});
    c.sampleRate = a.integer("sampleRate", c.sampleRate, {.min = 8000, .max = 192000});
    c.bufferFrames = a.integer("bufferFrames", c.bufferFrames, {.min = 16, .max = 16384});
    c.latency = a.number("latency", c.latency, {.min = 0, .max = 1});
    c.maxLead = a.number("maxLead", c.maxLead, {.min = 0, .max = 10, .exclusiveMin = true});
    c.masterGain = float(a.number("masterGain", c.masterGain, {.min = 0, .max = 100}));
    c.attackTime = float(a.number("attackTime", c.attackTime, {.min = 0, .max = 0.05}));
    c.stealFadeTime = float(a.number("stealFadeTime", c.stealFadeTime, {.min = 0, .max = 0.05, .exclusiveMin = true}));
    c.cullLevel = float(a.number("cullLevel", c.cullLevel, {.min = 0, .max = 0.999}));
    c.referenceDistance = float(a.number("referenceDistance", c.referenceDistance, {.min = 0, .max = 1e6, .exclusiveMin = true}));
    interpolationFromName(a.choice("interpolation", "linear", {"none", "linear", "cubic"}), c.interpolation);
    c.eventCapacity = a.integer("eventCapacity", c.eventCapacity, {.min = 2, .max = 1 << 24});
    c.pendingCapacity = a.integer("pendingCapacity", c.pendingCapacity, {.min = 1, .max = 1 << 24});
    c.hrtf = a.boolean("hrtf", c.hrtf);
    c.openalLoopback = a.boolean("openalLoopback", c.openalLoopback);
    threadPriorityFromName(a.choice("threadPriority", "realtime", {"realtime", "raised", "normal"}),
                           c.threadPriority);
    c.realtimePriority = a.integer("realtimePriority", c.realtimePriority, {.min = 1, .max = 99});
    c.wavPath = a.string("wavPath", c.wavPath);
    c.recordPath = a.string("record", c.recordPath);
    // "pops": [{"file": "pop.wav", "frequency": 2000}] (frequency: the pitch the recording has, Hz; 0 = unknown)
    for (ConfigReader& p : a.objects("pops")) {
        PopFile f;
        f.path = p.string("file", "");
        if (f.path.empty()) p.fail("file", "is required (a WAV file path)");
        f.naturalFrequency = float(p.number("frequency", 0, {.min = 0, .max = 1e5}));
        p.finish();
        c.popFiles.push_back(f);
    }
    ConfigReader lim = a.object("limiter");
    c.limiter.enabled = lim.boolean("enabled", c.limiter.enabled);
    c.limiter.threshold = float(lim.number("threshold", c.limiter.threshold, {.min = 0, .max = 1, .exclusiveMin = true}));
    c.limiter.ceiling = float(lim.number("ceiling", c.limiter.ceiling, {.min = 0, .max = 1, .exclusiveMin = true}));
    c.limiter.release = float(lim.number("release", c.limiter.release, {.min = 0, .max = 100, .exclusiveMin = true}));
    c.limiter.dcBlock = float(lim.number("dcBlock", c.limiter.dcBlock, {.min = 0, .max = 100}));
    lim.finish();
    a.finish();
    try {
        c.validate();
    } catch (const std::invalid_argument& e) {
        a.fail("", e.what());
    }
    return c;
}

}  // namespace mn::audio
