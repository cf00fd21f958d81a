#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "minnaert/engine/Trace.h"

using namespace mn;

TEST_CASE("trace: a full lane drops and counts events, never crashes") {
    Trace::Config cfg;
    cfg.eventsPerThread = 10;
    cfg.maxThreads = 2;
    Trace trace(cfg);
    for (int i = 0; i < 25; ++i) {
        MN_TRACE_ZONE(&trace, "z");
    }
#if MN_TRACE_ENABLED
    CHECK(trace.recordedEvents() == 10);
    CHECK(trace.droppedEvents() == 15);
#endif
    trace.clear();
    CHECK(trace.recordedEvents() == 0);
}

TEST_CASE("trace: a disabled trace records nothing") {
    Trace trace;
    trace.setEnabled(false);
    { MN_TRACE_ZONE(&trace, "z"); }
    CHECK(trace.recordedEvents() == 0);
}

TEST_CASE("trace: threads record at once into their own lanes, with names, nothing lost") {
    Trace trace;
    constexpr int kThreads = 4, kZones = 5000;
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
        threads.emplace_back([&trace, t] {
            trace.setThreadName("worker " + std::to_string(t));
            for (int i = 0; i < kZones; ++i) {
                MN_TRACE_ZONE(&trace, "work");
            }
        });
    for (auto& th : threads) th.join();
    std::ostringstream out;
    trace.writeChromeJson(out);
    const auto j = nlohmann::json::parse(out.str());
    std::set<std::string> names;
    int zones = 0;
    for (const auto& e : j["traceEvents"]) {
        if (e["ph"] == "M") names.insert(e["args"]["name"].get<std::string>());
        if (e["ph"] == "X") ++zones;
    }
#if MN_TRACE_ENABLED
    CHECK(zones == kThreads * kZones);
#endif
    CHECK(names.count("worker 3") == 1);
    CHECK(trace.laneCount() == kThreads);
}

TEST_CASE("trace: a lane named from a string literal without copying; unnamed lanes are main or worker N") {
    Trace::Config cfg;
    cfg.eventsPerThread = 64;
    cfg.maxThreads = 4;
    Trace trace(cfg);
    std::thread audio([&trace] {
        for (int i = 0; i < 3; ++i) {
            trace.setThreadNameStatic("audio");  // every callback: cheap, no allocation
            MN_TRACE_ZONE(&trace, "audio.callback");
        }
    });
    audio.join();
    std::thread plain([&trace] { MN_TRACE_ZONE(&trace, "work"); });
    plain.join();
    std::thread renamed([&trace] {
        trace.setThreadNameStatic("first");
        trace.setThreadName("second");  // the name set last wins
        MN_TRACE_ZONE(&trace, "work");
    });
    renamed.join();
    std::ostringstream out;
    trace.writeChromeJson(out);
    const auto j = nlohmann::json::parse(out.str());
    std::map<int, std::string> lanes;
    std::map<int, int> zones;
    for (const auto& e : j["traceEvents"]) {
        if (e["ph"] == "M") {
            CHECK(e["name"] == "thread_name");
            lanes[e["tid"].get<int>()] = e["args"]["name"].get<std::string>();
        }
        if (e["ph"] == "X") ++zones[e["tid"].get<int>()];
    }
    REQUIRE(lanes.size() == 3);
    CHECK(lanes[0] == "audio");
    CHECK(lanes[1] == "worker 1");  // a thread other than the trace's maker
    CHECK(lanes[2] == "second");
#if MN_TRACE_ENABLED
    CHECK(zones[0] == 3);
#endif
}

TEST_CASE("trace: the thread that made the trace is main; drained lanes never fill; a TraceFile keeps every event") {
    Trace::Config cfg;
    cfg.eventsPerThread = 10;
    cfg.maxThreads = 4;
    Trace trace(cfg);
    const std::string path = (std::filesystem::temp_directory_path() / "mn_test_trace_stream.json").string();
    std::remove(path.c_str());
    {
        TraceFile file(trace, path);
        REQUIRE(file.ok());
        std::thread worker([&trace] {
            for (int i = 0; i < 8; ++i) {
                MN_TRACE_ZONE(&trace, "w");
            }
        });
        worker.join();
        for (int round = 0; round < 20; ++round) {  // 20 x 8 events through a 10-event ring
            for (int i = 0; i < 8; ++i) {
                MN_TRACE_ZONE(&trace, "z");
            }
            CHECK(file.drain());
        }
        CHECK_FALSE(std::ifstream(path).good());  // only the temporary file until finish()
        REQUIRE(file.finish());
    }
    const auto j = nlohmann::json::parse(std::ifstream(path));
    std::map<int, std::string> lanes;
    int zones = 0;
    for (const auto& e : j["traceEvents"]) {
        if (e["ph"] == "M") lanes[e["tid"].get<int>()] = e["args"]["name"].get<std::string>();
        if (e["ph"] == "X") ++zones;
    }
#if MN_TRACE_ENABLED
    CHECK(zones == 20 * 8 + 8);
    CHECK(j["otherData"]["droppedEvents"] == 0);
    CHECK(trace.droppedEvents() == 0);
    REQUIRE(lanes.size() == 2);
    CHECK(lanes[0] == "worker 1");
    CHECK(lanes[1] == "main");
#endif
    std::remove(path.c_str());
}

TEST_CASE("trace: a TraceFile that is not finished leaves no file behind") {
    Trace trace;
    const std::string path = (std::filesystem::temp_directory_path() / "mn_test_trace_abandoned.json").string();
    {
        TraceFile file(trace, path);
        { MN_TRACE_ZONE(&trace, "z"); }
        file.drain();
    }
    CHECK_FALSE(std::ifstream(path).good());
    CHECK_FALSE(std::ifstream(path + ".tmp").good());
}
