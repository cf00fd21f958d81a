#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include "minnaert/engine/JobGraph.h"
#include "minnaert/engine/JobSystem.h"
#include "minnaert/engine/Module.h"
#include "minnaert/engine/StepTimings.h"
#include "minnaert/engine/Storage.h"

using namespace mn;

TEST_CASE("parallelFor visits each index exactly once, for many sizes and grains") {
    TbbJobSystem tbb2(2);
    SerialJobSystem serial;
    for (JobSystem* jobs : {static_cast<JobSystem*>(&tbb2), static_cast<JobSystem*>(&serial)}) {
        for (std::size_t n : {0u, 1u, 2u, 7u, 64u, 1000u, 4097u, 100000u}) {
            for (std::size_t grain : {1u, 3u, 64u, 1000u, 1u << 20}) {
                std::vector<std::atomic<int>> hits(n);
                std::atomic<std::size_t> chunks{0};
                jobs->parallelFor("visit", n, grain, [&](IndexRange r, unsigned worker) {
                    CHECK(worker < jobs->threadCount());
                    CHECK(r.size() <= grain);
                    CHECK(r.begin % grain == 0);  // chunk boundaries depend on grain only
                    ++chunks;
                    for (std::size_t i = r.begin; i < r.end; ++i) hits[i]++;
                });
                std::size_t bad = 0;
                for (auto& h : hits) bad += h.load() != 1;
                CHECK_MESSAGE(bad == 0, "n=" << n << " grain=" << grain);
                CHECK(chunks.load() == JobSystem::chunkCount(n, grain));
            }
        }
    }
}

TEST_CASE("parallelFor rejects a zero grain") {
    SerialJobSystem serial;
    CHECK_THROWS_AS(serial.parallelFor("x", 10, 0, [](IndexRange, unsigned) {}), std::invalid_argument);
}

TEST_CASE("a floating-point reduction gives the same bits on 1 and N threads") {
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> u(-1e3f, 1e3f);
    std::vector<float> x(250000);
    for (float& v : x) v = u(rng) * std::exp(u(rng) * 0.01f);
    auto sum = [&](JobSystem& jobs) {
        return parallelReduce(
            jobs, "sum", x.size(), 1024, 0.0f,
            [&](IndexRange r) {
                float s = 0;
                for (std::size_t i = r.begin; i < r.end; ++i) s += x[i];
                return s;
            },
            [](float a, float b) { return a + b; });
    };
    SerialJobSystem serial;
    const float s1 = sum(serial);
    for (unsigned t : {2u, 3u, 8u}) {
        TbbJobSystem jobs(t);
        for (int rep = 0; rep < 5; ++rep) CHECK(sum(jobs) == s1);
    }
    // And the sum is right (against a double-precision reference).
    double ref = 0;
    for (float v : x) ref += v;
    CHECK(s1 == doctest::Approx(ref).epsilon(1e-3));
}

TEST_CASE("nested parallelFor inside a parallelFor completes") {
    TbbJobSystem jobs(2);
    std::atomic<long> total{0};
    jobs.parallelFor("outer", 8, 1, [&](IndexRange, unsigned) {
        jobs.parallelFor("inner", 1000, 100, [&](IndexRange r, unsigned) { total += long(r.size()); });
    });
    CHECK(total.load() == 8000);
}

TEST_CASE("a parallelFor inside a job-graph node shares its chunks with every thread") {
    // Each chunk spins ~0.5 ms, so with two threads the second one always takes some:
    // the graph's nodes must run in the job system's own arena (they once ran in
    // another, and one thread did all the work of an engine step).
    TbbJobSystem jobs(2);
    JobGraph graph;
    std::atomic<unsigned> seen{0};
    graph.declareResource("work");
    graph.add({"spin", {}, {"work"}, [&](SystemContext&) {
                   jobs.parallelFor("spin.chunks", 32, 1, [&](IndexRange, unsigned worker) {
                       const auto t0 = std::chrono::steady_clock::now();
                       while (std::chrono::steady_clock::now() - t0 < std::chrono::microseconds(500)) {
                       }
                       seen |= 1u << worker;
                   });
               }});
    StepTimings timings;
    World world;
    SystemContext ctx{jobs, world, nullptr, timings};
    graph.setContext(&ctx);
    graph.build();
    // At least 3 runs; more (up to 2 s) while a loaded machine keeps the second worker asleep.
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    int runs = 0;
    while (runs < 3 || (seen.load() != 3u && std::chrono::steady_clock::now() < until)) {
        jobs.run(graph);
        ++runs;
    }
    MESSAGE(runs << " runs");
    CHECK(seen.load() == 3u);  // workers 0 and 1 both ran chunks
}
