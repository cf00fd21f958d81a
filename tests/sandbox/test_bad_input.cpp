// Bad input and faults: no hang, no lost or damaged file, no wrong
// exit code, no silently accepted nonsense. Each case runs the executable under
// a time limit (ChildProcess) or loads the scene in-process, and names the
// behaviour it pins down.
#include <doctest/doctest.h>

#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include <minnaert/engine/Config.h>

#include "AppOptions.h"
#include "ChildProcess.h"
#include "ExitCode.h"
#include "OutputChecks.h"
#include <minnaert/runtime/Plausibility.h>
#include <minnaert/runtime/Scene.h>

#if MN_HAVE_SPH
#include <minnaert/engine/JobSystem.h>
#include <minnaert/sph/Diagnostics.h>
#include <minnaert/sph/SceneConfig.h>
#include <minnaert/sph/Simulation.h>
#endif

using namespace mn;
using namespace mn::app;
using namespace mn::runtime;
using namespace mn::test;
namespace fs = std::filesystem;

namespace {

const std::string kScenes = std::string(MN_SOURCE_DIR) + "/scenes";

nlohmann::json sceneJson(const std::string& name) { return readJsonFile(kScenes + "/" + name + ".json"); }

// A small, fast tank (resting_tank at 2 cm: about 2,700 liquid particles).
nlohmann::json smallTank() {
    nlohmann::json j = sceneJson("resting_tank");
    j["spacing"] = 0.02;
    j.erase("name");
    return j;
}

// Writes a scene (JSON or raw text) into the test's folder; returns its path.
std::string writeScene(const std::string& dir, const std::string& file, const std::string& text) {
    const std::string path = dir + "/" + file;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}
std::string writeScene(const std::string& dir, const std::string& file, const nlohmann::json& j) {
    return writeScene(dir, file, j.dump(2));
}

std::string loadError(const std::string& path, const AppOptions* options = nullptr) {
    try {
        loadScene(path, options);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return {};
}

// A short headless run with no frames or snapshots (fast), plus extra arguments.
std::vector<std::string> quickRun(const std::string& scene, const std::string& out,
                                  std::vector<std::string> extra = {}) {
    std::vector<std::string> a{scene, "--headless", "--quiet", "--no-mp4", "--frames-every", "0",
                               "--snapshots-every", "0", "--out", out};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
}

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

double seconds(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// No temporary files anywhere in dir.
void checkNoTmp(const std::string& dir) {
    for (const auto& e : fs::recursive_directory_iterator(dir))
        CHECK_MESSAGE(e.path().extension() != ".tmp", "left-over temporary file " << e.path());
}

// trace.json is either absent or whole (valid JSON with its events).
void checkTraceWholeOrAbsent(const std::string& dir) {
    const std::string t = dir + "/trace.json";
    if (!fs::exists(t)) return;
    CHECK_MESSAGE(fs::file_size(t) > 0, "an empty trace.json");
    nlohmann::json j;
    CHECK_NOTHROW(j = readJsonFile(t));
    CHECK(j.contains("traceEvents"));
}

}  // namespace

// ---------------------------------------------------------------- hangs

TEST_CASE("bad input: /dev/zero, a FIFO without writer and a directory as the scene end at once with exit 2") {
    const std::string dir = testOutDir("special_files");
    const std::string fifo = dir + "/scene.fifo";
    REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
    struct Case {
        std::string path, expected;
    };
    for (const Case& c : {Case{"/dev/zero", "not a regular file"}, Case{fifo, "not a regular file"},
                          Case{dir, "is a directory"}}) {
        CAPTURE(c.path);
        const auto t0 = std::chrono::steady_clock::now();
        for (const bool check : {true, false}) {
            std::vector<std::string> args{c.path, "--headless", "--quiet", "--out", dir + "/out"};
            if (check) args.push_back("--check");
            const ChildResult r = runSandbox(args, 10);
            INFO(r.err);
            CHECK_FALSE(r.timedOut);
            CHECK(r.exitCode == kExitBadInput);
            CHECK(contains(r.err, c.expected));
            CHECK(contains(r.err, c.path));
        }
        CHECK(seconds(t0) < 10);
    }
}

TEST_CASE("bad input: a scene file over the 1 MiB limit is refused unread, a 200 MB one within a second") {
    const std::string dir = testOutDir("big_file");
    // 200 MB (sparse: st_size is what counts) and just over the limit (real bytes).
    const std::string huge = writeScene(dir, "huge.json", std::string("{\"duration\": 1}"));
    fs::resize_file(huge, 200'000'000);
    std::string pad = "{\"description\": \"" + std::string(ConfigReader::kMaxFileBytes, 'x') + "\"}";
    const std::string big = writeScene(dir, "big.json", pad);
    for (const std::string& p : {huge, big}) {
        CAPTURE(p);
        const auto t0 = std::chrono::steady_clock::now();
        const ChildResult r = runSandbox({p, "--check"}, 20);
        INFO(r.err);
        CHECK_FALSE(r.timedOut);
        CHECK(r.exitCode == kExitBadInput);
        CHECK(contains(r.err, "larger than 1048576 bytes"));
        CHECK(seconds(t0) < 5);
    }
    // Just under the limit still loads (the description is long but legal).
    std::string ok = smallTank().dump();
    ok.insert(1, "\"description\": \"" + std::string(ConfigReader::kMaxFileBytes - ok.size() - 64, 'x') + "\",");
    CHECK(loadError(writeScene(dir, "ok.json", ok)) == "");
}

TEST_CASE("bad input: --duration nan (and inf) is a bad argument, not an endless run") {
    for (const char* v : {"nan", "NaN", "inf", "-nan"}) {
        CAPTURE(v);
        const ChildResult r = runSandbox({kScenes + "/default.json", "--headless", "-d", v, "--out",
                                          testOutDir("duration_nan")},
                                         10);
        INFO(r.err);
        CHECK_FALSE(r.timedOut);
        CHECK(r.exitCode == kExitBadInput);
    }
    for (const char* opt : {"--frame-rate", "--frames-every", "--snapshots-every", "--memory-limit"}) {
        CAPTURE(opt);
        const ChildResult r = runSandbox({kScenes + "/default.json", "--check", opt, "nan"}, 10);
        CHECK(r.exitCode == kExitBadInput);
    }
}

TEST_CASE("bad input: a tiny cfl, force or viscosity factor, or a fixed step too small for a frame, exit 2 at load") {
    const std::string dir = testOutDir("tiny_steps");
    struct Case {
        nlohmann::json timeStep;
        std::string expected;
    };
    const Case cases[] = {
        {{{"cfl", 1e-320}}, "timeStep.cfl"},
        {{{"cfl", 1e-9}}, "timeStep.cfl"},
        {{{"forceFactor", 1e-9}}, "timeStep.forceFactor"},
        {{{"viscosityFactor", 1e-6}}, "timeStep.viscosityFactor"},
        {{{"mode", "fixed"}, {"dt", 1e-9}}, "timeStep.dt"},
        {{{"max", 1e-9}, {"min", 1e-9}}, "timeStep.max"},
    };
    int i = 0;
    for (const Case& c : cases) {
        CAPTURE(c.timeStep.dump());
        nlohmann::json j = smallTank();
        j["timeStep"] = c.timeStep;
        const std::string path = writeScene(dir, "s" + std::to_string(i++) + ".json", j);
        const auto t0 = std::chrono::steady_clock::now();
        const ChildResult r = runSandbox(quickRun(path, dir + "/out", {"-d", "0.1"}), 20);
        INFO(r.err);
        CHECK_FALSE(r.timedOut);
        CHECK(r.exitCode == kExitBadInput);
        CHECK(contains(r.err, c.expected));
        CHECK(seconds(t0) < 10);
    }
}

TEST_CASE("bad input: a liquid too stiff for timeStep.min fails in its first step, not after maxSubsteps slow steps") {
    const std::string dir = testOutDir("too_stiff");
    nlohmann::json j = smallTank();
    j["solver"] = {{"method", "wcsph"}, {"speedOfSound", 1e4}};
    const std::string path = writeScene(dir, "stiff.json", j);
    const auto t0 = std::chrono::steady_clock::now();
    const ChildResult r = runSandbox(quickRun(path, dir + "/out", {"-d", "1"}), 30);
    INFO(r.err);
    CHECK_FALSE(r.timedOut);
    CHECK(r.exitCode == kExitSimulationFailed);
    CHECK(contains(r.err, "timeStep.maxSubsteps"));
    CHECK(seconds(t0) < 15);
    const nlohmann::json m = readJsonFile(dir + "/out/metrics.json");
    CHECK(m["status"] == "failed");
    CHECK(m["stability"]["verdict"] == "stalled");
}

// ---------------------------------------------------------------- lost or damaged files

TEST_CASE("bad input: a scene name must be one plain path component ('.' and '..' are refused)") {
    const std::string dir = testOutDir("names");
    for (const char* name : {".", "..", "a/b", ""}) {
        CAPTURE(name);
        nlohmann::json j = smallTank();
        j["name"] = name;
        const std::string path = writeScene(dir, "named.json", j);
        CHECK(contains(loadError(path), "name"));
        // --check only: a run would write into the test's working folder on a build without the fix.
        const ChildResult r = runSandbox({path, "--check"}, 10);
        CHECK(r.exitCode == kExitBadInput);
    }
    nlohmann::json j = smallTank();
    j["name"] = "a.b-c_1";
    CHECK(loadError(writeScene(dir, "fine.json", j)) == "");
}

TEST_CASE("bad input: SIGHUP and SIGTERM stop a run like Ctrl-C: exit 130, metrics and a whole trace") {
    for (const int sig : {SIGHUP, SIGTERM}) {
        CAPTURE(sig);
        const std::string dir = testOutDir("hangup_" + std::to_string(sig));
        ChildOptions o;
        o.timeoutSeconds = 60;
        o.signal = sig;
        o.signalWhen = [&] { return fs::exists(dir + "/bubble_events.csv") && fs::file_size(dir + "/bubble_events.csv") > 0; };
        const ChildResult r = runSandbox(quickRun(kScenes + "/default.json", dir, {"-d", "60"}), o);
        INFO(r.err);
        REQUIRE_FALSE(r.timedOut);
        CHECK(r.exitCode == kExitInterrupted);
        const nlohmann::json m = readJsonFile(dir + "/metrics.json");
        CHECK(m["status"] == "interrupted");
        REQUIRE(fs::exists(dir + "/trace.json"));
        checkTraceWholeOrAbsent(dir);
        checkNoTmp(dir);
    }
}

TEST_CASE("bad input: two SIGINTs 50 ms apart never leave a truncated trace.json or metrics.json") {
    // The second signal kills the process at once (by design); whatever it was writing
    // must be a temporary file, not a half-written output.
    for (int delay : {0, 50, 200}) {
        CAPTURE(delay);
        const std::string dir = testOutDir("two_sigints_" + std::to_string(delay));
        ChildOptions o;
        o.timeoutSeconds = 60;
        o.repeatAfterMs = delay;
        o.signalWhen = [&] { return fs::exists(dir + "/bubble_events.csv") && fs::file_size(dir + "/bubble_events.csv") > 0; };
        const ChildResult r = runSandbox(quickRun(kScenes + "/default.json", dir, {"-d", "60"}), o);
        INFO(r.err);
        REQUIRE_FALSE(r.timedOut);
        CHECK((r.exitCode == kExitInterrupted || r.exitCode == 128 + SIGINT));
        checkTraceWholeOrAbsent(dir);
        if (fs::exists(dir + "/metrics.json")) CHECK_NOTHROW(readJsonFile(dir + "/metrics.json"));
    }
}

TEST_CASE("bad input: a full disk gives exit 4 with the file named, metrics.json, no stray .tmp, no truncated PNG or trace") {
    // A 3 MiB tmpfs: the PNG frames fill it within a few frames. Needs root (CI runs as root).
    const std::string dir = testOutDir("disk_full");
    const std::string mnt = dir + "/mnt";
    fs::create_directories(mnt);
    if (mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=3m") != 0) {
        MESSAGE("skipped: cannot mount a tmpfs here (not root?)");
        return;
    }
    struct Unmount {
        std::string p;
        ~Unmount() { umount2(p.c_str(), MNT_DETACH); }
    } unmount{mnt};
    const std::string out = mnt + "/out";
    const ChildResult r = runSandbox({kScenes + "/default.json", "--headless", "--quiet", "--no-mp4", "-d", "20",
                                      "--snapshots-every", "0.1", "--out", out},
                                     120);
    INFO(r.err);
    REQUIRE_FALSE(r.timedOut);
    CHECK(r.exitCode == kExitDeviceOrOutput);
    CHECK(contains(r.err, out));
    CHECK((contains(r.err, "No space left") || contains(r.err, "disk full")));
    checkNoTmp(out);
    checkTraceWholeOrAbsent(out);
    for (const auto& e : fs::directory_iterator(out + "/frames")) {
        const PngInfo p = readPngInfo(e.path().string());
        CHECK_MESSAGE(p.ok, "a damaged PNG " << e.path());
    }
    REQUIRE(fs::exists(out + "/metrics.json"));
    nlohmann::json m;
    REQUIRE_NOTHROW(m = readJsonFile(out + "/metrics.json"));
    CHECK(m["status"] == "failed");
    CHECK(m["exitCode"] == kExitDeviceOrOutput);
}

// ---------------------------------------------------------------- exit codes and messages

TEST_CASE("bad input: a number beyond double range is exit 2 with file:line:column and the field") {
    const std::string dir = testOutDir("huge_number");
    const std::string path = writeScene(dir, "huge.json", std::string("{\n  \"duration\": 1,\n  \"spacing\": 1e400\n}\n"));
    const std::string e = loadError(path);
    CHECK(contains(e, path + ":3:14: spacing: the number 1e400 is beyond the range of a double"));
    const std::string nested = writeScene(
        dir, "nested.json", std::string("{\"container\": {\"shape\": \"box\", \"size\": [1, -2e999, 1]}}"));
    CHECK(contains(loadError(nested), "container.size[1]: the number -2e999"));
    const ChildResult r = runSandbox({path, "--check"}, 10);
    INFO(r.err);
    CHECK(r.exitCode == kExitBadInput);
    CHECK(contains(r.err, "huge.json:3:14"));
}

TEST_CASE("bad input: denormal and float-overflowing values are refused at load (exit 2), not at set-up (exit 3)") {
    const std::string dir = testOutDir("denormal");
    struct Case {
        const char* key;
        nlohmann::json value;
        const char* expected;
    };
    nlohmann::json container = smallTank()["container"];
    const Case cases[] = {
        {"container.size", nlohmann::json::array({1e-310, 0.4, 0.3}), "container.size: value 1e-310 is too close to 0"},
        {"container.size", nlohmann::json::array({0.3, 1e-39, 0.3}), "too close to 0"},
        {"render.camera.target", nlohmann::json::array({0, -1e39, 0}), "target: value -1e+39 is too large"},
    };
    int i = 0;
    for (const Case& c : cases) {
        CAPTURE(c.key);
        nlohmann::json j = smallTank();
        if (std::string(c.key) == "render.camera.target") j["render"] = {{"camera", {{"target", c.value}}}};
        else j["container"]["size"] = c.value;
        const std::string path = writeScene(dir, "d" + std::to_string(i++) + ".json", j);
        CHECK(contains(loadError(path), c.expected));
        const ChildResult r = runSandbox(quickRun(path, dir + "/out", {"-d", "0.05"}), 20);
        INFO(r.err);
        CHECK(r.exitCode == kExitBadInput);
        CHECK(contains(r.err, path));
    }
}

TEST_CASE("bad input: whole-number keys: 1e308, 1e19 and 1000000000.0 are out of range, -0.0 and 4.0 are whole, 2.5 a fraction") {
    auto read = [](const std::string& value) -> std::string {
        ConfigReader r = ConfigReader::fromString("{\"threads\": " + value + "}", "t.json");
        try {
            const int v = r.integer("threads", 7, {.min = 0, .max = 1024});
            return "ok " + std::to_string(v);
        } catch (const ConfigError& e) {
            return e.what();
        }
    };
    for (const char* v : {"1e308", "1e19", "10000000000000000000", "1000000000.0", "-1e308"}) {
        CAPTURE(v);
        const std::string e = read(v);
        CHECK_FALSE(contains(e, "fraction"));
        CHECK(contains(e, "out of range"));
    }
    CHECK(read("-0.0") == "ok 0");
    CHECK(read("4.0") == "ok 4");
    CHECK(read("4") == "ok 4");
    CHECK(contains(read("2.5"), "the fraction 2.5"));
    CHECK(contains(read("\"4\""), "a string"));
}

// ---------------------------------------------------------------- silently accepted nonsense

#if MN_HAVE_SPH
TEST_CASE("bad input: fluid blocks and drops outside the container: refused when wholly outside, a warning when partly") {
    const std::string dir = testOutDir("outside");
    {
        nlohmann::json j = smallTank();
        j["fluid"] = {{{"shape", "box"}, {"min", {2, 0, 0}}, {"max", {2.2, 0.2, 0.2}}}};
        const std::string path = writeScene(dir, "outside.json", j);
        CHECK(contains(loadError(path), "fluid[0]: lies entirely outside the container"));
        CHECK(runSandbox({path, "--check"}, 10).exitCode == kExitBadInput);
    }
    {
        nlohmann::json j = smallTank();
        j["drops"] = {{{"center", {0, -0.5, 0}}, {"radius", 0.03}}};
        const std::string path = writeScene(dir, "drop_below.json", j);
        CHECK(contains(loadError(path), "drops[0]: lies entirely outside the container"));
    }
    {
        // Half of the block sticks out of the tank's side: a warning, and the estimate counts half.
        nlohmann::json full = smallTank();
        const Scene whole = loadScene(writeScene(dir, "whole.json", full), nullptr);
        CHECK(whole.warnings.empty());
        nlohmann::json j = smallTank();
        j["fluid"] = {{{"shape", "box"}, {"min", {0.0, 0.0, -0.15}}, {"max", {0.3, 0.25, 0.15}}}};
        const std::string path = writeScene(dir, "half.json", j);
        const Scene half = loadScene(path, nullptr);
        REQUIRE(half.warnings.size() == 1);
        CHECK(contains(half.warnings[0], "fluid[0]: 50 % of it lies outside the container"));
        CHECK(half.estimate.liquidParticles == doctest::Approx(0.5 * whole.estimate.liquidParticles).epsilon(0.05));
        const ChildResult r = runSandbox({path, "--check"}, 10);
        CHECK(r.exitCode == 0);
        CHECK(contains(r.out, "warning: fluid[0]: 50 %"));
    }
    {
        // Every shipped scene fits its container.
        for (const auto& e : fs::directory_iterator(kScenes)) {
            if (e.path().extension() != ".json") continue;
            CAPTURE(e.path());
            const Scene s = loadScene(e.path().string(), nullptr);
            CHECK(s.warnings.empty());
        }
    }
}
#endif

#if MN_HAVE_SPH
TEST_CASE("bad input: the memory estimate follows the resident memory a scene takes (it was 2.4 x low)") {
    // resting_tank at 2 cm and at 1 cm, one frame each: the growth in peak resident
    // memory against the growth in the estimate (the process's own baseline cancels).
    const std::string dir = testOutDir("memory_estimate");
    double rss[2], est[2];
    int k = 0;
    for (const double spacing : {0.02, 0.01}) {
        nlohmann::json j = sceneJson("resting_tank");
        j["spacing"] = spacing;
        const std::string path = writeScene(dir, "tank" + std::to_string(k) + ".json", j);
        const std::string out = dir + "/out" + std::to_string(k);
        const ChildResult r = runSandbox(quickRun(path, out, {"-d", "0.034", "--no-audio", "--no-trace"}), 120);
        INFO(r.err);
        REQUIRE(r.exitCode == 0);
        const nlohmann::json m = readJsonFile(out + "/metrics.json");
        rss[k] = m["peakResidentBytes"].get<double>();
        est[k] = m["estimate"]["bytes"].get<double>();
        ++k;
    }
    const double ratio = (est[1] - est[0]) / (rss[1] - rss[0]);
    MESSAGE("estimate / measured growth: " << ratio << " (" << (est[1] - est[0]) / 1048576 << " MiB against "
                                           << (rss[1] - rss[0]) / 1048576 << " MiB)");
    CHECK(ratio > 0.7);
    CHECK(ratio < 1.5);
}
#endif

#if MN_HAVE_RENDER
TEST_CASE("bad input: a render size whose framebuffer cannot exist (16384^2, 16 samples) is refused at load") {
    const std::string dir = testOutDir("render_size");
    nlohmann::json j = smallTank();
    j["render"] = {{"width", 16384}, {"height", 16384}, {"samples", 16}};
    const std::string path = writeScene(dir, "huge_render.json", j);
    CHECK(contains(loadError(path), "of framebuffer, over the limit"));
    const ChildResult r = runSandbox({path, "--check"}, 10);
    CHECK(r.exitCode == kExitBadInput);
    // Without frames the size does not matter.
    j["output"] = {{"framesEvery", 0}};
    CHECK(loadError(writeScene(dir, "no_frames.json", j)) == "");
}
#endif

#if MN_HAVE_SPH
TEST_CASE("bad input: DFSPH with a trusted fixed 0.1 s step is reported implausible, with the classifier's verdict") {
    const std::string dir = testOutDir("implausible_dfsph");
    nlohmann::json j = sceneJson("dam_break");
    j["spacing"] = 0.03;
    j["timeStep"] = {{"mode", "fixed"}, {"dt", 0.1}, {"max", 0.1}, {"trustFixed", true}};
    const std::string path = writeScene(dir, "dfsph_fixed.json", j);
    const ChildResult r = runSandbox(quickRun(path, dir + "/out", {"-d", "1", "--frame-rate", "10"}), 120);
    INFO(r.err);
    REQUIRE_FALSE(r.timedOut);
    CHECK((r.exitCode == 0 || r.exitCode == kExitSimulationFailed));
    const nlohmann::json m = readJsonFile(dir + "/out/metrics.json");
    CHECK(m["status"] != "ok");
    CHECK(m["stability"]["plausible"] == false);
    CHECK(m["stability"].contains("verdict"));
    CHECK(m["stability"]["problems"].size() >= 1);
    if (r.exitCode == 0) CHECK(contains(r.err, "warning"));
}

TEST_CASE("bad input: energy from nowhere (as WCSPH at the top of its time-step factors gave) is reported implausible") {
    // The WCSPH run (185 J against 19-23 J) did not reproduce at a test's size
    // (a 2 cm tank and dam break stay stable at cfl = forceFactor = viscosityFactor = 1),
    // so the step diagnostics of such a run are fed to the run's check directly.
    ConfigReader r = ConfigReader::fromString(smallTank().dump(), "tank.json");
    const sph::SceneConfig config = sph::readSphConfig(r);
    sph::Simulation sim(config);
    SerialJobSystem jobs;
    sim.initialize(jobs);
    Plausibility p(sim);
    const double releasable = p.json()["releasableEnergy"].get<double>();
    CHECK(releasable == doctest::Approx(998.2 * 0.3 * 0.25 * 0.3 * 9.81 * 0.4).epsilon(0.1));  // m g H
    sph::Diagnostics d;
    for (int i = 1; i <= 10; ++i) {
        d.step = std::uint64_t(i);
        d.time = 0.01 * i;
        d.dt = 0.01;
        d.kineticEnergy = 0.3 * releasable * i;  // 3 x the releasable energy by the end
        d.maxSpeed = 1;
        d.maxDensityError = 0.01f;
        p.observe(d);
    }
    CHECK_FALSE(p.plausible());
    CHECK(p.json()["verdict"] == "runaway_energy");
    REQUIRE(p.problems().size() == 1);
    CHECK(contains(p.problems()[0], "kinetic energy"));
    // And a density error past the bound, alone.
    Plausibility q(sim);
    d.kineticEnergy = 1;
    d.maxDensityError = 3.72f;
    q.observe(d);
    CHECK_FALSE(q.plausible());
    CHECK(q.json()["verdict"] == "stable");
    CHECK(contains(q.problems()[0], "peak density error 372 %"));
}

TEST_CASE("bad input: a plain shipped scene stays plausible and says so") {
    const std::string dir = testOutDir("plausible");
    const ChildResult r = runSandbox(quickRun(writeScene(dir, "tank.json", smallTank()), dir + "/out", {"-d", "0.5"}), 120);
    INFO(r.err);
    CHECK(r.exitCode == 0);
    const nlohmann::json m = readJsonFile(dir + "/out/metrics.json");
    CHECK(m["status"] == "ok");
    CHECK(m["stability"]["plausible"] == true);
    CHECK(m["stability"]["verdict"] == "stable");
}
#endif

// ---------------------------------------------------------------- traces

TEST_CASE("bad input: the trace keeps every event of a run longer than a lane, names its threads, and reports drops") {
    const std::string dir = testOutDir("trace_lanes");
    // Lanes hold 65,536 events between drains; this run records several times that on the main lane.
    const ChildResult r = runSandbox(quickRun(kScenes + "/default.json", dir, {"-d", "1.2", "-j", "2"}), 300);
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    const nlohmann::json m = readJsonFile(dir + "/metrics.json");
    REQUIRE(m.contains("trace"));
    CHECK(m["trace"]["droppedEvents"] == 0);
    CHECK(m["trace"]["recordedEvents"].get<double>() > 65536);
    CHECK(m["trace"]["writtenEvents"] == m["trace"]["recordedEvents"]);
    const nlohmann::json t = readJsonFile(dir + "/trace.json");
    std::set<std::string> names;
    std::size_t events = 0;
    for (const auto& e : t["traceEvents"]) {
        if (e["ph"] == "M") names.insert(e["args"]["name"].get<std::string>());
        else ++events;
    }
    CHECK(events == m["trace"]["recordedEvents"].get<std::size_t>());
    CHECK(t["otherData"]["droppedEvents"] == 0);
    CHECK(names.count("main") == 1);
    CHECK(names.count("worker 1") == 1);
#if MN_HAVE_AUDIO
    CHECK(names.count("audio") == 1);
#endif
    for (const std::string& n : names) CHECK_MESSAGE(n.rfind("thread ", 0) != 0, n);
}

// ---------------------------------------------------------------- VTU pressure

#if MN_HAVE_SPH
// Already true on main (2.0 % at 2 cm, 1.6 % at the scene's 1 cm over 1 s): since
// nextTimeStep splits a frame's last two steps evenly there is no short last step.
TEST_CASE("bad input: the VTU pressure of a resting tank at 30 frames/s is rho g depth within 5 %") {
    const std::string dir = testOutDir("vtu_pressure");
    nlohmann::json j = sceneJson("resting_tank");
    j["spacing"] = 0.02;
    const std::string path = writeScene(dir, "tank.json", j);
    const ChildResult r = runSandbox({path, "--headless", "--quiet", "--no-mp4", "--frames-every", "0",
                                      "--snapshots-every", "0.5", "-d", "2", "--no-audio", "--out", dir + "/out"},
                                     300);
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    const auto entries = readPvd(dir + "/out/particles.pvd");
    REQUIRE(entries.size() >= 4);
    // The last snapshots (the tank has settled): mean pressure per depth bin against rho g d.
    const double rho = 998.2, g = 9.81, s = 0.02;
    double errSum = 0;
    int bins = 0;
    for (std::size_t k = entries.size() - 2; k < entries.size(); ++k) {
        const VtuColumns c = readVtuColumns(dir + "/out/" + entries[k].file);
        REQUIRE(c.ok);
        float top = -1e9f;
        for (std::size_t i = 0; i < c.y.size(); ++i)
            if (c.phase.empty() || c.phase[i] == 0) top = std::max(top, c.y[i]);
        top += 0.5f * float(s);
        std::map<int, std::pair<double, double>> bin;  // depth bin -> (sum p, sum d)
        std::map<int, int> n;
        for (std::size_t i = 0; i < c.y.size(); ++i) {
            const double d = top - c.y[i];
            if (d < 3 * s) continue;  // below the surface layer
            const int b = int(d / s);
            bin[b].first += c.pressure[i];
            bin[b].second += d;
            ++n[b];
        }
        for (const auto& [b, sums] : bin) {
            const double p = sums.first / n[b], d = sums.second / n[b];
            errSum += std::abs(p - rho * g * d) / (rho * g * d);
            ++bins;
        }
    }
    REQUIRE(bins > 0);
    const double meanErr = errSum / bins;
    MESSAGE("mean relative pressure error per depth bin: " << meanErr);
    CHECK(meanErr < 0.05);
}
#endif

TEST_CASE("bad input: --out at a folder that is not a run's keeps its files; a run's own folder is replaced") {
    const std::string dir = testOutDir("out_foreign");
    const std::string scene = writeScene(dir, "tank.json", smallTank());
    const fs::path foreign = fs::path(dir) / "someone";
    fs::create_directories(foreign / "frames");
    std::ofstream(foreign / "sound.wav") << "not ours";
    std::ofstream(foreign / "frames" / "holiday.png") << "not ours";
    const ChildResult r = runSandbox(quickRun(scene, foreign.string(), {"--duration", "0.05"}), 60);
    CHECK(r.exitCode == kExitDeviceOrOutput);
    CHECK(contains(r.err, "sound.wav"));
    CHECK(contains(r.err, "not an output folder"));
    CHECK(fs::exists(foreign / "sound.wav"));
    CHECK(fs::exists(foreign / "frames" / "holiday.png"));
    CHECK_FALSE(fs::exists(foreign / "metrics.json"));

    // A run's folder, even without metrics.json (metrics off), is replaced by the next run.
    nlohmann::json j = smallTank();
    j["output"] = {{"metrics", false}};
    const std::string quiet = writeScene(dir, "tank_nometrics.json", j);
    const fs::path own = fs::path(dir) / "own";
    const ChildResult first = runSandbox(quickRun(quiet, own.string(), {"--duration", "0.05"}), 60);
    REQUIRE(first.exitCode == 0);
    CHECK(fs::exists(own / "sound.wav"));
    CHECK_FALSE(fs::exists(own / "metrics.json"));
    const ChildResult second = runSandbox(quickRun(quiet, own.string(), {"--duration", "0.05"}), 60);
    CHECK(second.exitCode == 0);
    CHECK(fs::exists(own / "sound.wav"));
}
