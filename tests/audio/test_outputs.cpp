// Outputs: SDL2 (dummy driver), OpenAL Soft loopback, WAV offline, WAV recording.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include <spawn.h>
#include <sys/wait.h>
#include <cstring>
#include <unistd.h>

#include "AudioTestUtil.h"
#include "minnaert/audio/AudioStream.h"
#include "minnaert/audio/OpenAlOutput.h"
#include "minnaert/audio/SdlOutput.h"
#include "minnaert/audio/WavFile.h"
#include "minnaert/audio/WavFileOutput.h"
#include "minnaert/audio/WavRecorder.h"

using namespace mn;
using namespace mn::audio;
using namespace mn::audio::test;

namespace {
// Headless OpenAL: the null backend for device mode, unless the caller chose one.
const int kAlDrivers = setenv("ALSOFT_DRIVERS", "null", 0);
}  // namespace

TEST_CASE("audio.sdl: a missing audio driver is a clear error, not a crash") {
    setenv("SDL_AUDIODRIVER", "no_such_driver", 1);
    AudioConfig c = testConfig();
    AudioStream stream(c, std::make_shared<WaveBank>());
    CHECK_THROWS_WITH_AS(SdlOutput{stream}, doctest::Contains("SDL audio"), AudioDeviceError);
}

TEST_CASE("audio.sdl: the dummy driver runs the callback and plays every event") {
    setenv("SDL_AUDIODRIVER", "dummy", 1);
    AudioConfig c = testConfig();
    AudioStream stream(c, std::make_shared<WaveBank>());
    SdlOutput out(stream);
    CHECK(out.description().find("dummy") != std::string::npos);
    out.start();
    const auto t0 = std::chrono::steady_clock::now();
    int pushed = 0;
    for (int i = 0; i < 40; ++i) {
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        pushed += stream.push(tone(t, 440.0f + 20 * i, 100.0f, 0.2f)) ? 1 : 0;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    // Wait (bounded) until the callback has started them all.
    for (int i = 0; i < 500 && stream.stats().mixer.started < std::uint64_t(pushed); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    out.stop();
    const StreamStats s = stream.stats();
    CHECK(s.callbacks > 5);
    CHECK(s.mixer.started == std::uint64_t(pushed));
    CHECK(s.callbackMaxSeconds > 0);
    CHECK(stream.latency().count() == std::uint64_t(pushed));
}

TEST_CASE("audio.openal: loopback renders a source per voice with pitch through AL_PITCH, left louder on the left") {
    AudioConfig c = testConfig();
    c.output = OutputKind::OpenAl;
    c.openalLoopback = true;
    for (float f : {100.0f, 220.0f, 1000.0f, 5000.0f, 12000.0f}) {
        AudioStream stream(c, std::make_shared<WaveBank>());
        OpenAlOutput al(stream, true);
        CHECK(al.stats().sources >= 32);
        stream.push(tone(0.0, f, 0.0f, 0.5f, {-3, 0, -3}));
        std::vector<float> out(2 * 24000);
        al.renderLoopback(out.data(), 24000);
        const auto left = channel(out, 0), right = channel(out, 1);
        const double measured = zeroCrossingFrequency(left, c.sampleRate, 4800, left.size());
        CAPTURE(f);
        CHECK(std::abs(measured - f) / f < 0.005);
        CHECK(rms(left, 4800, 24000) > 2.0 * rms(right, 4800, 24000));
        CHECK(al.stats().started == 1);
    }
}

TEST_CASE("audio.openal: damping through AL_GAIN decays at the requested rate (within 5 %)") {
    AudioConfig c = testConfig();
    AudioStream stream(c, std::make_shared<WaveBank>());
    OpenAlOutput al(stream, true);
    const float d = 10.0f;
    stream.push(tone(0.0, 1000.0f, d, 0.5f, {0, 0, -1}));
    std::vector<float> out(2 * 48000);
    al.renderLoopback(out.data(), 48000);
    const auto left = channel(out, 0);
    const double a = rms(left, 4800, 9600), b = rms(left, 28800, 33600);
    const double measured = std::log(a / b) / ((28800.0 - 4800.0) / 48000.0);
    CHECK(std::abs(measured - d) / d < 0.05);
}

TEST_CASE("audio.openal: HRTF on request through the loopback device") {
    AudioConfig c = testConfig();
    c.hrtf = true;
    AudioStream stream(c, std::make_shared<WaveBank>());
    OpenAlOutput al(stream, true);
    CHECK(al.stats().hrtf);
    CHECK(al.description().find("HRTF on") != std::string::npos);
    stream.push(tone(0.0, 800.0f, 0.0f, 0.5f, {-3, 0, 0}));
    std::vector<float> out(2 * 24000);
    al.renderLoopback(out.data(), 24000);
    CHECK(rms(channel(out, 0), 4800, 24000) > 1.5 * rms(channel(out, 1), 4800, 24000));
}

TEST_CASE("audio.openal: no device is a clear error, not a crash") {
    if (std::getenv("MN_AUDIO_CHILD")) {  // the fresh process below: ALSOFT_DRIVERS names no backend
        AudioConfig c = testConfig();
        AudioStream stream(c, std::make_shared<WaveBank>());
        CHECK_THROWS_WITH_AS(OpenAlOutput(stream, false), doctest::Contains("OpenAL"), AudioDeviceError);
        return;
    }
    // OpenAL Soft reads ALSOFT_DRIVERS once per process: run this case again in a new one.
    std::vector<std::string> env{"MN_AUDIO_CHILD=1", "ALSOFT_DRIVERS=no_such_backend"};
    for (char** e = environ; *e; ++e)
        if (std::strncmp(*e, "ALSOFT_DRIVERS=", 15) != 0) env.emplace_back(*e);
    std::vector<char*> envp;
    for (auto& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    std::string self = "/proc/self/exe", filter = "--test-case=audio.openal: no device*";
    char* argv[] = {self.data(), filter.data(), nullptr};
    pid_t child = 0;
    REQUIRE(posix_spawn(&child, "/proc/self/exe", nullptr, nullptr, argv, envp.data()) == 0);
    int status = 0;
    waitpid(child, &status, 0);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
}

TEST_CASE("audio.wav output: rendering a run offline equals renderOffline of its events, sample for sample") {
    AudioConfig c = testConfig();
    c.output = OutputKind::Wav;
    c.wavPath = "out/test_audio/offline_run.wav";
    std::vector<VoiceEvent> ev;
    for (int i = 0; i < 50; ++i) ev.push_back(tone(0.01 * i, 300.0f + 40 * i, 30.0f, 0.3f, {float(i % 5) - 2, 0, -2}));
    auto bank = WaveBank::makeDefault(c);
    {
        AudioStream stream(c, bank);
        auto out = makeAudioOutput(stream);
        REQUIRE(out);
        // A simulation at 1/60 s steps pushes the events of each step, then advances the file.
        std::size_t next = 0;
        for (int step = 1; step <= 60; ++step) {
            const double t = step / 60.0;
            while (next < ev.size() && ev[next].time < t) stream.push(ev[next++]);
            out->advanceTo(t);
        }
        out->finish();
        CHECK(stream.stats().mixer.late == 0);
    }
    const WavData d = readWav(c.wavPath);
    CHECK(d.channels == 2);
    CHECK(d.sampleRate == c.sampleRate);
    REQUIRE(d.frames() == 48000);
    const auto ref = renderOffline(c, bank, ev, 1.0);
    CHECK(d.samples == ref);
}

TEST_CASE("audio.recorder: a live run recorded through the ring and writer thread") {
    AudioConfig c = testConfig();
    const std::string path = "out/test_audio/recorded.wav";
    AudioStream stream(c, std::make_shared<WaveBank>());
    std::vector<float> all;
    {
        WavRecorder rec(path, c.sampleRate, 2, 0.5);
        stream.setRecorder(&rec);
        stream.push(tone(0.0, 600.0f, 5.0f, 0.3f));
        std::vector<float> out(2 * std::size_t(c.bufferFrames));
        for (int b = 0; b < 400; ++b) {  // ~2.1 s, paced faster than real time but the ring is 0.5 s
            stream.render(out.data(), c.bufferFrames);
            all.insert(all.end(), out.begin(), out.end());
            if (b % 16 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        rec.stop();
        stream.setRecorder(nullptr);
        CHECK(rec.framesDropped() == 0);
        CHECK(rec.framesWritten() == all.size() / 2);
    }
    const WavData d = readWav(path);
    REQUIRE(d.samples.size() == all.size());
    CHECK(d.samples == all);
}

TEST_CASE("audio.recorder: a full ring drops whole buffers and counts them, never blocks") {
    AudioConfig c = testConfig();
    WavRecorder rec("out/test_audio/dropped.wav", c.sampleRate, 2, 0.01);  // 480 frames of room
    std::vector<float> block(2 * 256, 0.1f);
    for (int i = 0; i < 20; ++i) rec.write(block.data(), 256);  // far faster than the writer drains
    rec.stop();
    CHECK(rec.framesDropped() + rec.framesWritten() == 20u * 256u);
    CHECK(rec.framesDropped() > 0);
    CHECK(rec.framesWritten() % 256 == 0);
}

namespace {
template <class Pred>
void waitFor(Pred done) {
    for (int i = 0; i < 300 && !done(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
}
}  // namespace

TEST_CASE("audio.openal: device mode (null backend) starts a source per event from its update thread") {
    (void)kAlDrivers;
    AudioConfig c = testConfig();
    AudioStream stream(c, std::make_shared<WaveBank>());
    OpenAlOutput al(stream, false);
    CHECK(al.description().find("device") != std::string::npos);
    al.start();
    for (int i = 0; i < 10; ++i) stream.push(tone(0.001 * i, 400.0f + 50 * i, 100.0f, 0.3f));
    waitFor([&] { return al.stats().started == 10; });
    al.stop();
    CHECK(al.stats().started == 10);
}

TEST_CASE("audio.openal: loopback played live through an SDL device (dummy driver)") {
    setenv("SDL_AUDIODRIVER", "dummy", 1);
    AudioConfig c = testConfig();
    c.output = OutputKind::OpenAl;
    c.openalLoopback = true;
    AudioStream stream(c, std::make_shared<WaveBank>());
    auto out = makeAudioOutput(stream);
    REQUIRE(out);
    out->start();
    for (int i = 0; i < 10; ++i) stream.push(tone(0.001 * i, 400.0f + 50 * i, 100.0f, 0.3f));
    auto* al = dynamic_cast<OpenAlOutput*>(out.get());
    REQUIRE(al);
    waitFor([&] { return al->stats().started == 10; });
    out->stop();
    CHECK(al->stats().started == 10);
}

TEST_CASE("audio.openal: loopback with an anchored clock starts each voice on its event's sample, HRTF or not") {
    for (bool hrtf : {false, true}) {
        AudioConfig c = testConfig();
        c.hrtf = hrtf;
        AudioStream stream(c, std::make_shared<WaveBank>());
        OpenAlOutput al(stream, true);
        al.simClock().anchor(0);
        // Off the 64-frame grid, and two starts 33 frames apart: the chunk that begins on the
        // first start is split again at the second. (A sine starts at phase 0, so a voice's
        // first sample is 0 and its first non-zero sample the one after.)
        const std::int64_t s0 = 4837, s1 = 4870;
        stream.push(tone(double(s0) / c.sampleRate, 3000.0f, 20.0f, 0.3f, {-1, 0, 0}));
        std::vector<float> out(2 * 9600);
        al.renderLoopback(out.data(), 4860);  // the second event arrives after the first voice started
        stream.push(tone(double(s1) / c.sampleRate, 2000.0f, 20.0f, 0.3f, {1, 0, 0}));
        al.renderLoopback(out.data() + 2 * 4860, 9600 - 4860);
        auto firstNonZero = [&](int ch) {
            for (std::size_t i = 0; 2 * i < out.size(); ++i)
                if (out[2 * i + std::size_t(ch)] != 0.0f) return std::int64_t(i);
            return std::int64_t(-1);
        };
        CAPTURE(hrtf);
        const std::int64_t left = firstNonZero(0);
        CHECK(left >= s0);
        CHECK(left <= s0 + 1);
        if (!hrtf) {  // plain panning: the left source leaves the right channel silent
            const std::int64_t right = firstNonZero(1);
            CHECK(right >= s1);
            CHECK(right <= s1 + 1);
        }
        CHECK(al.stats().started == 2);
    }
}
