// Bad scene files: each kind gives its own error naming the file, the field
// and the problem (listing valid names where there is a list), and the
// executable exits with code 2 before it simulates anything.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include <minnaert/engine/Config.h>

#include "AppOptions.h"
#include "ChildProcess.h"
#include "ExitCode.h"
#include <minnaert/runtime/Scene.h>

using namespace mn;
using namespace mn::app;
using namespace mn::runtime;
using namespace mn::test;

namespace {

const std::string kData = std::string(MN_SOURCE_DIR) + "/tests/sandbox/data/";

// The error message loadScene gives for a fixture (empty: it loaded).
std::string loadError(const std::string& file, const AppOptions* options = nullptr) {
    try {
        loadScene(kData + file, options);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return {};
}

void checkExit2(const std::string& file, const std::string& expected) {
    const ChildResult r = runSandbox({kData + file, "--headless", "--quiet", "--out",
                                      testOutDir("bad_" + file)},
                                     60);
    CHECK_MESSAGE(r.exitCode == kExitBadInput, file << ": " << r.err);
    CHECK_MESSAGE(r.err.find(expected) != std::string::npos, file << ": " << r.err);
    CHECK_MESSAGE(r.err.find(file) != std::string::npos, "the error names the file: " << r.err);
}

}  // namespace

TEST_CASE("syntax error names file, line and column") {
    const std::string e = loadError("syntax_error.json");
    CHECK(e.find("syntax_error.json:4:") != std::string::npos);
    CHECK(e.find("syntax error") != std::string::npos);
    checkExit2("syntax_error.json", "syntax error");
}

TEST_CASE("unknown top-level field is named with the valid ones") {
    const std::string e = loadError("unknown_field.json");
    CHECK(e.find("unknown field 'duraton'") != std::string::npos);
    CHECK(e.find("'duration'") != std::string::npos);  // listed as valid
    CHECK(e.find("'frameRate'") != std::string::npos);
    checkExit2("unknown_field.json", "unknown field 'duraton'");
}

TEST_CASE("unknown nested field is named with its section") {
    const std::string e = loadError("unknown_nested_field.json");
    CHECK(e.find("output.snapshotEvery") != std::string::npos);
    CHECK(e.find("'snapshotsEvery'") != std::string::npos);
    checkExit2("unknown_nested_field.json", "unknown field 'snapshotEvery'");
}

TEST_CASE("unknown method or mode lists the valid names") {
    const std::string e = loadError("unknown_output_mode.json");
    CHECK(e.find("output.mp4") != std::string::npos);
    CHECK(e.find("'sometimes'") != std::string::npos);
    CHECK(e.find("'auto', 'off'") != std::string::npos);
    checkExit2("unknown_output_mode.json", "unknown value 'sometimes'");
#if MN_HAVE_SPH
    const std::string m = loadError("unknown_method.json");
    CHECK(m.find("solver.method") != std::string::npos);
    CHECK(m.find("'sphh'") != std::string::npos);
    CHECK(m.find("'dfsph'") != std::string::npos);
    checkExit2("unknown_method.json", "'sphh'");
#endif
}

TEST_CASE("impossible value names the field and its range") {
    const std::string e = loadError("impossible_value.json");
    CHECK(e.find("frameRate") != std::string::npos);
    CHECK(e.find("out of range") != std::string::npos);
    checkExit2("impossible_value.json", "frameRate");
#if MN_HAVE_SPH
    const std::string s = loadError("impossible_spacing.json");
    CHECK(s.find("spacing") != std::string::npos);
    checkExit2("impossible_spacing.json", "spacing");
#endif
}

TEST_CASE("more particles than memory allows is refused before allocation") {
#if MN_HAVE_SPH
    const std::string e = loadError("too_many_particles.json");
    CHECK(e.find("more particles than memory allows") != std::string::npos);
    CHECK(e.find("spacing") != std::string::npos);
    checkExit2("too_many_particles.json", "more particles than memory allows");
#endif
    // The budget is a command-line setting too: a tiny one refuses a shipped scene.
    AppOptions o;
    o.memoryLimitMiB = 1.0;
    const std::string path = std::string(MN_SOURCE_DIR) + "/scenes/default.json";
    if (std::filesystem::exists(path)) {
        std::string err;
        try {
            loadScene(path, &o);
        } catch (const ConfigError& ex) {
            err = ex.what();
        }
#if MN_HAVE_SPH
        CHECK(err.find("more particles than memory allows") != std::string::npos);
        CHECK(err.find("--memory-limit") != std::string::npos);
#endif
    }
}

TEST_CASE("a scene that is not an object, or missing, is refused") {
    CHECK(loadError("not_an_object.json").find("object") != std::string::npos);
    CHECK(loadError("no_such_file.json").find("no_such_file.json") != std::string::npos);
    const ChildResult r = runSandbox({kData + "no_such_file.json", "--headless", "--quiet"}, 30);
    CHECK(r.exitCode == kExitBadInput);
}

TEST_CASE("bad command-line arguments exit with 2") {
    CHECK(runSandbox({"--threads", "-3"}, 30).exitCode == kExitBadInput);
    CHECK(runSandbox({"--no-such-option"}, 30).exitCode == kExitBadInput);
    CHECK(runSandbox({"--headless", "--window"}, 30).exitCode == kExitBadInput);
    const ChildResult help = runSandbox({"--help"}, 30);
    CHECK(help.exitCode == kExitOk);
    CHECK(help.out.find("--headless") != std::string::npos);
}

TEST_CASE("window mode without a display is a device error") {
    const ChildResult w =
        runSandbox({std::string(MN_SOURCE_DIR) + "/scenes/default.json", "--window"}, 30);
    CHECK(w.exitCode == kExitDeviceOrOutput);
    CHECK(w.err.find("no display") != std::string::npos);
}
