// The executable end to end: every shipped scene runs headless for a short
// time and leaves valid files; the default scene makes sound; an interrupted
// run leaves valid files; auto mode without a display runs headless.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "ChildProcess.h"
#include "ExitCode.h"
#include "OutputChecks.h"

using namespace mn::test;
namespace fs = std::filesystem;

namespace {

const std::string kScenes = std::string(MN_SOURCE_DIR) + "/scenes";

struct RunCheck {
    nlohmann::json metrics;
    WavInfo wav;
    CsvInfo events;
    std::size_t pngs = 0;
    std::uint64_t lastSnapshotPoints = 0;
};

// Checks every output of a finished (or interrupted) run in dir.
RunCheck checkOutputs(const std::string& dir, const std::string& what) {
    RunCheck c;
    INFO(what);
    REQUIRE_NOTHROW(c.metrics = readJsonFile(dir + "/metrics.json"));
    const nlohmann::json& m = c.metrics;
    const nlohmann::json& o = m["outputs"];

    // Trace: Chrome trace JSON.
    if (fs::exists(dir + "/trace.json")) {
        nlohmann::json t;
        REQUIRE_NOTHROW(t = readJsonFile(dir + "/trace.json"));
        CHECK((t.is_array() || t.contains("traceEvents")));
    }

    // Sound: exactly frames x frameDt x sampleRate samples, aligned with the frames.
    if (fs::exists(dir + "/sound.wav")) {
        c.wav = readWavInfo(dir + "/sound.wav");
        REQUIRE(c.wav.ok);
        CHECK(c.wav.frames == o["wavSamples"].get<std::int64_t>());
        const double expected = m["frames"].get<double>() / m["frameRate"].get<double>() * c.wav.sampleRate;
        CHECK(std::llabs(c.wav.frames - std::llround(expected)) <= 1);
    }

    // Bubble events CSV.
    c.events = readBubbleCsv(dir + "/bubble_events.csv");
    CHECK(c.events.ok);
    CHECK(c.events.rows == o["bubbleEvents"].get<std::size_t>());

    // PNG frames decode, have the frame size and show something.
    for (const auto& e : fs::directory_iterator(dir + "/frames")) {
        if (e.path().extension() != ".png") continue;
        const PngInfo p = readPngInfo(e.path().string());
        CHECK_MESSAGE(p.ok, e.path());
        CHECK_FALSE(p.uniform);
        ++c.pngs;
    }
    CHECK(c.pngs == o["pngFrames"].get<std::size_t>());

    // Snapshots: every file of the index is a whole VTU.
    if (fs::exists(dir + "/particles.pvd")) {
        const auto entries = readPvd(dir + "/particles.pvd");
        CHECK(entries.size() == o["snapshots"].get<std::size_t>());
        for (const PvdEntry& e : entries) {
            const VtuInfo v = readVtuInfo(dir + "/" + e.file);
            CHECK_MESSAGE(v.ok, e.file << ": " << v.error);
            CHECK(v.finite);
            c.lastSnapshotPoints = v.points;
        }
    }
    for (const auto& e : fs::recursive_directory_iterator(dir))
        CHECK_MESSAGE(e.path().extension() != ".tmp", "left-over temporary file " << e.path());
    return c;
}

std::vector<std::string> shippedScenes() {
    std::vector<std::string> s;
    for (const auto& e : fs::directory_iterator(kScenes))
        if (e.path().extension() == ".json") s.push_back(e.path().string());
    std::sort(s.begin(), s.end());
    return s;
}

}  // namespace

TEST_CASE("every shipped scene runs headless briefly and writes valid files") {
    const auto scenes = shippedScenes();
    REQUIRE_FALSE(scenes.empty());
    for (const std::string& scene : scenes) {
        const std::string name = fs::path(scene).stem().string();
        const std::string dir = testOutDir("scene_" + name);
        // Three frames of 10 ms each: short enough for the largest scene (the dam break).
        const ChildResult r = runSandbox({scene, "--headless", "--quiet", "--duration", "0.03",
                                          "--frame-rate", "100", "--frames-every", "0.01",
                                          "--snapshots-every", "0.01", "--width", "160", "--height",
                                          "96", "--no-mp4", "--out", dir},
                                         150);
        INFO(name << "\n" << r.err);
        REQUIRE(r.exitCode == 0);
        CHECK(r.out.find("outputs in") != std::string::npos);
        const RunCheck c = checkOutputs(dir, name);
        CHECK(c.metrics["status"] == "ok");
        CHECK(c.metrics["simulatedTime"].get<double>() >= 0.03 - 1e-9);
        CHECK(c.metrics["frames"].get<int>() == 3);
#if MN_HAVE_SPH
        CHECK(c.lastSnapshotPoints > 0);
        CHECK(c.lastSnapshotPoints == c.metrics["counts"]["particles"].get<std::uint64_t>());
#endif
#if MN_HAVE_RENDER
        CHECK(c.pngs >= 2);
        // Every PNG frame's cost, stage by stage; the surface's stages are parts of it.
        REQUIRE(c.metrics.contains("frameCost"));
        const nlohmann::json& fc = c.metrics["frameCost"];
        CHECK(fc["frames"].get<int>() == c.pngs);
        std::map<std::string, double> mean;
        for (const auto& st : fc["stages"]) {
            CHECK(st["maxMs"].get<double>() >= st["meanMs"].get<double>());
            mean[st["name"].get<std::string>()] = st["meanMs"].get<double>();
        }
        CHECK(mean["render"] > 0);
        CHECK(mean["png"] > 0);
        if (mean.count("surface")) {
            CHECK(mean["surface"] > 0);
            CHECK(mean["surface.bin"] + mean["surface.field+mesh"] + mean["surface.merge"] + mean["surface.smooth"] <=
                  mean["surface"] + 1e-6);
        }
        CHECK(r.out.find("per frame (mean ms)") != std::string::npos);
#endif
        // A voice starts at sample round(t sr): events before the last sample must be heard.
        const double end = c.metrics["simulatedTime"].get<double>();
        const bool heardBeforeEnd = std::any_of(c.events.audibleTimes.begin(), c.events.audibleTimes.end(),
                                                [&](double t) { return t < end - 1e-3; });
        if (heardBeforeEnd) CHECK(c.wav.peak > 0);
    }
}

#if MN_HAVE_RENDER && MN_HAVE_SURFACE
TEST_CASE("the drop's splash makes spray and foam; surface.spray.enabled false makes none") {
    // drop_into_pool to just after the impact (the drop touches the pool at about 0.6 s).
    const std::string scene = kScenes + "/drop_into_pool.json";
    nlohmann::json off = nlohmann::json::parse(std::ifstream(scene));
    off["surface"]["spray"]["enabled"] = false;
    const std::string offPath = testOutDir("spray_off_scene") + "/drop_into_pool.json";
    std::ofstream(offPath) << off.dump();
    std::map<std::string, std::uint64_t> diffuse;
    for (const std::string& s : {scene, offPath}) {
        const std::string dir = testOutDir(s == scene ? "spray_on" : "spray_off");
        const ChildResult r = runSandbox({s, "--headless", "--quiet", "--duration", "0.8", "--frames-every", "0.4",
                                          "--snapshots-every", "0", "--width", "160", "--height", "96", "--no-mp4",
                                          "--no-audio", "--out", dir},
                                         150);
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        const nlohmann::json m = nlohmann::json::parse(std::ifstream(dir + "/metrics.json"));
        diffuse[s == scene ? "on" : "off"] = m["counts"]["diffuse"].get<std::uint64_t>();
        bool hasStage = false;
        for (const auto& st : m["frameCost"]["stages"]) hasStage = hasStage || st["name"] == "spray";
        CHECK(hasStage);
    }
    MESSAGE("diffuse particles at 0.8 s: " << diffuse["on"]);
    CHECK(diffuse["on"] > 50);
    CHECK(diffuse["on"] <= 20000);  // the default cap
    CHECK(diffuse["off"] == 0);
}
#endif

TEST_CASE("the default scene shows drops, bubbles and sound") {
    const std::string dir = testOutDir("default_sound");
    const ChildResult r =
        runSandbox({kScenes + "/default.json", "--headless", "--quiet", "--duration", "0.6",
                    "--frames-every", "0.3", "--snapshots-every", "0", "--width", "160", "--height",
                    "96", "--no-mp4", "--out", dir},
                   150);
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    const RunCheck c = checkOutputs(dir, "default");
#if MN_HAVE_SPH && MN_HAVE_BUBBLES && MN_HAVE_AUDIO
    CHECK(c.events.rows > 0);
    CHECK(c.events.audible > 0);
    CHECK(c.wav.peak > 1e-3);  // not silent: bubbles rang
    CHECK(c.wav.peak < 1.0);   // and never clipped
#endif
}

TEST_CASE("the default scene, as the README runs it, sounds clean: no limiting, no DC, headroom") {
    // Its whole 2 s: a resolved 17 mm bubble from the third drop once rang 40x louder than the
    // plinks the scene's level is set for and held the limiter on a third of the frames.
    const std::string dir = testOutDir("default_clean");
    const ChildResult r = runSandbox({kScenes + "/default.json", "--headless", "--quiet", "--frames-every", "0",
                                      "--snapshots-every", "0", "--no-mp4", "--no-trace", "--out", dir},
                                     150);
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
#if MN_HAVE_SPH && MN_HAVE_BUBBLES && MN_HAVE_AUDIO
    const nlohmann::json rep = readJsonFile(dir + "/sound_report.json");
    MESSAGE("default.json: peak " << rep["peak"]["dbfs"] << " dBFS, limiter on " << rep["limiter"]["engagedFrames"]
                                  << " frames, DC " << rep["dcOffset"]["maxAbs"]);
    CHECK(rep["limiter"]["engagedFrames"].get<long>() == 0);
    CHECK(rep["peak"]["dbfs"].get<double>() <= -6.0);
    CHECK(rep["peak"]["dbfs"].get<double>() >= -30.0);  // and not silent
    CHECK(rep["dcOffset"]["maxAbs"].get<double>() < 1e-4);
    CHECK(rep["clippedSamples"].get<long>() == 0);
#endif
}

TEST_CASE("an interrupted run stops cleanly with valid files and exit code 130") {
    const std::string dir = testOutDir("interrupted");
    // Interrupt once two snapshots exist (the run itself would take far longer).
    const ChildResult r = runSandbox(
        {kScenes + "/default.json", "--headless", "--quiet", "--duration", "60", "--frames-every",
         "0.1", "--snapshots-every", "0.05", "--width", "160", "--height", "96", "--no-mp4", "--out",
         dir},
        120, [&] { return readPvd(dir + "/particles.pvd").size() >= 2; });
    INFO(r.err);
    REQUIRE_FALSE(r.timedOut);
    CHECK(r.exitCode == mn::app::kExitInterrupted);
    const RunCheck c = checkOutputs(dir, "interrupted");
    CHECK(c.metrics["status"] == "interrupted");
    CHECK(c.metrics["simulatedTime"].get<double>() < 60);
    CHECK(c.wav.ok);
    CHECK(c.wav.frames > 0);
}

TEST_CASE("auto mode without a display runs headless and says where outputs went") {
    const std::string dir = testOutDir("auto");
    const ChildResult r = runSandbox({kScenes + "/default.json", "--quiet", "--duration", "0.05",
                                      "--frames-every", "0", "--snapshots-every", "0", "--out", dir},
                                     60);
    INFO(r.err);
    CHECK(r.exitCode == 0);
    CHECK(r.err.find("running headless") != std::string::npos);
    CHECK(r.out.find("outputs in " + fs::absolute(dir).lexically_normal().string()) != std::string::npos);
    CHECK(fs::exists(dir + "/metrics.json"));
}
