// AudioStream: sim-time scheduling, latency bound, the ring between threads.
#include <doctest/doctest.h>

#include <atomic>
#include <map>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "AudioTestUtil.h"
#include "minnaert/audio/AudioStream.h"
#include "minnaert/engine/Trace.h"

using namespace mn;
using namespace mn::audio;
using namespace mn::audio::test;

namespace {
std::atomic<std::int64_t> gFakeNs{1'000'000'000};
std::int64_t fakeClock() noexcept { return gFakeNs.load(); }
}  // namespace

TEST_CASE("audio.stream: push-to-first-sample latency stays within latency + one buffer (virtual clock)") {
    AudioConfig c = testConfig();
    c.latency = 0.010;
    c.bufferFrames = 256;
    AudioStream stream(c, std::make_shared<WaveBank>());
    stream.setClock(&fakeClock);
    const double period = c.bufferFrames / double(c.sampleRate);
    std::vector<float> out(2 * std::size_t(c.bufferFrames));
    // A simulation at real-time pace: a step every 1/240 s pushes an event stamped with its
    // sim time; the device asks for a buffer every period. Interleave both in virtual time.
    const double step = 1.0 / 240.0;
    double simT = 0.0007, deviceT = 0.0;
    const std::int64_t base = gFakeNs.load();
    int pushed = 0;
    while (deviceT < 3.0) {
        if (simT < deviceT) {
            gFakeNs = base + std::int64_t(simT * 1e9);
            stream.push(tone(simT, 500.0f + float(pushed % 50) * 10, 200.0f, 0.1f));
            ++pushed;
            simT += step;
        } else {
            gFakeNs = base + std::int64_t(deviceT * 1e9);
            stream.render(out.data(), c.bufferFrames);
            deviceT += period;
        }
    }
    const LatencyHistogram& h = stream.latency();
    CHECK(h.count() > 600);
    CHECK(h.count() == stream.stats().mixer.started);
    CAPTURE(h.quantile(0.5));
    CAPTURE(h.quantile(0.99));
    CHECK(h.quantile(0.0) >= c.latency - LatencyHistogram::kBinSeconds);
    CHECK(h.max() <= c.latency + period + 1e-4);
    CHECK(stream.stats().mixer.late == 0);
    CHECK(stream.stats().reanchors == 0);
    // The first event waited 4.6 ms for its callback; the mapping was anchored on where it
    // was due (push + latency), not on that callback, so every event plays exactly
    // `latency` after its push and no correction was needed.
    CHECK(stream.stats().clockCorrections == 0);
    CHECK(h.quantile(0.99) < c.latency + 2 * LatencyHistogram::kBinSeconds);
    CHECK(h.quantile(0.5) < c.latency + 2 * LatencyHistogram::kBinSeconds);
}

TEST_CASE("audio.stream: events keep their simulation-time spacing sample-exactly") {
    AudioConfig c = testConfig();
    AudioStream stream(c, std::make_shared<WaveBank>());
    stream.setClock(&fakeClock);  // pushed and rendered at the same moment
    // Two events 12.3456 ms apart in simulation time, pushed together.
    stream.push(tone(1.0, 1000.0f, 0.0f, 0.2f));
    stream.push(tone(1.0123456, 1000.0f, 0.0f, 0.2f));
    std::vector<float> out(2 * 4096);
    stream.render(out.data(), 4096);
    const auto starts = stream.mixer().startsInLastRender();
    REQUIRE(starts.size() == 2);
    CHECK(starts[1].sample - starts[0].sample == std::llround(0.0123456 * c.sampleRate));
    CHECK(starts[0].sample == std::llround(c.latency * c.sampleRate));
}

TEST_CASE("audio.stream: a simulation restart (time jumps back) re-anchors instead of going silent") {
    AudioConfig c = testConfig();
    AudioStream stream(c, std::make_shared<WaveBank>());
    std::vector<float> out(2 * 256);
    stream.push(tone(5.0, 1000.0f, 50.0f, 0.2f));
    stream.render(out.data(), 256);
    stream.push(tone(0.0, 1000.0f, 50.0f, 0.2f));  // restart
    for (int b = 0; b < 4; ++b) stream.render(out.data(), 256);
    CHECK(stream.stats().reanchors == 1);
    CHECK(stream.stats().mixer.started == 2);
}

TEST_CASE("audio.stream: the ring carries every event from a simulation thread to the audio thread") {
    AudioConfig c = testConfig();
    c.eventCapacity = 256;
    c.voices = 32;
    AudioStream stream(c, std::make_shared<WaveBank>());
    constexpr int kEvents = 20000;
    std::atomic<bool> done{false};
    std::thread sim([&] {
        for (int i = 0; i < kEvents;) {
            VoiceEvent e = tone(0.0, 200.0f + float(i % 100), 500.0f, 0.05f);
            e.bubbleId = std::uint32_t(i);
            if (stream.push(e)) ++i;
            else std::this_thread::yield();  // the simulation would drop; the test retries
        }
        done = true;
    });
    std::vector<float> out(2 * 128);
    std::uint64_t accounted = 0;
    for (int guard = 0; guard < 2'000'000; ++guard) {
        stream.render(out.data(), 128);
        const MixerStats& m = stream.mixer().stats();
        accounted = m.started + m.culled;
        if (done && accounted == std::uint64_t(kEvents) && stream.mixer().pending() == 0) break;
    }
    sim.join();
    CHECK(accounted == std::uint64_t(kEvents));
    CHECK(stream.mixer().stats().pendingFull == 0);
    const StreamStats s = stream.stats();
    CHECK(s.eventsPushed == std::uint64_t(kEvents));
}

TEST_CASE("audio.ring: SpscRing<VoiceEvent> loses nothing and keeps order across threads") {
    SpscRing<VoiceEvent> ring(64);
    constexpr std::uint32_t kEvents = 200000;
    std::thread producer([&] {
        for (std::uint32_t i = 0; i < kEvents;) {
            VoiceEvent batch[7];
            std::uint32_t n = 0;
            for (; n < 7 && i + n < kEvents; ++n) {
                batch[n].bubbleId = i + n;
                batch[n].time = double(i + n);
            }
            std::size_t put = 0;
            while (put < n) {
                put += ring.push(std::span<const VoiceEvent>(batch + put, n - put));
                if (put < n) std::this_thread::yield();
            }
            i += n;
        }
    });
    std::uint32_t expected = 0;
    bool inOrder = true;
    VoiceEvent buf[13];
    while (expected < kEvents) {
        const std::size_t n = ring.pop(std::span<VoiceEvent>(buf, 13));
        for (std::size_t i = 0; i < n; ++i) {
            inOrder = inOrder && buf[i].bubbleId == expected && buf[i].time == double(expected);
            ++expected;
        }
        if (n == 0) std::this_thread::yield();
    }
    producer.join();
    CHECK(inOrder);
    CHECK(expected == kEvents);
    CHECK(ring.empty());
}

TEST_CASE("audio.stream: a loud bus engages the limiter and the stats count it, a quiet one does not") {
    AudioConfig c = testConfig();
    auto count = [&](float amplitude) {
        AudioStream stream(c, std::make_shared<WaveBank>());
        stream.simClock().anchor(0);
        for (int i = 0; i < 8; ++i) stream.push(tone(0.0, 300.0f + 110.0f * float(i), 5.0f, amplitude, {0, 0, -1}));
        std::vector<float> out(2 * std::size_t(c.bufferFrames));
        for (int b = 0; b < 40; ++b) stream.render(out.data(), c.bufferFrames);
        const StreamStats st = stream.stats();
        CHECK(st.mixer.limitedFrames == stream.mixer().limiter().limitedFrames());
        return st.mixer.limitedFrames;
    };
    CHECK(count(0.02f) == 0);               // peak below 0.12: transparent
    const std::uint64_t loud = count(0.5f);  // peak near 2.8: the gain rides
    CHECK(loud > 5000);
    CHECK(loud <= 40u * std::uint64_t(c.bufferFrames));
}

TEST_CASE("audio.stream: rendered on its own thread with a trace, the lane is named audio and holds the callback zones") {
    AudioConfig c = testConfig();
    AudioStream stream(c, std::make_shared<WaveBank>());
    Trace::Config tc;
    tc.maxThreads = 4;
    tc.eventsPerThread = 1024;
    Trace trace(tc);
    stream.setTrace(&trace);
    { MN_TRACE_ZONE(&trace, "main"); }  // another lane first: the audio lane is not lane 0
    stream.push(tone(0.0, 500.0f, 10.0f, 0.2f));
    std::thread audio([&] {
        std::vector<float> out(2 * std::size_t(c.bufferFrames));
        for (int b = 0; b < 10; ++b) stream.render(out.data(), c.bufferFrames);
    });
    audio.join();
    std::ostringstream json;
    trace.writeChromeJson(json);
    const auto j = nlohmann::json::parse(json.str());
    std::map<int, std::string> lanes;
    std::map<std::string, std::vector<std::pair<double, double>>> zones;  // name -> (ts, end) on the audio lane
    int audioTid = -1;
    for (const auto& e : j["traceEvents"])
        if (e["ph"] == "M" && e["name"] == "thread_name") lanes[e["tid"].get<int>()] = e["args"]["name"];
    for (const auto& [tid, name] : lanes)
        if (name == "audio") audioTid = tid;
    REQUIRE(audioTid == 1);
    CHECK(lanes[0] == "main");  // the thread that made the trace
#if MN_TRACE_ENABLED
    for (const auto& e : j["traceEvents"])
        if (e["ph"] == "X" && e["tid"].get<int>() == audioTid) {
            const double ts = e["ts"], dur = e["dur"];
            zones[e["name"].get<std::string>()].emplace_back(ts, ts + dur);
        }
    REQUIRE(zones["audio.callback"].size() == 10);
    REQUIRE(zones["audio.events"].size() == 10);
    REQUIRE(zones["audio.mix"].size() == 10);
    for (int i = 0; i < 10; ++i) {  // the phases nest inside their callback (to the microsecond printed)
        const auto cb = zones["audio.callback"][std::size_t(i)];
        for (const char* phase : {"audio.events", "audio.mix"}) {
            const auto z = zones[phase][std::size_t(i)];
            CHECK(z.first >= cb.first - 0.002);
            CHECK(z.second <= cb.second + 0.002);
        }
    }
#endif
}
