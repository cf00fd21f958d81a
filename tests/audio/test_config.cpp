// The "audio" scene section.
#include <doctest/doctest.h>

#include "minnaert/audio/AudioConfig.h"
#include "minnaert/engine/Config.h"

using namespace mn;
using namespace mn::audio;

TEST_CASE("audio.config: defaults when the section is absent") {
    ConfigReader scene = ConfigReader::fromString("{}");
    const AudioConfig c = readAudioConfig(scene);
    CHECK(c.output == OutputKind::Sdl);
    CHECK(c.sampleRate == 48000);
    CHECK(c.voices == 1024);
    CHECK(c.latency == doctest::Approx(0.012));
    CHECK(c.bufferFrames == 512);
    CHECK(c.threadPriority == ThreadPriority::Realtime);
    CHECK(c.realtimePriority == 70);
    CHECK(c.limiter.enabled);
    CHECK(c.interpolation == Interpolation::Linear);
    scene.finish();
}

TEST_CASE("audio.config: fields are read, nested limiter and pops") {
    ConfigReader scene = ConfigReader::fromString(R"({"audio": {"output": "openal", "voices": 300,
        "sampleRate": 44100, "bufferFrames": 512, "latency": 0.02, "hrtf": true, "record": "out/run.wav",
        "interpolation": "cubic", "limiter": {"threshold": 0.4, "release": 0.1}, "pops": [{"file": "pops/a.wav", "frequency": 900}]}})",
                                                  "scene.json");
    const AudioConfig c = readAudioConfig(scene);
    CHECK(c.output == OutputKind::OpenAl);
    CHECK(c.voices == 300);
    CHECK(c.sampleRate == 44100);
    CHECK(c.bufferFrames == 512);
    CHECK(c.latency == doctest::Approx(0.02));
    CHECK(c.hrtf);
    CHECK(c.recordPath == "out/run.wav");
    CHECK(c.interpolation == Interpolation::Cubic);
    CHECK(c.limiter.threshold == doctest::Approx(0.4f));
    REQUIRE(c.popFiles.size() == 1);
    CHECK(c.popFiles[0].path == "pops/a.wav");
    CHECK(c.popFiles[0].naturalFrequency == doctest::Approx(900.0f));
}

TEST_CASE("audio.config: the live audio thread's priority and the paced device") {
    ConfigReader scene = ConfigReader::fromString(
        R"({"audio": {"output": "paced", "threadPriority": "raised", "realtimePriority": 40}})", "scene.json");
    const AudioConfig c = readAudioConfig(scene);
    CHECK(c.output == OutputKind::Paced);
    CHECK(std::string(outputName(c.output)) == "paced");
    CHECK(c.threadPriority == ThreadPriority::Raised);
    CHECK(c.realtimePriority == 40);
    auto read = [](const char* text) {
        ConfigReader s = ConfigReader::fromString(text, "scene.json");
        return readAudioConfig(s);
    };
    CHECK_THROWS_WITH_AS(read(R"({"audio": {"threadPriority": "max"}})"), doctest::Contains("realtime"), ConfigError);
    CHECK_THROWS_WITH_AS(read(R"({"audio": {"realtimePriority": 120}})"), doctest::Contains("realtimePriority"),
                         ConfigError);
}

TEST_CASE("audio.config: errors name the file and field") {
    auto read = [](const char* text) {
        ConfigReader scene = ConfigReader::fromString(text, "scene.json");
        return readAudioConfig(scene);
    };
    CHECK_THROWS_WITH_AS(read(R"({"audio": {"output": "alsa"}})"), doctest::Contains("sdl"), ConfigError);
    CHECK_THROWS_WITH_AS(read(R"({"audio": {"voices": 0}})"), doctest::Contains("voices"), ConfigError);
    CHECK_THROWS_WITH_AS(read(R"({"audio": {"interpolation": "sinc"}})"), doctest::Contains("cubic"), ConfigError);
    CHECK_THROWS_WITH_AS(read(R"({"audio": {"voises": 10}})"), doctest::Contains("voises"), ConfigError);
    CHECK_THROWS_WITH_AS(read(R"({"audio": {"limiter": {"threshold": 0.99, "ceiling": 0.9}}})"),
                         doctest::Contains("ceiling"), ConfigError);
    CHECK_THROWS_WITH_AS(read(R"({"audio": {"pops": [{"frequency": 3}]}})"), doctest::Contains("file"), ConfigError);
}
