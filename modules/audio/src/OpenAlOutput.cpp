#include "minnaert/audio/OpenAlOutput.h"
#include "minnaert/audio/Realtime.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numbers>
#include <limits>
#include <thread>
#include <vector>

#include <SDL.h>

#include <AL/al.h>
#include <AL/alc.h>
#include <AL/alext.h>

#include "minnaert/audio/AudioStream.h"
#include "minnaert/audio/SimClock.h"
#include "minnaert/audio/WaveBank.h"
#include "minnaert/engine/Trace.h"

namespace mn::audio {

namespace {
constexpr int kToneCycle = 256;      // samples per cycle of the AL tone buffer
constexpr int kToneRate = 192000;    // its sample rate: natural pitch 750 Hz, so AL_PITCH stays in [0.13, 32]
constexpr int kChunk = 64;           // loopback frames between updates (at most)

struct AlVoice {
    ALuint source = 0;
    bool playing = false;
    std::int64_t start = 0;  // output sample of its start
    float basePitch = 1, damping = 0, glide = 0, amplitude = 0;
    bool looped = true;
    std::uint32_t bubble = 0;
    std::int64_t release = -1;  // output sample its release fade began (-1: none)
};

struct PendingStart {
    std::int64_t start;
    VoiceEvent event;
};
}  // namespace

struct OpenAlOutput::Impl {
    AudioStream& stream;
    bool loopback;
    ALCdevice* device = nullptr;
    ALCcontext* context = nullptr;
    LPALCRENDERSAMPLESSOFT renderSamples = nullptr;
    std::vector<ALuint> buffers;        // one per wave table
    std::vector<float> naturalPitch;    // natural frequency of each buffer [Hz]
    std::vector<AlVoice> voices;
    std::vector<PendingStart> pending;
    std::vector<VoiceEvent> scratch;
    SimClock clock;
    std::int64_t now = 0;               // output samples rendered (loopback) / elapsed (device)
    std::int64_t startNs = 0;
    std::atomic<bool> running{false};
    std::atomic<long> tid{0};  // the consumer thread (update thread or SDL callback), for its priority
    std::thread thread;
    SDL_AudioDeviceID sdlDevice = 0;  // loopback played live through SDL
    OpenAlOutput* owner = nullptr;
    OpenAlStats st;  // sources, hrtf: set before any thread starts
    // Counters written by the update thread, read by stats() from any thread.
    std::atomic<std::uint64_t> started{0}, stolen{0}, culled{0}, ended{0};
    Listener listener{};
    int attackFrames = 0, fadeFrames = 1;

    Impl(AudioStream& s, bool lb)
        : stream(s),
          loopback(lb),
          clock(s.config().sampleRate, s.config().latency, s.config().maxLead, kChunk) {}

    void fail(const std::string& what) {
        release();
        throw AudioDeviceError("OpenAL: " + what);
    }

    void release() {
        if (context) {
            alcMakeContextCurrent(context);
            for (AlVoice& v : voices) alDeleteSources(1, &v.source);
            if (!buffers.empty()) alDeleteBuffers(ALsizei(buffers.size()), buffers.data());
            alcMakeContextCurrent(nullptr);
            alcDestroyContext(context);
        }
        if (device) alcCloseDevice(device);
        context = nullptr;
        device = nullptr;
        voices.clear();
        buffers.clear();
    }

    void open() {
        const AudioConfig& c = stream.config();
        std::vector<ALCint> attrs;
        if (loopback) {
            auto openLoopback = reinterpret_cast<LPALCLOOPBACKOPENDEVICESOFT>(
                alcGetProcAddress(nullptr, "alcLoopbackOpenDeviceSOFT"));
            renderSamples = reinterpret_cast<LPALCRENDERSAMPLESSOFT>(alcGetProcAddress(nullptr, "alcRenderSamplesSOFT"));
            auto supported = reinterpret_cast<LPALCISRENDERFORMATSUPPORTEDSOFT>(
                alcGetProcAddress(nullptr, "alcIsRenderFormatSupportedSOFT"));
            if (!alcIsExtensionPresent(nullptr, "ALC_SOFT_loopback") || !openLoopback || !renderSamples || !supported)
                fail("the ALC_SOFT_loopback extension is not available");
            device = openLoopback(nullptr);
            if (!device) fail("cannot open the loopback device");
            if (!supported(device, c.sampleRate, ALC_STEREO_SOFT, ALC_FLOAT_SOFT))
                fail("loopback cannot render stereo float at " + std::to_string(c.sampleRate) + " Hz");
            attrs = {ALC_FORMAT_CHANNELS_SOFT, ALC_STEREO_SOFT, ALC_FORMAT_TYPE_SOFT, ALC_FLOAT_SOFT,
                     ALC_FREQUENCY, c.sampleRate};
        } else {
            device = alcOpenDevice(nullptr);
            if (!device)
                fail("cannot open the default output device (headless: set ALSOFT_DRIVERS=null, or use the "
                     "loopback mode / audio.output \"wav\")");
            attrs = {ALC_FREQUENCY, c.sampleRate};
        }
        const ALCint sources = std::min(c.voices, 4096);
        attrs.insert(attrs.end(), {ALC_MONO_SOURCES, sources, ALC_STEREO_SOURCES, 0});
        if (alcIsExtensionPresent(device, "ALC_SOFT_HRTF"))
            attrs.insert(attrs.end(), {ALC_HRTF_SOFT, c.hrtf ? ALC_TRUE : ALC_FALSE});
        attrs.push_back(0);
        context = alcCreateContext(device, attrs.data());
        if (!context || !alcMakeContextCurrent(context)) fail("cannot create a context");
        if (alcIsExtensionPresent(device, "ALC_SOFT_HRTF")) {
            ALCint h = 0;
            alcGetIntegerv(device, ALC_HRTF_SOFT, 1, &h);
            st.hrtf = h == ALC_TRUE;
            if (st.hrtf) {
                const ALCchar* name = alcGetString(device, ALC_HRTF_SPECIFIER_SOFT);
                st.hrtfName = name ? name : "";
            }
        }
        if (c.hrtf && !st.hrtf) fail("HRTF was requested but OpenAL Soft could not enable it (needs stereo output and an HRTF data set)");
        alDistanceModel(AL_INVERSE_DISTANCE_CLAMPED);
        alListenerf(AL_GAIN, c.masterGain);  // as the mixer scales its bus

        // Buffers: the tone as a looped cycle, pops as one-shots (16-bit).
        const WaveBank& bank = *stream.bank();
        buffers.resize(bank.size());
        alGenBuffers(ALsizei(buffers.size()), buffers.data());
        for (std::size_t w = 0; w < bank.size(); ++w) {
            const WaveTable& t = bank[w];
            std::vector<ALshort> pcm;
            int freq;
            if (t.looped()) {
                pcm.resize(kToneCycle);
                for (int i = 0; i < kToneCycle; ++i)
                    pcm[std::size_t(i)] = ALshort(std::lround(32767.0 * std::sin(2.0 * std::numbers::pi * i / kToneCycle)));
                freq = kToneRate;
                naturalPitch.push_back(float(double(freq) / kToneCycle));
            } else {
                pcm.resize(t.length());
                const float scale = t.peak() > 0 ? 32767.0f / t.peak() : 0.0f;
                for (std::uint32_t i = 0; i < t.length(); ++i) pcm[i] = ALshort(std::lround(t.data()[i] * scale));
                freq = int(std::lround(t.sampleRate()));
                naturalPitch.push_back(float(t.naturalFrequency()));
            }
            alBufferData(buffers[w], AL_FORMAT_MONO16, pcm.data(), ALsizei(pcm.size() * sizeof(ALshort)), freq);
        }
        if (alGetError() != AL_NO_ERROR) fail("cannot upload the wave tables");
        for (int i = 0; i < sources; ++i) {
            AlVoice v;
            alGenSources(1, &v.source);
            if (alGetError() != AL_NO_ERROR) break;
            alSourcef(v.source, AL_REFERENCE_DISTANCE, c.referenceDistance);
            alSourcef(v.source, AL_ROLLOFF_FACTOR, 1.0f);
            voices.push_back(v);
        }
        if (voices.empty()) fail("cannot create any source");
        st.sources = int(voices.size());
        pending.reserve(std::size_t(c.pendingCapacity));
        scratch.resize(1024);
        attackFrames = std::max(1, int(std::lround(double(c.attackTime) * c.sampleRate)));
        fadeFrames = std::max(1, int(std::lround(double(c.stealFadeTime) * c.sampleRate)));
    }

    float envelope(const AlVoice& v, std::int64_t at) const {
        const double t = double(at - v.start) / stream.config().sampleRate;
        if (t < 0) return 0;
        double g = v.amplitude * std::exp(-double(v.damping) * t);
        const double a = double(at - v.start) / attackFrames;
        if (a < 1) g *= 0.5 - 0.5 * std::cos(std::numbers::pi * a);  // raised-cosine attack
        if (v.release >= 0) g *= std::max(0.0, 1.0 - double(at - v.release) / fadeFrames);  // released: linear fade
        return float(g);
    }

    // A release event: the voices of that bubble fade out from `at` (the gain is updated per chunk).
    void releaseVoices(std::uint32_t bubble, std::int64_t at) {
        for (AlVoice& v : voices)
            if (v.playing && v.bubble == bubble && v.release < 0) v.release = at;
    }

    void startVoice(const VoiceEvent& e, std::int64_t at) {
        if (e.flags & kVoiceRelease) {
            releaseVoices(e.bubbleId, at);
            return;
        }
        const AudioConfig& c = stream.config();
        const WaveBank& bank = *stream.bank();
        if (e.waveform >= bank.size() || !(e.amplitude > 0)) {
            culled.fetch_add(1, std::memory_order_relaxed);
            return;
        }
        const bool looped = bank[e.waveform].looped();
        if (looped && (!(e.frequency > 0) || e.frequency >= 0.5f * float(c.sampleRate))) {
            culled.fetch_add(1, std::memory_order_relaxed);
            return;
        }
        AlVoice* slot = nullptr;
        for (AlVoice& v : voices)
            if (!v.playing) { slot = &v; break; }
        if (!slot) {  // steal the quietest (OpenAL Soft fades a stopped source's gain itself)
            float quietest = 3.4e38f;
            for (AlVoice& v : voices) {
                const float g = envelope(v, at);
                if (g < quietest) { quietest = g; slot = &v; }
            }
            alSourceStop(slot->source);
            stolen.fetch_add(1, std::memory_order_relaxed);
        }
        AlVoice& v = *slot;
        v.playing = true;
        v.start = at;
        v.release = -1;
        v.bubble = e.bubbleId;
        v.looped = looped;
        v.damping = e.damping;
        v.glide = looped ? e.glide : 0.0f;
        v.amplitude = e.amplitude;
        const float natural = naturalPitch[e.waveform];
        v.basePitch = looped ? e.frequency / natural : ((e.frequency > 0 && natural > 0) ? e.frequency / natural : 1.0f);
        alSourcei(v.source, AL_BUFFER, ALint(buffers[e.waveform]));
        alSourcei(v.source, AL_LOOPING, looped ? AL_TRUE : AL_FALSE);
        alSource3f(v.source, AL_POSITION, e.position.x, e.position.y, e.position.z);
        alSourcef(v.source, AL_PITCH, v.basePitch);
        alSourcef(v.source, AL_GAIN, envelope(v, at));
        alSourcePlay(v.source);
        started.fetch_add(1, std::memory_order_relaxed);
    }

    // The listener, and events from the stream's ring placed on the output's samples.
    void poll() {
        if (stream.popListener(listener)) {
            const Listener& l = listener;
            alListener3f(AL_POSITION, l.position.x, l.position.y, l.position.z);
            const ALfloat ori[6] = {l.forward.x, l.forward.y, l.forward.z, l.up.x, l.up.y, l.up.z};
            alListenerfv(AL_ORIENTATION, ori);
        }
        for (;;) {
            const std::size_t room = std::min(scratch.size(), pending.capacity() - pending.size());
            const std::size_t n = stream.popEvents(std::span<VoiceEvent>(scratch.data(), room));
            double earliest = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < n; ++i) earliest = std::min(earliest, scratch[i].time);
            if (n > 0) clock.beginBatch(earliest, now);  // late ones at once, keeping their spacing
            for (std::size_t i = 0; i < n; ++i) pending.push_back({clock.place(scratch[i].time, now), scratch[i]});
            if (n < scratch.size() || room == 0) break;
        }
    }

    // Frames to render from `now` before the next pending start (at most `frames`).
    int untilNextStart(int frames) const {
        for (const PendingStart& p : pending)
            if (p.start > now && p.start < now + frames) frames = int(p.start - now);
        return frames;
    }

    // Starts due voices and updates envelopes for the chunk [now, now + frames).
    void update(int frames) {
        const AudioConfig& c = stream.config();
        const std::int64_t end = now + frames;
        for (std::size_t i = 0; i < pending.size();) {
            if (pending[i].start < end) {
                startVoice(pending[i].event, std::max(pending[i].start, now));
                pending[i] = pending.back();
                pending.pop_back();
            } else {
                ++i;
            }
        }
        for (AlVoice& v : voices) {
            if (!v.playing) continue;
            ALint state = AL_PLAYING;
            alGetSourcei(v.source, AL_SOURCE_STATE, &state);
            const float g = envelope(v, now + frames / 2);
            const bool faded = v.release >= 0 && now >= v.release + fadeFrames;
            if ((!v.looped && state == AL_STOPPED) || faded || (g < c.cullLevel && now > v.start + attackFrames)) {
                alSourceStop(v.source);
                v.playing = false;
                ended.fetch_add(1, std::memory_order_relaxed);
                continue;
            }
            alSourcef(v.source, AL_GAIN, g);
            if (v.glide != 0) {
                const double t = double(now + frames / 2 - v.start) / c.sampleRate;
                alSourcef(v.source, AL_PITCH, float(v.basePitch * (1.0 + v.glide * v.damping * std::max(0.0, t))));
            }
        }
    }
};

OpenAlOutput::OpenAlOutput(AudioStream& stream, bool loopback) : impl_(std::make_unique<Impl>(stream, loopback)) {
    impl_->open();
}

OpenAlOutput::~OpenAlOutput() {
    stop();
    if (impl_->sdlDevice) {
        SDL_CloseAudioDevice(impl_->sdlDevice);
        SDL_QuitSubSystem(SDL_INIT_AUDIO);
    }
    impl_->release();
}

void OpenAlOutput::start() {
    if (impl_->loopback) {
        // Live loopback: an SDL device pulls renderLoopback from its callback.
        if (impl_->sdlDevice) {
            SDL_PauseAudioDevice(impl_->sdlDevice, 0);
            return;
        }
        if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0)
            throw AudioDeviceError(std::string("OpenAL loopback via SDL: cannot initialise SDL audio (") +
                                   SDL_GetError() + "); headless runs need SDL_AUDIODRIVER=dummy or disk");
        const AudioConfig& c = impl_->stream.config();
        SDL_AudioSpec want{}, have{};
        want.freq = c.sampleRate;
        want.format = AUDIO_F32SYS;
        want.channels = 2;
        want.samples = std::uint16_t(c.bufferFrames);
        want.userdata = this;
        want.callback = [](void* user, std::uint8_t* s, int bytes) {
            auto* self = static_cast<OpenAlOutput*>(user);
            if (self->impl_->tid.load(std::memory_order_relaxed) == 0)
                self->impl_->tid.store(currentThreadId(), std::memory_order_release);
            self->renderLoopback(reinterpret_cast<float*>(s), bytes / int(2 * sizeof(float)));
        };
        impl_->sdlDevice = SDL_OpenAudioDevice(nullptr, 0, &want, &have, 0);
        if (!impl_->sdlDevice) {
            const std::string why = SDL_GetError();
            SDL_QuitSubSystem(SDL_INIT_AUDIO);
            throw AudioDeviceError("OpenAL loopback via SDL: cannot open an output device (" + why + ")");
        }
        SDL_PauseAudioDevice(impl_->sdlDevice, 0);
        applyPriorityWhenSeen(impl_->tid, impl_->stream.config());
        return;
    }
    if (impl_->running.exchange(true)) return;
    impl_->startNs = AudioStream::steadyNow();
    impl_->thread = std::thread([this] {
        Impl& m = *impl_;
        const double sr = m.stream.config().sampleRate;
        m.tid.store(currentThreadId(), std::memory_order_release);
        alcMakeContextCurrent(m.context);
        while (m.running.load(std::memory_order_acquire)) {
            Trace* trace = m.stream.trace() && m.stream.trace()->enabled() ? m.stream.trace() : nullptr;
            if (trace) trace->setThreadNameStatic(kAudioTraceLane);
            {
                MN_TRACE_ZONE(trace, "audio.update");
                const auto elapsed = double(AudioStream::steadyNow() - m.startNs) * 1e-9;
                const std::int64_t target = std::llround(elapsed * sr);
                m.poll();
                m.update(int(std::max<std::int64_t>(0, target - m.now)));
                m.now = target;
            }
            std::this_thread::sleep_for(std::chrono::microseconds(2500));
        }
    });
    applyPriorityWhenSeen(impl_->tid, impl_->stream.config());
}

void OpenAlOutput::stop() {
    if (impl_->running.exchange(false) && impl_->thread.joinable()) impl_->thread.join();
    if (impl_->sdlDevice) SDL_PauseAudioDevice(impl_->sdlDevice, 1);
}

void OpenAlOutput::renderLoopback(float* stereo, int frames) {
    Impl& m = *impl_;
    if (!m.loopback) throw std::logic_error("OpenAlOutput::renderLoopback: not a loopback output");
    Trace* trace = m.stream.trace() && m.stream.trace()->enabled() ? m.stream.trace() : nullptr;
    if (trace) trace->setThreadNameStatic(kAudioTraceLane);
    MN_TRACE_ZONE(trace, "audio.callback");
    alcMakeContextCurrent(m.context);
    for (int done = 0; done < frames;) {
        m.poll();
        // A chunk ends before a pending voice's start sample; the next chunk begins on it,
        // and update() plays the voice before alcRenderSamplesSOFT renders that chunk.
        const int n = m.untilNextStart(std::min(kChunk, frames - done));
        m.update(n);
        m.renderSamples(m.device, stereo + 2 * done, n);
        m.now += n;
        done += n;
    }
}

SimClock& OpenAlOutput::simClock() { return impl_->clock; }

OpenAlStats OpenAlOutput::stats() const {
    OpenAlStats s = impl_->st;
    s.started = impl_->started.load(std::memory_order_relaxed);
    s.stolen = impl_->stolen.load(std::memory_order_relaxed);
    s.culled = impl_->culled.load(std::memory_order_relaxed);
    s.ended = impl_->ended.load(std::memory_order_relaxed);
    return s;
}

std::string OpenAlOutput::description() const {
    const char* name = alcGetString(impl_->device, ALC_DEVICE_SPECIFIER);
    return std::string("OpenAL Soft ") + (impl_->loopback ? "loopback" : "device") + " (" + (name ? name : "?") +
           ", " + std::to_string(impl_->st.sources) + " sources, HRTF " +
           (impl_->st.hrtf ? "on: " + impl_->st.hrtfName : std::string("off")) +
           (priority_.applied ? ", audio thread " + priority_.text() : std::string()) + ")";
}

}  // namespace mn::audio
