// The headless WAV paths of AudioPipeline, driven as the app drives them (the
// voice module pushes a frame's bubble events, then renderTo the frame's end): the mixer (equal-power
// pan), OpenAL Soft's loopback without HRTF and with HRTF. Where a voice sits,
// when it starts, that the OpenAL path repeats itself, the limiter counter, and
// the audio thread's lane in the trace.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <thread>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <minnaert/engine/Trace.h>

#include <minnaert/runtime/AudioPipeline.h>
#include <minnaert/runtime/Scene.h>

#if MN_HAVE_AUDIO
#include <minnaert/audio/VoiceModule.h>
#include <minnaert/bubbles/BubbleEvent.h>

using namespace mn;
using namespace mn::runtime;

namespace {

// Headless OpenAL: the loopback device needs no backend, but keep OpenAL off real devices.
const int kAlDrivers = setenv("ALSOFT_DRIVERS", "null", 0);

struct Path {
    const char* name;
    audio::OutputKind output;
    bool hrtf;
};
// Output "sdl" (the default) renders the headless WAV through the mixer, "openal" through OpenAL.
const Path kPaths[] = {{"mixer", audio::OutputKind::Sdl, false},
                       {"openal", audio::OutputKind::OpenAl, false},
                       {"openal+hrtf", audio::OutputKind::OpenAl, true}};

Scene sceneFor(const Path& p) {
    (void)kAlDrivers;
    Scene s;
    s.path = "audio_pipeline_test";
    s.modules.audio.output = p.output;
    s.modules.audio.hrtf = p.hrtf;
    s.modules.audio.voices = 64;
    return s;
}

bubbles::BubbleEvent bubble(double time, float x, float y, float z, float amplitude = 0.3f) {
    bubbles::BubbleEvent e;
    e.time = time;
    e.kind = bubbles::BubbleEventKind::Created;
    e.bubbleId = 1;
    e.radius = 0.001f;
    e.position = {x, y, z};
    e.frequency = 3000;
    e.decayRate = 20;
    e.amplitude = amplitude;
    e.flags = bubbles::kAudible;
    return e;
}

// The app's loop at 60 frames/s: each frame pushes the events of [t0, t1), then renders to t1.
std::vector<float> run(AudioPipeline& a, std::vector<bubbles::BubbleEvent> events, double seconds) {
    const float p[3] = {0, 0, 0}, f[3] = {0, 0, -1}, u[3] = {0, 1, 0};
    a.setListener(p, f, u);
    audio::VoiceModule voices(*a.stream());  // what the engine's audio.voices system runs
    a.attach(&voices);
    std::vector<float> all, out;
    const int frames = int(std::lround(seconds * 60));
    for (int k = 1; k <= frames; ++k) {
        const double t0 = (k - 1) / 60.0, t1 = k / 60.0;
        std::vector<bubbles::BubbleEvent> now;
        for (const bubbles::BubbleEvent& e : events)
            if (e.time >= t0 && e.time < t1) now.push_back(e);
        voices.push(now);
        a.renderTo(t1, out);
        all.insert(all.end(), out.begin(), out.end());
    }
    a.attach(nullptr);
    return all;
}

double rms(const std::vector<float>& stereo, int ch) {
    double s = 0;
    for (std::size_t i = std::size_t(ch); i < stereo.size(); i += 2) s += double(stereo[i]) * stereo[i];
    return std::sqrt(s / double(stereo.size() / 2));
}

std::int64_t firstNonZero(const std::vector<float>& stereo) {
    for (std::size_t i = 0; i < stereo.size(); ++i)
        if (stereo[i] != 0.0f) return std::int64_t(i / 2);
    return -1;
}

}  // namespace

TEST_CASE("audio pipeline: a bubble 1 m to the left is at least 6 dB louder on the left, starting on its sample, on every headless path") {
    // Off the 64-frame OpenAL chunk grid and the 256-frame buffers; a sine voice starts
    // at phase 0, so its first non-zero sample is the one after its start.
    const double t = 0.1 + 37.0 / 48000.0;
    const std::int64_t start = 4837;
    for (const Path& p : kPaths) {
        CAPTURE(p.name);
        AudioPipeline a(sceneFor(p), AudioPipeline::Mode::Offline);
        CHECK(a.description().find(p.output == audio::OutputKind::OpenAl ? "OpenAL Soft loopback" : "mixer") !=
              std::string::npos);
        if (p.hrtf) CHECK(a.description().find("HRTF on") != std::string::npos);
        const std::vector<float> s = run(a, {bubble(t, -1, 0, 0)}, 0.5);
        REQUIRE(s.size() == 2u * 24000u);
        const double left = rms(s, 0), right = rms(s, 1);
        CAPTURE(left);
        CAPTURE(right);
        CHECK(20 * std::log10(left / std::max(right, 1e-30)) >= 6.0);
        const std::int64_t first = firstNonZero(s);
        CHECK(first >= start);
        CHECK(first <= start + 1);
        CHECK(a.voicesStarted() == 1);
        CHECK(a.limitedFrames() == 0);  // one quiet voice: the limiter stays out
    }
}

TEST_CASE("audio pipeline: a bubble that bursts stops ringing, another rings on, on every headless path") {
    // Two long rings (decay 2 /s); at 0.3 s bubble 7 bursts (a row that ends it, no voice of its own).
    auto ring = [](std::int64_t id, double freq) {
        bubbles::BubbleEvent r = bubble(0.1, 0, 0, -1);
        r.bubbleId = std::uint32_t(id);
        r.frequency = float(freq);
        r.decayRate = 2;
        return r;
    };
    // Popped at the surface and not audible itself: it only ends bubble 7's ring.
    bubbles::BubbleEvent burst;
    burst.time = 0.3;
    burst.kind = bubbles::BubbleEventKind::Popped;
    burst.flags = bubbles::kAtSurface;
    burst.bubbleId = 7;
    auto level = [](const std::vector<float>& s, double t0, double t1) {
        double e = 0;
        for (std::size_t i = std::size_t(t0 * 48000) * 2; i < std::size_t(t1 * 48000) * 2; ++i) e += double(s[i]) * s[i];
        return std::sqrt(e / ((t1 - t0) * 48000 * 2));
    };
    for (const Path& p : kPaths) {
        CAPTURE(p.name);
        AudioPipeline one(sceneFor(p), AudioPipeline::Mode::Offline);
        const std::vector<float> alone = run(one, {ring(7, 440)}, 0.5);
        AudioPipeline cut(sceneFor(p), AudioPipeline::Mode::Offline);
        const std::vector<float> burstOnly = run(cut, {ring(7, 440), burst}, 0.5);
        AudioPipeline two(sceneFor(p), AudioPipeline::Mode::Offline);
        const std::vector<float> other = run(two, {ring(7, 440), ring(8, 660), burst}, 0.5);
        AudioPipeline ref(sceneFor(p), AudioPipeline::Mode::Offline);
        const std::vector<float> eight = run(ref, {ring(8, 660)}, 0.5);
        CHECK(level(alone, 0.35, 0.5) > 0.05);                                  // it would ring on
        CHECK(level(burstOnly, 0.1, 0.3) == doctest::Approx(level(alone, 0.1, 0.3)).epsilon(1e-3));
        // silent once it faded (what is left at first is the DC blocker's tail, below 5 Hz)
        CHECK(level(burstOnly, 0.31, 0.5) < 1e-2 * level(alone, 0.31, 0.5));
        CHECK(level(burstOnly, 0.45, 0.5) < 1e-4 * level(alone, 0.45, 0.5));
        CHECK(level(other, 0.31, 0.5) == doctest::Approx(level(eight, 0.31, 0.5)).epsilon(0.02));  // 8 unaffected
    }
}

TEST_CASE("audio pipeline: the headless OpenAL path renders the same WAV twice, with and without HRTF") {
    std::vector<bubbles::BubbleEvent> ev;
    for (int i = 0; i < 40; ++i) {
        bubbles::BubbleEvent r = bubble(0.01 * i + 0.0003 * (i % 7), float(std::sin(i) * 0.5), 0.1f,
                                        float(-0.5 - 0.02 * i), 0.1f);
        r.frequency = float(500 + 97 * i);
        ev.push_back(r);
    }
    for (const Path& p : kPaths) {
        if (p.output != audio::OutputKind::OpenAl) continue;
        CAPTURE(p.name);
        AudioPipeline a(sceneFor(p), AudioPipeline::Mode::Offline);
        const std::vector<float> first = run(a, ev, 0.7);
        AudioPipeline b(sceneFor(p), AudioPipeline::Mode::Offline);
        const std::vector<float> second = run(b, ev, 0.7);
        CHECK(rms(first, 0) > 0);
        CHECK(first == second);
        CHECK(a.voicesStarted() == 40);
    }
}

TEST_CASE("audio pipeline: loud voices engage the limiter on the mixer and on the OpenAL path") {
    std::vector<bubbles::BubbleEvent> ev;
    for (int i = 0; i < 12; ++i) ev.push_back(bubble(0.02, 0.1 * i - 0.6, 0, -0.5, 1.0));
    for (const Path& p : kPaths) {
        CAPTURE(p.name);
        AudioPipeline a(sceneFor(p), AudioPipeline::Mode::Offline);
        const std::vector<float> s = run(a, ev, 0.3);
        float peak = 0;
        for (float x : s) peak = std::max(peak, std::abs(x));
        CHECK(a.limitedFrames() > 1000);
        CHECK(peak < 1.0f);
    }
}

TEST_CASE("audio pipeline: the offline audio thread records its lane, named audio, into the trace") {
    for (const Path& p : kPaths) {
        if (p.hrtf) continue;
        CAPTURE(p.name);
        Trace::Config tc;
        tc.maxThreads = 4;
        tc.eventsPerThread = 4096;
        Trace trace(tc);
        { MN_TRACE_ZONE(&trace, "main"); }  // the main thread's lane first
        Scene scene = sceneFor(p);
        scene.modules.audio.bufferFrames = 256;
        AudioPipeline a(scene, AudioPipeline::Mode::Offline, &trace);
        run(a, {bubble(0.05, -1, 0, 0)}, 0.25);  // 15 frames of 800 samples
        a.stop();  // the audio thread gone: the trace may be written
        std::ostringstream json;
        trace.writeChromeJson(json);
        const auto j = nlohmann::json::parse(json.str());
        std::map<int, std::string> lanes;
        std::map<std::string, int> zones;  // on the audio lane
        for (const auto& e : j["traceEvents"])
            if (e["ph"] == "M") lanes[e["tid"].get<int>()] = e["args"]["name"];
        REQUIRE(lanes.size() == 2);
        CHECK(lanes[1] == "audio");
#if MN_TRACE_ENABLED
        for (const auto& e : j["traceEvents"])
            if (e["ph"] == "X" && lanes[e["tid"].get<int>()] == "audio") ++zones[e["name"].get<std::string>()];
        CHECK(zones["audio.callback"] == 15 * 4);  // calls of at most 256 frames: 256, 256, 256, 32
        if (p.output != audio::OutputKind::OpenAl) {  // the mixer's phases (OpenAL: the call only)
            CHECK(zones["audio.events"] == 15 * 4);
            CHECK(zones["audio.mix"] == 15 * 4);
        }
#endif
    }
}

TEST_CASE("audio pipeline: live, the device callback thread records the audio lane too (SDL dummy driver)") {
    setenv("SDL_AUDIODRIVER", "dummy", 1);
    for (const bool openal : {false, true}) {
        CAPTURE(openal);
        Scene scene = sceneFor(kPaths[openal ? 1 : 0]);
        scene.modules.audio.openalLoopback = true;  // OpenAL: its loopback played through SDL
        Trace::Config tc;
        tc.maxThreads = 4;
        tc.eventsPerThread = 4096;
        Trace trace(tc);
        AudioPipeline a(scene, AudioPipeline::Mode::Live, &trace);
        REQUIRE_MESSAGE(a.deviceError().empty(), a.deviceError());
        // Wait (bounded) for a few callbacks: each claims and names the lane, then records.
        for (int i = 0; i < 300 && trace.recordedEvents() < 10; ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        a.stop();
        std::ostringstream json;
        trace.writeChromeJson(json);
        const auto j = nlohmann::json::parse(json.str());
        int audioLanes = 0, callbacks = 0;
        std::map<int, std::string> lanes;
        for (const auto& e : j["traceEvents"])
            if (e["ph"] == "M") lanes[e["tid"].get<int>()] = e["args"]["name"];
        for (const auto& [tid, name] : lanes) audioLanes += name == "audio" ? 1 : 0;
        for (const auto& e : j["traceEvents"])
            if (e["ph"] == "X" && e["name"] == "audio.callback") ++callbacks;
        CHECK(audioLanes == 1);
#if MN_TRACE_ENABLED
        CHECK(callbacks >= 3);
#endif
    }
}

#endif  // MN_HAVE_AUDIO
