#include <doctest/doctest.h>

#include <atomic>
#include <string>
#include <thread>

#include "minnaert/engine/Engine.h"

using namespace mn;

namespace {
SystemDesc sys(std::string name, std::vector<std::string> reads, std::vector<std::string> writes) {
    return SystemDesc{std::move(name), std::move(reads), std::move(writes), [](SystemContext&) {}};
}
JobGraph graphWith(std::initializer_list<const char*> resources) {
    JobGraph g;
    for (const char* r : resources) g.declareResource(r);
    return g;
}
}  // namespace

TEST_CASE("job graph: a reader runs after the last writer") {
    JobGraph g = graphWith({"position", "density"});
    g.add(sys("grid", {"position"}, {}));
    g.add(sys("integrate", {}, {"position"}));
    g.add(sys("density", {"position"}, {"density"}));
    g.build();
    CHECK(g.hasEdge("grid", "integrate"));      // writer after earlier reader
    CHECK(g.hasEdge("integrate", "density"));   // reader after writer
    CHECK_FALSE(g.hasEdge("grid", "density"));  // two readers: no edge
    CHECK(g.edges().size() == 2);
}

TEST_CASE("job graph: readers of the same resource are concurrent") {
    JobGraph g = graphWith({"a", "b", "c"});
    g.add(sys("w", {}, {"a"}));
    g.add(sys("r1", {"a"}, {"b"}));
    g.add(sys("r2", {"a"}, {"c"}));
    g.build();
    CHECK(g.hasEdge("w", "r1"));
    CHECK(g.hasEdge("w", "r2"));
    CHECK_FALSE(g.hasEdge("r1", "r2"));
    CHECK_FALSE(g.hasEdge("r2", "r1"));
}

TEST_CASE("job graph: a writer waits for every reader since the previous writer") {
    JobGraph g = graphWith({"a", "x", "y"});
    g.add(sys("w1", {}, {"a"}));
    g.add(sys("r1", {"a"}, {"x"}));
    g.add(sys("r2", {"a"}, {"y"}));
    g.add(sys("w2", {}, {"a"}));
    g.add(sys("r3", {"a", "x"}, {}));
    g.build();
    CHECK(g.hasEdge("w1", "w2"));
    CHECK(g.hasEdge("r1", "w2"));
    CHECK(g.hasEdge("r2", "w2"));
    CHECK(g.hasEdge("w2", "r3"));
    CHECK(g.hasEdge("r1", "r3"));  // r3 reads x written by r1
    CHECK_FALSE(g.hasEdge("w1", "r3"));
    CHECK(g.predecessors(static_cast<std::size_t>(g.indexOf("w2"))).size() == 3);
}

TEST_CASE("job graph: independent systems have no edges") {
    JobGraph g = graphWith({"a", "b"});
    g.add(sys("s1", {}, {"a"}));
    g.add(sys("s2", {}, {"b"}));
    g.build();
    CHECK(g.edges().empty());
}

TEST_CASE("job graph: bad declarations are reported with the systems' names") {
    SUBCASE("undeclared resource") {
        JobGraph g = graphWith({"a"});
        g.add(sys("density", {"a", "velocty"}, {}));
        CHECK_THROWS_WITH_AS(g.build(), doctest::Contains("'density' uses undeclared resource 'velocty'"),
                             JobGraphError);
    }
    SUBCASE("duplicate system names") {
        JobGraph g = graphWith({"a"});
        g.add(sys("forces", {}, {"a"}));
        g.add(sys("forces", {"a"}, {}));
        CHECK_THROWS_WITH_AS(g.build(), doctest::Contains("both named 'forces'"), JobGraphError);
    }
    SUBCASE("a resource both read and written by one system") {
        JobGraph g = graphWith({"a"});
        g.add(sys("integrate", {"a"}, {"a"}));
        CHECK_THROWS_WITH_AS(g.build(), doctest::Contains("'integrate' names resource 'a' more than once"),
                             JobGraphError);
    }
    SUBCASE("a system that declares nothing") {
        JobGraph g = graphWith({"a"});
        g.add(sys("idle", {}, {}));
        CHECK_THROWS_WITH_AS(g.build(), doctest::Contains("'idle' declares no reads and no writes"),
                             JobGraphError);
    }
}

TEST_CASE("job graph: text and DOT output name systems and resources") {
    JobGraph g = graphWith({"position"});
    g.add(sys("integrate", {}, {"position"}));
    g.add(sys("grid", {"position"}, {}));
    g.build();
    const std::string dot = g.toDot();
    CHECK(dot.find("digraph") != std::string::npos);
    CHECK(dot.find("n0 -> n1 [label=\"position\"]") != std::string::npos);
    CHECK(g.toText().find("depends on: integrate (position)") != std::string::npos);
}

TEST_CASE("job graph: runs respect edges and readers overlap on a TBB job system") {
    TbbJobSystem jobs(2);
    Engine engine(jobs);
    struct M : Module {
        std::atomic<int> order{0};
        int wSeen = -1, rSeen = -1;
        std::atomic<int> inside{0}, maxInside{0};
        const char* name() const override { return "test"; }
        void registerWith(Registry& r) override {
            r.declareResource("a");
            r.declareResource("b");
            r.declareResource("c");
            r.addSystem(Phase::Step, {"w", {}, {"a"}, [this](SystemContext&) { wSeen = order++; }});
            auto reader = [this](SystemContext&) {
                const int now = ++inside;
                int m = maxInside.load();
                while (now > m && !maxInside.compare_exchange_weak(m, now)) {}
                // Give the other reader time to start while this one is inside (up to 1 s: a
                // loaded machine may take long to wake the second worker; the wait ends as
                // soon as both have been inside once).
                const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
                while (std::chrono::steady_clock::now() < until && maxInside.load() < 2) std::this_thread::yield();
                --inside;
                rSeen = std::max(rSeen, order++);
            };
            r.addSystem(Phase::Step, {"r1", {"a"}, {"b"}, reader});
            r.addSystem(Phase::Step, {"r2", {"a"}, {"c"}, reader});
        }
    };
    M& m = engine.emplaceModule<M>();
    engine.build();
    for (int i = 0; i < 5; ++i) engine.step(0.001);
    CHECK(m.order.load() == 15);
    CHECK(m.maxInside.load() == 2);  // r1 and r2 ran at the same time
    CHECK(engine.stepCount() == 5);
    CHECK(engine.time() == doctest::Approx(0.005));
    // Always-on timings: one entry per system, five runs each.
    REQUIRE(engine.timings().entries().size() == 3);
    for (const auto& e : engine.timings().entries()) CHECK(e.runs == 5);
}
