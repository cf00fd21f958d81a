#include "AudioPipeline.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <minnaert/engine/Config.h>

#include "Scene.h"

#if MN_HAVE_AUDIO
#include <minnaert/audio/AudioOutput.h>
#include <minnaert/audio/AudioStream.h>
#include <minnaert/audio/SdlOutput.h>
#include <minnaert/audio/WaveBank.h>
#endif

namespace mn::app {

#if MN_HAVE_AUDIO
struct AudioPipeline::Impl {
    audio::AudioConfig config;
    std::shared_ptr<const audio::WaveBank> bank;
    std::unique_ptr<audio::AudioStream> stream;
    std::unique_ptr<audio::AudioOutput> output;
    std::vector<audio::VoiceEvent> events;
    bool muted = false;
};
#else
struct AudioPipeline::Impl {};
#endif

AudioPipeline::AudioPipeline(const Scene& scene, Mode mode) : mode_(mode) {
    impl_ = std::make_unique<Impl>();
#if MN_HAVE_AUDIO
    Impl& a = *impl_;
    a.config = scene.modules.audio;
    if (a.config.output == audio::OutputKind::None) mode_ = Mode::None;
    sampleRate_ = a.config.sampleRate;
    try {
        a.config.validate();
        a.bank = audio::WaveBank::makeDefault(a.config);
    } catch (const std::invalid_argument& e) {
        throw ConfigError(scene.path + ": audio: " + e.what());
    } catch (const std::runtime_error& e) {
        throw ConfigError(scene.path + ": audio: " + e.what());
    }
    reset();
#else
    (void)scene;
#endif
}

AudioPipeline::~AudioPipeline() {
#if MN_HAVE_AUDIO
    if (impl_ && impl_->output) impl_->output->stop();
#endif
}

void AudioPipeline::reset() {
    rendered_ = 0;
    requested_ = 0;
#if MN_HAVE_AUDIO
    Impl& a = *impl_;
    if (a.output) a.output->stop();
    a.output.reset();
    a.stream = std::make_unique<audio::AudioStream>(a.config, a.bank);
    if (mode_ == Mode::Offline) {
        // Sample n is simulation time n / sampleRate exactly (no latency offline).
        a.stream->simClock().anchor(0);
    } else if (mode_ == Mode::Live) {
        try {
            if (a.config.output == audio::OutputKind::Sdl || a.config.output == audio::OutputKind::Wav)
                a.output = std::make_unique<audio::SdlOutput>(*a.stream);
            else
                a.output = audio::makeAudioOutput(*a.stream);
            if (a.output) a.output->start();
            deviceError_.clear();
        } catch (const std::exception& e) {
            deviceError_ = e.what();
            a.output.reset();
        }
    }
#endif
}

std::string AudioPipeline::description() const {
    switch (mode_) {
        case Mode::Offline: return "offline (WAV)";
        case Mode::None: return "off";
        case Mode::Live:
#if MN_HAVE_AUDIO
            if (impl_->output) return impl_->output->description();
#endif
            return "no device: " + deviceError_;
    }
    return "?";
}

void AudioPipeline::push(std::span<BubbleEventRow> rows) {
#if MN_HAVE_AUDIO
    if (mode_ == Mode::None) return;
    Impl& a = *impl_;
    a.events.clear();
    for (BubbleEventRow& r : rows) {
        if (!(r.frequency > 0) || !(r.amplitude > 0) || !r.audible) continue;
        audio::VoiceEvent v;
        v.time = r.time;
        v.frequency = float(r.frequency);
        v.damping = float(r.damping);
        v.glide = float(r.glide);
        v.amplitude = float(r.amplitude);
        v.position = {float(r.x), float(r.y), float(r.z)};
        v.bubbleId = std::uint32_t(r.bubble);
        v.waveform = audio::kToneWaveform;
        if (std::strcmp(r.kind, "popped") == 0 && a.bank->size() > 1) {
            // A burst: a one-shot pop table at its own pitch (the modelled pops
            // are of 3 and 5 mm bubbles: pick the nearer).
            v.waveform = (r.radius > 0.004 && a.bank->size() > 2) ? 2 : 1;
            v.frequency = 0;
            v.damping = 0;
            v.glide = 0;
        }
        a.events.push_back(v);
    }
    if (a.muted || a.events.empty()) return;
    requested_ += a.stream->push(std::span<const audio::VoiceEvent>(a.events));
#else
    (void)rows;
#endif
}

void AudioPipeline::renderTo(double simTime, std::vector<float>& out) {
    const std::uint64_t due = std::uint64_t(std::llround(simTime * sampleRate_));
    const std::size_t n = due > rendered_ ? std::size_t(due - rendered_) : 0;
    out.assign(n * 2, 0.0f);
    rendered_ += n;
#if MN_HAVE_AUDIO
    if (mode_ == Mode::Offline && n > 0) impl_->stream->render(out.data(), int(n));
#endif
}

void AudioPipeline::setListener(const float p[3], const float f[3], const float u[3]) {
#if MN_HAVE_AUDIO
    if (mode_ == Mode::None) return;
    audio::Listener l;
    l.position = {p[0], p[1], p[2]};
    l.forward = {f[0], f[1], f[2]};
    l.up = {u[0], u[1], u[2]};
    impl_->stream->setListener(l);
#else
    (void)p, (void)f, (void)u;
#endif
}

void AudioPipeline::setMuted(bool muted) {
#if MN_HAVE_AUDIO
    impl_->muted = muted;
#else
    (void)muted;
#endif
}

std::size_t AudioPipeline::activeVoices() const {
#if MN_HAVE_AUDIO
    if (impl_->stream) return impl_->stream->stats().mixer.active;
#endif
    return 0;
}

std::uint64_t AudioPipeline::voicesStarted() const {
#if MN_HAVE_AUDIO
    if (impl_->stream) return impl_->stream->stats().mixer.started;
#endif
    return 0;
}

std::uint64_t AudioPipeline::limitedFrames() const {
#if MN_HAVE_AUDIO
    if (impl_->stream) return impl_->stream->stats().mixer.limitedFrames;
#endif
    return 0;
}

}  // namespace mn::app
