// Live sound under load: late events, the live clock for frame-at-a-time producers,
// the audio thread's priority, the clock-paced device.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <thread>
#include <vector>

#if defined(__linux__)
#include <sched.h>
#endif

#include "AudioTestUtil.h"
#include "minnaert/audio/AudioStream.h"
#include "minnaert/audio/LiveClock.h"
#include "minnaert/audio/PacedOutput.h"
#include "minnaert/audio/Realtime.h"

using namespace mn;
using namespace mn::audio;
using namespace mn::audio::test;

namespace {
std::atomic<std::int64_t> gNs{5'000'000'000};
std::int64_t virtualClock() noexcept { return gNs.load(); }
constexpr std::int64_t kMs = 1'000'000;
}  // namespace

TEST_CASE("audio.stream: events popped late play at once and keep their spacing, not piled on one sample") {
    AudioConfig c = testConfig();
    c.latency = 0.010;
    c.bufferFrames = 256;
    AudioStream stream(c, std::make_shared<WaveBank>());
    stream.setClock(&virtualClock);  // the pushes and the renders at one moment: the ideal samples are exact
    std::vector<float> out(2 * std::size_t(c.bufferFrames));
    // Anchor: an event at t = 1 s plays at sample 480 (latency).
    stream.push(tone(1.0, 800.0f, 50.0f, 0.1f));
    stream.render(out.data(), c.bufferFrames);
    stream.render(out.data(), c.bufferFrames);
    REQUIRE(stream.mixer().startsInLastRender().size() == 1);
    CHECK(stream.mixer().startsInLastRender()[0].sample == 480);
    for (int b = 2; b < 20; ++b) stream.render(out.data(), c.bufferFrames);
    // Three events the producer hands over 6.7 ms after the first one's sample went out
    // (t = 1.090 s maps to 480 + 4320 = 4800 < block start 5120), 2 ms and 5 ms apart.
    const std::int64_t blockStart = stream.mixer().position();
    REQUIRE(blockStart == 20 * 256);
    stream.push(tone(1.090, 800.0f, 50.0f, 0.1f));
    stream.push(tone(1.092, 900.0f, 50.0f, 0.1f));
    stream.push(tone(1.095, 1000.0f, 50.0f, 0.1f));
    stream.render(out.data(), c.bufferFrames);
    const auto starts = stream.mixer().startsInLastRender();
    REQUIRE(starts.size() == 3);
    CHECK(starts[0].sample == blockStart);              // the earliest at once
    CHECK(starts[1].sample - starts[0].sample == 96);   // 2 ms
    CHECK(starts[2].sample - starts[0].sample == 240);  // 5 ms
    const std::int64_t first = starts[0].sample;
    const StreamStats s = stream.stats();
    CHECK(s.mixer.late == 3);
    CHECK(s.lateShifts == 1);
    CHECK(s.reanchors == 0);
    // Later events keep the moved mapping (their spacing to the late ones stays exact).
    stream.push(tone(1.100, 800.0f, 50.0f, 0.1f));
    stream.render(out.data(), c.bufferFrames);
    REQUIRE(stream.mixer().startsInLastRender().size() == 1);
    CHECK(stream.mixer().startsInLastRender()[0].sample - first == 480);
    CHECK(stream.stats().mixer.late == 3);
}

TEST_CASE("audio.stream: latency is measured from an event's due moment, and it plays latency after it") {
    AudioConfig c = testConfig();
    c.latency = 0.010;
    AudioStream stream(c, std::make_shared<WaveBank>());
    stream.setClock(&virtualClock);
    const double period = c.bufferFrames / double(c.sampleRate);
    std::vector<float> out(2 * std::size_t(c.bufferFrames));
    // A producer pushes an event every 25 ms that it means to happen 20 ms after the push
    // (dueTimeNs), on a time base that is the clock itself; the device pulls every period.
    const std::int64_t base = gNs.load();
    double pushT = 0.0013, deviceT = 0;
    while (deviceT < 3.0) {
        if (pushT < deviceT) {
            gNs = base + std::llround(pushT * 1e9);
            VoiceEvent e = tone(0, 700.0f, 100.0f, 0.1f);
            e.dueTimeNs = gNs.load() + 20 * kMs;
            e.time = double(e.dueTimeNs) * 1e-9;
            stream.push(e);
            pushT += 0.025;
        } else {
            gNs = base + std::llround(deviceT * 1e9);
            stream.render(out.data(), c.bufferFrames);
            deviceT += period;
        }
    }
    const StreamStats s = stream.stats();
    CHECK(s.mixer.started > 100);
    CHECK(s.mixer.late == 0);
    CHECK(s.reanchors == 0);
    // After the first correction, every voice starts exactly `latency` after it is due.
    CHECK(stream.latency().quantile(0.5) == doctest::Approx(c.latency).epsilon(0.01));
    CHECK(stream.latency().quantile(0.9) == doctest::Approx(c.latency).epsilon(0.01));
    CHECK(stream.pushLatency().quantile(0.5) == doctest::Approx(c.latency + 0.020).epsilon(0.01));
}

TEST_CASE(
    "audio.live clock: a slow producer's frames start when handed over, their events keep their spacing") {
    LiveClock live(0.05);
    const double frame = 1.0 / 30;
    std::int64_t now = 100'000 * kMs;
    for (int k = 0; k < 10; ++k) {
        // Each frame of 33 ms simulated takes 400 ms to compute; its events span the frame.
        const double t0 = k * frame;
        live.beginFrame(t0 + 0.004, now);
        CHECK(live.dueNs(t0 + 0.004) == now);
        CHECK(live.dueNs(t0 + 0.030) - live.dueNs(t0 + 0.004) == 26 * kMs);
        now += 400 * kMs;
    }
    CHECK(live.behind() == 9);  // every frame after the first was behind
    CHECK(live.ahead() == 0);
}

TEST_CASE("audio.live clock: a fast producer's frames follow each other, at most maxLead ahead") {
    LiveClock live(0.05);
    const double frame = 1.0 / 30;
    const std::int64_t start = 100'000 * kMs;
    std::int64_t now = start;
    for (int k = 0; k < 10; ++k) {
        // 33 ms simulated every 10 ms of wall time: the frames play back to back until the
        // lead reaches 50 ms, then each frame is held to 50 ms ahead.
        live.beginFrame(k * frame, now);
        const std::int64_t due = live.dueNs(k * frame);
        CHECK(due >= now);
        CHECK(due <= now + 50 * kMs);
        if (k <= 2) CHECK(due == start + std::llround(k * frame * 1e9));
        now += 10 * kMs;
    }
    CHECK(live.ahead() > 0);
    CHECK(live.behind() == 0);
}

TEST_CASE("audio.live clock: after one late frame a real-time producer gets its latency back") {
    LiveClock live(0.05, 0.5);
    const double frame = 1.0 / 60;
    const std::int64_t start = 100'000 * kMs;
    std::int64_t lead = 0;
    for (int k = 0; k < 180; ++k) {
        const std::int64_t jitter = k == 30 ? 20 * kMs : 0;  // one frame handed over 20 ms late
        const std::int64_t at = start + std::llround(k * frame * 1e9) + jitter;
        live.beginFrame(k * frame, at);
        lead = live.dueNs(k * frame) - at;
        if (k > 30 && k < 60) CHECK(std::llabs(lead - 20 * kMs) <= 2);  // the delay stays...
    }
    CHECK(lead < 1 * kMs);  // ...until a window of 0.5 s has seen it: then it is taken out
    CHECK(live.corrections() >= 1);
}

TEST_CASE("audio.live clock: a simulation restart (time back to 0) is due at once") {
    LiveClock live;
    std::int64_t now = 100'000 * kMs;
    live.beginFrame(2.5, now);
    now += 300 * kMs;
    live.beginFrame(0.01, now);
    CHECK(live.dueNs(0.01) == now);
    CHECK(live.dueNs(0.02) == now + 10 * kMs);
}

TEST_CASE("audio.priority: names, and the policy applied to a thread says what it got") {
    ThreadPriority p{};
    CHECK(threadPriorityFromName("realtime", p));
    CHECK(p == ThreadPriority::Realtime);
    CHECK(threadPriorityFromName("raised", p));
    CHECK(p == ThreadPriority::Raised);
    CHECK_FALSE(threadPriorityFromName("max", p));
    CHECK(std::string(threadPriorityName(ThreadPriority::Normal)) == "normal");

    const PriorityResult normal = probeThreadPriority(ThreadPriority::Normal, 70);
    CHECK(normal.granted == ThreadPriority::Normal);
    CHECK(normal.refused.empty());
#if defined(__linux__)
    int policy = -1;
    PriorityResult rt;
    std::thread t([&] {
        rt = applyThreadPriority(0, ThreadPriority::Realtime, 70);
        policy = sched_getscheduler(0) & ~SCHED_RESET_ON_FORK;
    });
    t.join();
    CHECK(rt.applied);
    MESSAGE("audio thread priority here: " << rt.text());
    if (rt.realtime()) {
        CHECK(policy == SCHED_FIFO);
        CHECK(rt.fifoPriority == 70);
        CHECK(rt.text() == "SCHED_FIFO 70");
    } else {
        // Refused: it says so and why, and the thread is not real-time.
        CHECK(policy != SCHED_FIFO);
        CHECK(rt.refused.find("SCHED_FIFO") != std::string::npos);
        CHECK(rt.text().find("refused") != std::string::npos);
    }
    // The calling thread is not touched by a probe.
    CHECK((sched_getscheduler(0) & ~SCHED_RESET_ON_FORK) == SCHED_OTHER);
#endif
}

TEST_CASE("audio.paced device: renders on the clock's pace, applies the priority, plays every event") {
    AudioConfig c = testConfig();
    AudioStream stream(c, std::make_shared<WaveBank>());
    PacedOutput out(stream);
    out.start();
    CHECK(out.priority().applied);
    CHECK(out.description().find("paced device") != std::string::npos);
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 20; ++i) {
        stream.push(tone(0.01 * i, 600.0f + 20.0f * float(i), 100.0f, 0.1f));
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    out.stop();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const PacedStats ps = out.stats();
    const double period = c.bufferFrames / double(c.sampleRate);
    CHECK(ps.periodSeconds == doctest::Approx(period));
    // The clock's pace: one buffer per period (an xrun restarts the schedule a little later).
    CHECK(double(ps.buffers) <= wall / period + 2);
    CHECK(double(ps.buffers) >= 0.8 * wall / period);
    CHECK(stream.stats().mixer.started == 20);
    CHECK(stream.latency().count() == 20);
    CHECK(ps.xruns <= 1);  // a shared test machine; the loaded benchmark is the real check
}
