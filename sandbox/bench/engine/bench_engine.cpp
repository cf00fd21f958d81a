// Engine overheads: per job-graph node, per parallelFor chunk, ring throughput
// (single items and bulk), one trace zone. Prints figures and writes CSV.
//   bench_engine [--csv PATH] [--quick]
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "minnaert/engine/Engine.h"
#include "minnaert/engine/Ring.h"

using namespace mn;
using Clock = std::chrono::steady_clock;

namespace {
double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Row {
    std::string name;
    unsigned threads;
    double value;
    std::string unit;
};

// ns per node of a graph of `nodes` independent trivial systems.
double graphNodeNs(JobSystem& jobs, int nodes, int reps) {
    Engine engine(jobs);
    struct M : Module {
        int nodes;
        explicit M(int n) : nodes(n) {}
        const char* name() const override { return "bench"; }
        void registerWith(Registry& r) override {
            for (int i = 0; i < nodes; ++i) {
                // (appends, not "r" + to_string: GCC 12 warns falsely on that, PR 105329)
                std::string res = "r", sys = "s";
                res += std::to_string(i);
                sys += std::to_string(i);
                r.declareResource(res);
                r.addSystem(Phase::Step, {sys, {}, {res}, [](SystemContext&) {}});
            }
        }
    };
    engine.emplaceModule<M>(nodes);
    engine.build();
    engine.trace().setEnabled(false);
    engine.step(0);  // builds the executor
    const auto t0 = Clock::now();
    for (int i = 0; i < reps; ++i) engine.step(0);
    return secondsSince(t0) * 1e9 / (double(reps) * nodes);
}

// ns per chunk of a parallelFor with empty chunks.
double chunkNs(JobSystem& jobs, std::size_t chunks, int reps) {
    volatile std::size_t sink = 0;
    const auto t0 = Clock::now();
    for (int i = 0; i < reps; ++i)
        jobs.parallelFor("empty", chunks, 1, [&](IndexRange r, unsigned) { sink = sink + r.begin; });
    return secondsSince(t0) * 1e9 / (double(reps) * double(chunks));
}

struct Item {
    std::uint64_t a, b;
};

double ringItemsPerSecond(std::size_t batch, std::uint64_t items) {
    SpscRing<Item> ring(4096);
    const auto t0 = Clock::now();
    std::thread producer([&] {
        std::vector<Item> buf(batch);
        std::uint64_t sent = 0;
        while (sent < items) {
            const std::size_t n = std::min<std::uint64_t>(batch, items - sent);
            for (std::size_t k = 0; k < n; ++k) buf[k] = Item{sent + k, 0};
            std::size_t done = 0;
            while (done < n) done += ring.push(std::span<const Item>(buf.data() + done, n - done));
            sent += n;
        }
    });
    std::vector<Item> out(batch);
    std::uint64_t got = 0, errors = 0;
    while (got < items) {
        const std::size_t n = ring.pop(std::span<Item>(out.data(), batch));
        for (std::size_t k = 0; k < n; ++k) errors += out[k].a != got + k;
        got += n;
    }
    producer.join();
    const double s = secondsSince(t0);
    if (errors) std::fprintf(stderr, "ring: %llu items out of order\n", (unsigned long long)errors);
    return double(items) / s;
}

double traceZoneNs(int zones) {
    Trace::Config cfg;
    cfg.eventsPerThread = static_cast<std::size_t>(zones) + 16;
    cfg.maxThreads = 4;
    Trace trace(cfg);
    const auto t0 = Clock::now();
    for (int i = 0; i < zones; ++i) {
        MN_TRACE_ZONE(&trace, "zone");
    }
    return secondsSince(t0) * 1e9 / zones;
}
}  // namespace

int main(int argc, char** argv) {
    std::string csv = "out/bench/engine.csv";
    bool quick = false;
    CLI::App app{"bench_engine: job-graph node, parallelFor chunk, ring and trace-zone overheads"};
    app.add_option("--csv", csv, "CSV output");
    app.add_flag("--quick", quick, "fewer repetitions");
    CLI11_PARSE(app, argc, argv);
    const int reps = quick ? 200 : 5000;
    std::vector<Row> rows;
    for (unsigned threads : {1u, 2u}) {
        auto jobs = makeJobSystem(threads);
        rows.push_back({"graph node overhead (64 independent nodes)", threads, graphNodeNs(*jobs, 64, reps / 5), "ns/node"});
        rows.push_back({"parallelFor chunk overhead (1024 empty chunks)", threads, chunkNs(*jobs, 1024, reps / 5), "ns/chunk"});
    }
    const std::uint64_t items = quick ? 2'000'000 : 50'000'000;
    rows.push_back({"ring throughput, single items", 2, ringItemsPerSecond(1, items), "items/s"});
    rows.push_back({"ring throughput, bulk of 64", 2, ringItemsPerSecond(64, items), "items/s"});
    rows.push_back({"trace zone (record one zone)", 1, traceZoneNs(quick ? 100000 : 2000000), "ns/zone"});

    std::printf("%-50s %8s %14s  %s\n", "figure", "threads", "value", "unit");
    for (const Row& r : rows) std::printf("%-50s %8u %14.4g  %s\n", r.name.c_str(), r.threads, r.value, r.unit.c_str());
#if !MN_TRACE_ENABLED
    std::printf("(tracing compiled out: MN_TRACE=OFF)\n");
#endif
    std::error_code ec;
    if (auto dir = std::filesystem::path(csv).parent_path(); !dir.empty()) std::filesystem::create_directories(dir, ec);
    std::ofstream f(csv);
    if (!f) {
        std::fprintf(stderr, "bench_engine: cannot write %s\n", csv.c_str());
        return 1;
    }
    f << "figure,threads,value,unit\n";
    for (const Row& r : rows) f << '"' << r.name << "\"," << r.threads << ',' << r.value << ',' << r.unit << '\n';
    std::printf("wrote %s\n", csv.c_str());
    return 0;
}
