// Fuzzing the sandbox's inputs: mutations of every shipped scene and
// of the command line, each run as a child process under a time limit. Every
// run must end in time with an exit code in {0, 2, 3, 4} (never a hang, a
// crash or a signal) and, when it refuses the input, say why on stderr.
//
// Deterministic: the mutations come from a fixed seed (MN_FUZZ_SEED overrides
// it, MN_FUZZ_PER_SCENE sets how many mutations per scene, default 40). A
// failing input is kept in the test's output folder and named in the failure.
// About 350 --check runs and 16 short headless runs: ~2 minutes on 2 cores.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ChildProcess.h"
#include "OutputChecks.h"

using namespace mn::test;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kScenes = std::string(MN_SOURCE_DIR) + "/scenes";

unsigned envOr(const char* name, unsigned fallback) {
    const char* v = std::getenv(name);
    return v && *v ? unsigned(std::strtoul(v, nullptr, 10)) : fallback;
}

// Raw JSON texts for a number's place: beyond double, denormal, negative zero,
// whole numbers beyond int, non-JSON words, wrong types.
const std::vector<std::string> kRawValues = {
    "1e400", "-1e400", "1e-320", "1e-9", "-0.0", "0", "-1", "1e308", "1e19", "18446744073709551616",
    "1000000000.0", "2.5", "1e6", "1e-45", "3.4e39", "NaN", "Infinity", "\"1\"", "\"\"", "null", "true",
    "[]", "{}", "[1, 2]", "[1e400, 0, 0]", "[0, 0]", "[0, -1e-310, 0]", "\"..\"", "\".\"", "\"a/b\""};

struct Leaf {
    json::json_pointer ptr;
};

void collectLeaves(const json& j, const json::json_pointer& at, std::vector<Leaf>& out, std::vector<json::json_pointer>& nodes) {
    nodes.push_back(at);
    if (j.is_object()) {
        for (auto it = j.begin(); it != j.end(); ++it) collectLeaves(it.value(), at / it.key(), out, nodes);
    } else if (j.is_array()) {
        for (std::size_t i = 0; i < j.size(); ++i) collectLeaves(j[i], at / i, out, nodes);
    } else {
        out.push_back({at});
    }
}

// One mutation of a scene as text.
std::string mutate(const json& scene, std::mt19937& rng, std::string* what) {
    std::vector<Leaf> leaves;
    std::vector<json::json_pointer> nodes;
    collectLeaves(scene, json::json_pointer(), leaves, nodes);
    auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
    json j = scene;
    const int kind = int(pick(10));
    const std::string marker = "\"@@FUZZ@@\"";
    switch (kind) {
        case 0: case 1: case 2: case 3: {  // a leaf gets a raw value
            const Leaf& l = leaves[pick(leaves.size())];
            const std::string raw = kRawValues[pick(kRawValues.size())];
            j[l.ptr] = "@@FUZZ@@";
            *what = l.ptr.to_string() + " = " + raw;
            std::string text = j.dump(2);
            text.replace(text.find(marker), marker.size(), raw);
            return text;
        }
        case 4: {  // a number scaled by a power of ten
            const Leaf& l = leaves[pick(leaves.size())];
            if (j[l.ptr].is_number()) {
                const double f = std::pow(10.0, double(int(pick(13)) - 6));
                j[l.ptr] = j[l.ptr].get<double>() * f;
                *what = l.ptr.to_string() + " x " + std::to_string(f);
                return j.dump(2);
            }
            *what = "unchanged";
            return j.dump(2);
        }
        case 5: {  // a key removed
            const json::json_pointer p = nodes[pick(nodes.size())];
            if (!p.empty()) {
                j[p.parent_pointer()].is_object() ? void(j[p.parent_pointer()].erase(p.back()))
                                                  : void(j[p.parent_pointer()].erase(std::stoul(p.back())));
            }
            *what = "removed " + p.to_string();
            return j.dump(2);
        }
        case 6: {  // a node replaced by another node of the scene
            const json::json_pointer a = nodes[pick(nodes.size())], b = nodes[pick(nodes.size())];
            if (!a.empty()) j[a] = scene[b];
            *what = a.to_string() + " = " + b.to_string();
            return j.dump(2);
        }
        case 7: {  // the text truncated
            const std::string text = scene.dump(2);
            const std::size_t at = pick(text.size());
            *what = "truncated at " + std::to_string(at);
            return text.substr(0, at);
        }
        case 8: {  // a byte changed
            std::string text = scene.dump(2);
            const std::size_t at = pick(text.size());
            const char c = "{}[],:\"0e-.\\\n\x01\xff"[pick(15)];
            text[at] = c;
            *what = "byte " + std::to_string(at) + " = " + std::to_string(int(static_cast<unsigned char>(c)));
            return text;
        }
        default: {  // an unknown key, or a section made huge (arrays of many blocks)
            if (pick(2) == 0) {
                j["fuzz" + std::to_string(pick(100))] = 1;
                *what = "unknown key";
            } else if (j.contains("fluid") && j["fluid"].is_array() && !j["fluid"].empty()) {
                const json block = j["fluid"][0];
                for (int i = 0; i < 50; ++i) j["fluid"].push_back(block);
                *what = "51 copies of fluid[0]";
            } else {
                *what = "unchanged";
            }
            return j.dump(2);
        }
    }
}

bool allowedExit(int code) { return code == 0 || code == 2 || code == 3 || code == 4; }

std::vector<fs::path> shippedScenes() {
    std::vector<fs::path> s;
    for (const auto& e : fs::directory_iterator(kScenes))
        if (e.path().extension() == ".json") s.push_back(e.path());
    std::sort(s.begin(), s.end());
    return s;
}

}  // namespace

TEST_CASE("fuzz: mutated shipped scenes load or are refused in time, with exit 0/2/3/4, never a hang or a crash") {
    const unsigned seed = envOr("MN_FUZZ_SEED", 21);
    const unsigned perScene = envOr("MN_FUZZ_PER_SCENE", 40);
    const std::string dir = testOutDir("fuzz");
    std::mt19937 rng(seed);
    int runs = 0, refused = 0, loaded = 0, shortRuns = 0;
    for (const fs::path& scenePath : shippedScenes()) {
        const json scene = readJsonFile(scenePath.string());
        int shortRunsHere = 0;
        for (unsigned m = 0; m < perScene; ++m) {
            std::string what;
            const std::string text = mutate(scene, rng, &what);
            const std::string file = dir + "/" + scenePath.stem().string() + "_" + std::to_string(m) + ".json";
            std::ofstream(file, std::ios::binary) << text;
            const ChildResult r = runSandbox({file, "--check", "--memory-limit", "512"}, 15);
            ++runs;
            INFO(file << " (" << what << "): " << r.err);
            CHECK_FALSE(r.timedOut);
            CHECK(allowedExit(r.exitCode));
            if (r.exitCode != 0) {
                ++refused;
                CHECK(r.err.find("minnaert-sandbox:") != std::string::npos);
                CHECK(r.err.size() < 4000);  // a message, not a dump
                fs::remove(file);
                continue;
            }
            ++loaded;
            // Two short headless runs per scene of mutations that load: set-up and a few
            // steps under a time limit (a mutation may make a scene slow, never endless).
            if (shortRunsHere < 2 && what != "unchanged" && m % 3 == 0) {
                ++shortRunsHere;
                ++shortRuns;
                const std::string out = dir + "/run_" + std::to_string(m);
                const ChildResult s = runSandbox({file, "--headless", "--quiet", "-d", "0.04", "-j", "2",
                                                  "--frames-every", "0", "--snapshots-every", "0", "--no-audio",
                                                  "--no-mp4", "--memory-limit", "256", "--out", out},
                                                 90);
                INFO("run: " << s.err);
                CHECK_FALSE(s.timedOut);
                CHECK(allowedExit(s.exitCode));
                if (s.exitCode == 0 || s.exitCode == 3) CHECK_NOTHROW(readJsonFile(out + "/metrics.json"));
                fs::remove_all(out);
            }
            fs::remove(file);
        }
    }
    MESSAGE(runs << " mutations (seed " << seed << "): " << loaded << " loaded, " << refused << " refused; "
                 << shortRuns << " short runs");
    CHECK(refused > 0);
    CHECK(loaded > 0);
}

TEST_CASE("fuzz: command-line values end in time with exit 0 or 2") {
    const std::vector<std::string> options = {"--duration", "--threads", "--frame-rate", "--frames-every",
                                              "--snapshots-every", "--width", "--height", "--memory-limit",
                                              "--print-graph", "--out"};
    const std::vector<std::string> values = {"nan", "-nan", "inf", "-inf", "1e400", "-1", "0", "1e-320",
                                             "abc", "", "99999999999999999999", "0x10", "1e5", "--check"};
    int runs = 0;
    for (const std::string& o : options)
        for (const std::string& v : values) {
            const ChildResult r = runSandbox({kScenes + "/default.json", "--check", o, v}, 15);
            ++runs;
            INFO(o << " '" << v << "': " << r.err << r.out.substr(0, 200));
            CHECK_FALSE(r.timedOut);
            CHECK((r.exitCode == 0 || r.exitCode == 2));
        }
    MESSAGE(runs << " command lines");
}
