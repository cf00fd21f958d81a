// Real-time rules of the callback: no allocation, no lock (counted), measured time.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <new>
#include <random>
#include <thread>

#include <dlfcn.h>
#include <pthread.h>

#include "AudioTestUtil.h"
#include "minnaert/audio/AudioStream.h"
#include "minnaert/audio/PacedOutput.h"
#include "minnaert/audio/Realtime.h"
#include "minnaert/audio/SdlOutput.h"
#include "minnaert/audio/WavRecorder.h"
#include "minnaert/engine/Trace.h"

using namespace mn;
using namespace mn::audio;
using namespace mn::audio::test;

// Sanitizers bring their own allocator and interceptors: the counting tests run
// in normal builds only.
#if !defined(__SANITIZE_THREAD__) && !defined(__SANITIZE_ADDRESS__)

// Counting replacements of the global allocation functions (this executable only).
namespace {
std::atomic<std::uint64_t> gCallbackAllocations{0};
std::atomic<std::uint64_t> gCallbackLocks{0};
std::atomic<std::uint64_t> gAllAllocations{0};
}  // namespace

void* operator new(std::size_t n) {
    gAllAllocations.fetch_add(1, std::memory_order_relaxed);
    if (mn::audio::inRealtimeCallback()) gCallbackAllocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t a) {
    gAllAllocations.fetch_add(1, std::memory_order_relaxed);
    if (mn::audio::inRealtimeCallback()) gCallbackAllocations.fetch_add(1, std::memory_order_relaxed);
    const std::size_t al = std::max(std::size_t(a), sizeof(void*));
    if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

// Interposed mutex lock: counts locks taken inside the callback (std::mutex and
// SDL/OpenAL mutexes all end up here).
extern "C" int pthread_mutex_lock(pthread_mutex_t* m) {
    using Fn = int (*)(pthread_mutex_t*);
    static Fn real = reinterpret_cast<Fn>(dlsym(RTLD_NEXT, "pthread_mutex_lock"));
    if (mn::audio::inRealtimeCallback()) gCallbackLocks.fetch_add(1, std::memory_order_relaxed);
    return real(m);
}
#define MN_COUNTS_LOCKS 1

TEST_CASE("audio.realtime: the counters themselves see allocations and locks inside a RealtimeScope") {
    const auto before = gCallbackAllocations.load();
    {
        RealtimeScope scope;
        volatile std::size_t n = 3;
        std::vector<int> v(n);
        CHECK(v.size() == 3);
    }
    CHECK(gCallbackAllocations.load() == before + 1);
#ifdef MN_COUNTS_LOCKS
    const auto locks = gCallbackLocks.load();
    {
        RealtimeScope scope;
        pthread_mutex_t m = PTHREAD_MUTEX_INITIALIZER;
        pthread_mutex_lock(&m);
        pthread_mutex_unlock(&m);
    }
    CHECK(gCallbackLocks.load() == locks + 1);
#endif
    CHECK_FALSE(inRealtimeCallback());
}

namespace {
Trace::Config smallTrace() {
    Trace::Config t;
    t.maxThreads = 4;
    t.eventsPerThread = 1 << 12;
    return t;
}

// Pushes 30 tones 5 ms apart into a running output's stream, then waits (up to 3 s) until
// its callback has run `callbacks` times.
void feedTones(AudioStream& stream, std::uint64_t callbacks) {
    for (int i = 0; i < 30; ++i) {
        stream.push(tone(0.005 * i, 300.0f + 30 * i, 50.0f, 0.3f));
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    for (int i = 0; i < 300 && stream.stats().callbacks < callbacks; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
}
}  // namespace

TEST_CASE("audio.realtime: render never allocates or locks, with events, steals, listener moves, recording and a trace") {
    AudioConfig c = testConfig();
    c.voices = 48;
    AudioStream stream(c, WaveBank::makeDefault(c));
    WavRecorder rec("out/test_audio/realtime_rec.wav", c.sampleRate, 2, 4.0);
    stream.setRecorder(&rec);
    Trace trace(smallTrace());  // the callback claims, names and fills its lane inside the counted scope
    stream.setTrace(&trace);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0, 1);
    std::vector<float> out(2 * std::size_t(c.bufferFrames));
    const auto allocBefore = gCallbackAllocations.load();
    const auto locksBefore = gCallbackLocks.load();
    double simT = 0;
    for (int b = 0; b < 600; ++b) {
        for (int k = 0; k < 8; ++k) {
            VoiceEvent e = tone(simT, 100 + 8000 * u(rng), 10 + 500 * u(rng), u(rng), {u(rng) - 0.5f, 0, -1});
            e.waveform = std::uint8_t(b % 7 == 0 ? 1 + (k % 2) : 0);
            stream.push(e);
        }
        Listener l;
        l.position = {0.1f * std::sin(0.05f * float(b)), 0, 0};
        stream.setListener(l);
        stream.render(out.data(), c.bufferFrames);
        simT += c.bufferFrames / double(c.sampleRate);
    }
    rec.stop();
    stream.setRecorder(nullptr);
    const StreamStats s = stream.stats();
    CHECK(s.mixer.started > 1000);
    CHECK(s.mixer.stolen > 100);
    CHECK(gCallbackAllocations.load() == allocBefore);
    CHECK(gCallbackLocks.load() == locksBefore);
    CHECK(s.callbacks == 600);
    CHECK(s.callbackMeanSeconds > 0);
    CHECK(s.callbackMaxSeconds >= s.callbackMeanSeconds);
#if MN_TRACE_ENABLED
    CHECK(trace.recordedEvents() == 3 * 600);  // audio.callback, audio.events, audio.mix
#endif
}

TEST_CASE("audio.realtime: the SDL callback (dummy driver) never allocates or locks inside render, traced") {
    setenv("SDL_AUDIODRIVER", "dummy", 1);
    AudioConfig c = testConfig();
    AudioStream stream(c, std::make_shared<WaveBank>());
    Trace trace(smallTrace());
    stream.setTrace(&trace);
    SdlOutput out(stream);
    const auto allocBefore = gCallbackAllocations.load();
    const auto locksBefore = gCallbackLocks.load();
    out.start();
    feedTones(stream, 20);
    out.stop();
    CHECK(stream.stats().callbacks >= 20);
    CHECK(gCallbackAllocations.load() == allocBefore);
    CHECK(gCallbackLocks.load() == locksBefore);
#if MN_TRACE_ENABLED
    CHECK(trace.recordedEvents() >= 3 * 20);
#endif
}

TEST_CASE("audio.realtime: the paced device's thread never allocates or locks inside render, at its priority") {
    AudioConfig c = testConfig();
    AudioStream stream(c, WaveBank::makeDefault(c));
    PacedOutput out(stream);
    const auto allocBefore = gCallbackAllocations.load();
    const auto locksBefore = gCallbackLocks.load();
    out.start();
    feedTones(stream, 40);
    out.stop();
    CHECK(stream.stats().callbacks >= 40);
    CHECK(stream.stats().mixer.started == 30);
    CHECK(gCallbackAllocations.load() == allocBefore);
    CHECK(gCallbackLocks.load() == locksBefore);
}

#endif  // not sanitized
