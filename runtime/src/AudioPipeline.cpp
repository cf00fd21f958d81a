#include "minnaert/runtime/AudioPipeline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include <minnaert/engine/Config.h>

#include "minnaert/runtime/Scene.h"
#include "minnaert/runtime/OutputError.h"

#if MN_HAVE_AUDIO
#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>

#if defined(__linux__)
#include <pthread.h>
#endif

#include <minnaert/audio/AudioOutput.h>
#include <minnaert/audio/AudioStream.h>
#include <minnaert/audio/Limiter.h>
#include <minnaert/audio/LiveClock.h>
#include <minnaert/audio/OpenAlOutput.h>
#include <minnaert/audio/PacedOutput.h>
#include <minnaert/audio/Realtime.h>
#include <minnaert/audio/SdlOutput.h>
#include <minnaert/audio/VoiceModule.h>
#include <minnaert/audio/WaveBank.h>
#endif

namespace mn::runtime {

#if MN_HAVE_AUDIO
namespace {

// The offline audio thread: the stream's consumer, as a device callback is live, but
// paced by render(), which hands it a buffer and waits until it is filled. It renders
// in calls of at most `piece` frames.
class OfflineRenderer {
public:
    using Render = std::function<void(float* stereo, int frames)>;
    OfflineRenderer(Render render, int piece)
        : render_(std::move(render)), piece_(std::max(1, piece)), thread_([this] { run(); }) {}
    ~OfflineRenderer() {
        {
            std::lock_guard lock(mutex_);
            quit_ = true;
        }
        wake_.notify_all();
        thread_.join();
    }
    OfflineRenderer(const OfflineRenderer&) = delete;
    OfflineRenderer& operator=(const OfflineRenderer&) = delete;

    // Caller's thread: fills out[0, 2 frames) and returns (rethrows what the render threw).
    void render(float* out, int frames) {
        std::unique_lock lock(mutex_);
        out_ = out;
        frames_ = frames;
        busy_ = true;
        wake_.notify_all();
        wake_.wait(lock, [this] { return !busy_; });
        if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    }

private:
    void run() {
#if defined(__linux__)
        pthread_setname_np(pthread_self(), "audio");
#endif
        std::unique_lock lock(mutex_);
        for (;;) {
            wake_.wait(lock, [this] { return busy_ || quit_; });
            if (!busy_) return;  // quit (never while render() waits)
            float* out = out_;
            const int frames = frames_;
            lock.unlock();
            std::exception_ptr error;
            try {
                for (int done = 0; done < frames; done += piece_)
                    render_(out + 2 * std::size_t(done), std::min(piece_, frames - done));
            } catch (...) {
                error = std::current_exception();
            }
            lock.lock();
            error_ = error;
            busy_ = false;
            wake_.notify_all();
        }
    }

    Render render_;
    int piece_;
    std::mutex mutex_;
    std::condition_variable wake_;
    float* out_ = nullptr;
    int frames_ = 0;
    bool busy_ = false, quit_ = false;
    std::exception_ptr error_;
    std::thread thread_;  // last: starts once the members above exist
};

}  // namespace

struct AudioPipeline::Impl {
    audio::AudioConfig config;
    std::shared_ptr<const audio::WaveBank> bank;
    std::unique_ptr<audio::AudioStream> stream;
    std::unique_ptr<audio::AudioOutput> output;  // live: the device; offline: the OpenAL loopback (or none)
    std::unique_ptr<OfflineRenderer> offline;    // offline: the audio thread
    std::unique_ptr<audio::Limiter> limiter;     // offline OpenAL: the mixer's limiter on its output
    std::atomic<std::uint64_t> limited{0};       // its limitedFrames (written by the audio thread)
    audio::LiveClock live;  // live: when each frame's events are due (the voice module's)
    bool muted = false;

    audio::OpenAlOutput* openal() const { return dynamic_cast<audio::OpenAlOutput*>(output.get()); }
};
#else
struct AudioPipeline::Impl {};
#endif

std::string WorkerPolicy::text() const {
    const unsigned n = workers == 0 ? hardware : workers;
    std::string s = "workers " + std::to_string(n) + " of " + std::to_string(hardware) + " hardware threads";
    if (!liveSound) return s + " (no live sound)";
    s += "; live sound: audio thread " + audioThread;
    if (reserved) s += "; one core left to the audio thread";
    return s;
}

WorkerPolicy liveWorkerPolicy(const Scene& scene, bool liveSound) {
    WorkerPolicy w;
    w.hardware = std::max(1u, std::thread::hardware_concurrency());
    w.workers = unsigned(std::max(0, scene.run.threads));  // 0: all (makeJobSystem)
#if MN_HAVE_AUDIO
    const audio::AudioConfig& c = scene.modules.audio;
    w.liveSound = liveSound && c.output != audio::OutputKind::None;
    if (!w.liveSound) return w;
    const audio::PriorityResult p = audio::probeThreadPriority(c.threadPriority, c.realtimePriority);
    w.audioThread = p.text();
    if (w.workers == 0 && !p.realtime() && w.hardware > 1) {
        w.workers = w.hardware - 1;
        w.reserved = true;
    }
#else
    (void)liveSound;
#endif
    return w;
}

AudioPipeline::AudioPipeline(const Scene& scene, Mode mode, Trace* trace) : mode_(mode) {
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
#else
    (void)scene;
#endif
    reset(trace);
}

AudioPipeline::~AudioPipeline() { stop(); }

void AudioPipeline::stop() {
#if MN_HAVE_AUDIO
    if (!impl_) return;
    impl_->offline.reset();
    if (impl_->output) impl_->output->stop();
#endif
}

void AudioPipeline::reset(Trace* trace) {
    rendered_ = 0;
    voices_ = nullptr;  // it pushed into the stream replaced below
#if MN_HAVE_AUDIO
    Impl& a = *impl_;
    stop();
    a.output.reset();
    a.stream = std::make_unique<audio::AudioStream>(a.config, a.bank);
    a.stream->setTrace(trace);
    a.live = audio::LiveClock(a.config.maxLead);
    if (mode_ == Mode::Offline) {
        // Sample n is simulation time n / sampleRate exactly (no latency offline).
        a.stream->simClock().anchor(0);
        OfflineRenderer::Render render;
        if (a.config.output == audio::OutputKind::OpenAl) {
            // The WAV as OpenAL Soft renders it live (its panning, or HRTF), through the
            // loopback device; the stream's mixer stays unused.
            std::unique_ptr<audio::OpenAlOutput> al;
            try {
                al = std::make_unique<audio::OpenAlOutput>(*a.stream, true);
            } catch (const audio::AudioDeviceError& e) {
                throw OutputError(std::string("audio.output \"openal\" (headless WAV): ") + e.what());
            }
            al->simClock().anchor(0);
            // OpenAL Soft does not limit float output: the same soft limiter as the mixer's
            // bus keeps the 16-bit WAV from clipping (transparent below its threshold).
            a.limiter = std::make_unique<audio::Limiter>(a.config.limiter, a.config.sampleRate);
            a.limited.store(0, std::memory_order_relaxed);
            render = [&a, al = al.get()](float* out, int frames) {
                al->renderLoopback(out, frames);
                a.limiter->process(out, frames);
                a.limited.store(a.limiter->limitedFrames(), std::memory_order_relaxed);
            };
            a.output = std::move(al);
        } else {
            render = [stream = a.stream.get()](float* out, int frames) { stream->render(out, frames); };
        }
        a.offline = std::make_unique<OfflineRenderer>(std::move(render), a.config.bufferFrames);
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
#else
    (void)trace;
#endif
}

std::string AudioPipeline::description() const {
    switch (mode_) {
        case Mode::Offline:
#if MN_HAVE_AUDIO
            if (const audio::OpenAlOutput* al = impl_->openal()) return "offline (WAV): " + al->description();
            return "offline (WAV): mixer, equal-power pan";
#else
            return "offline (WAV): silence (no audio module)";
#endif
        case Mode::None: return "off";
        case Mode::Live:
#if MN_HAVE_AUDIO
            if (impl_->output) return impl_->output->description();
#endif
            return "no device: " + deviceError_;
    }
    return "?";
}

audio::AudioStream* AudioPipeline::stream() {
#if MN_HAVE_AUDIO
    if (mode_ != Mode::None) return impl_->stream.get();
#endif
    return nullptr;
}

void AudioPipeline::attach(audio::VoiceModule* voices) {
    voices_ = voices;
#if MN_HAVE_AUDIO
    if (!voices_) return;
    voices_->setLiveClock(mode_ == Mode::Live ? &impl_->live : nullptr);
    voices_->setMuted(impl_->muted);
#endif
}

std::vector<AudioPipeline::VoiceSpan> AudioPipeline::lastVoiceSpans() const {
    std::vector<VoiceSpan> out;
#if MN_HAVE_AUDIO
    if (voices_)
        for (const audio::VoiceModule::VoiceSpan& v : voices_->lastVoiceSpans()) out.push_back({v.start, v.end});
#endif
    return out;
}

std::uint64_t AudioPipeline::voicesRequested() const {
#if MN_HAVE_AUDIO
    if (voices_) return voices_->voicesRequested();
#endif
    return 0;
}

void AudioPipeline::renderTo(double simTime, std::vector<float>& out) {
    const std::uint64_t due = std::uint64_t(std::llround(simTime * sampleRate_));
    const std::size_t n = due > rendered_ ? std::size_t(due - rendered_) : 0;
    out.assign(n * 2, 0.0f);
    rendered_ += n;
#if MN_HAVE_AUDIO
    if (mode_ == Mode::Offline && n > 0 && impl_->offline) impl_->offline->render(out.data(), int(n));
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
    if (voices_) voices_->setMuted(muted);
#else
    (void)muted;
#endif
}

std::size_t AudioPipeline::activeVoices() const {
#if MN_HAVE_AUDIO
    if (const audio::OpenAlOutput* al = impl_->openal()) {
        const audio::OpenAlStats s = al->stats();  // a stolen source is started again at once
        return std::size_t(s.started - s.stolen - s.ended);
    }
    if (impl_->stream) return impl_->stream->stats().mixer.active;
#endif
    return 0;
}

std::uint64_t AudioPipeline::voicesStarted() const {
#if MN_HAVE_AUDIO
    if (const audio::OpenAlOutput* al = impl_->openal()) return al->stats().started;
    if (impl_->stream) return impl_->stream->stats().mixer.started;
#endif
    return 0;
}

AudioPipeline::LiveFigures AudioPipeline::liveFigures() const {
    LiveFigures f;
#if MN_HAVE_AUDIO
    const Impl& a = *impl_;
    if (mode_ != Mode::Live || !a.output || !a.stream) return f;
    f.live = true;
    f.device = a.output->description();
    f.priority = a.output->priority().text();
    f.bufferSeconds = a.config.bufferFrames / double(a.config.sampleRate);
    f.latencySeconds = a.config.latency;
    const audio::StreamStats s = a.stream->stats();
    f.callbacks = s.callbacks;
    f.lateCallbacks = s.underruns;
    f.overruns = s.overruns;
    f.eventsPushed = s.eventsPushed;
    f.eventsDropped = s.eventsDropped;
    f.voicesStarted = s.mixer.started;
    f.late = s.mixer.late;
    f.lateShifts = s.lateShifts;
    f.reanchors = s.reanchors;
    f.clockCorrections = s.clockCorrections;
    f.pendingFull = s.mixer.pendingFull;
    f.framesBehind = a.live.behind();
    f.framesAhead = a.live.ahead();
    const audio::LatencyHistogram& h = a.stream->latency();
    const audio::LatencyHistogram& p = a.stream->pushLatency();
    f.latencyCount = h.count();
    f.latencyP50 = h.quantile(0.5);
    f.latencyP99 = h.quantile(0.99);
    f.latencyMax = h.max();
    f.pushP50 = p.quantile(0.5);
    f.pushP99 = p.quantile(0.99);
    f.pushMax = p.max();
    f.callbackMean = s.callbackMeanSeconds;
    f.callbackMax = s.callbackMaxSeconds;
    if (const auto* paced = dynamic_cast<const audio::PacedOutput*>(a.output.get())) {
        const audio::PacedStats ps = paced->stats();
        f.paced = true;
        f.xruns = ps.xruns;
        f.wakeMax = ps.wakeMaxSeconds;
        f.wakeP99 = ps.wakeP99Seconds;
        f.wakeP999 = ps.wakeP999Seconds;
        f.wakesOver1ms = ps.wakesOver1ms;
    }
#endif
    return f;
}

std::uint64_t AudioPipeline::limitedFrames() const {
#if MN_HAVE_AUDIO
    if (impl_->openal() && mode_ == Mode::Offline) return impl_->limited.load(std::memory_order_relaxed);
    if (impl_->stream) return impl_->stream->stats().mixer.limitedFrames;
#endif
    return 0;
}

}  // namespace mn::runtime
