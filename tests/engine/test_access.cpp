// Declared access: a system that touches a column it did not declare fails with
// its name (minnaert/engine/Access.h).
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "minnaert/engine/Engine.h"

using namespace mn;

namespace {
// An engine with a table "t" of 64 rows and columns "a", "b"; one step system.
struct OneSystem {
    std::unique_ptr<JobSystem> jobs;
    std::unique_ptr<Engine> engine;
    struct M final : Module {
        SystemDesc desc;
        const char* name() const override { return "test"; }
        void registerWith(Registry& r) override {
            Table& t = r.world().addTable("t");
            t.addColumn<float>("a");
            t.addColumn<float>("b");
            t.add(64);
            for (const char* n : {"t", "t.a", "t.b"}) r.declareResource(n);
            r.addSystem(Phase::Step, desc);
        }
    };
    OneSystem(unsigned threads, std::vector<std::string> reads, std::vector<std::string> writes,
              std::function<void(SystemContext&, Table&)> body) {
        jobs = makeJobSystem(threads);
        engine = std::make_unique<Engine>(*jobs);
        auto m = std::make_unique<M>();
        Engine* e = engine.get();
        m->desc = {"test.system", std::move(reads), std::move(writes),
                   [body, e](SystemContext& c) { body(c, e->world().table("t")); }};
        engine->addModule(std::move(m));
        engine->build();
    }
};
std::string failure(OneSystem& s) {
    try {
        s.engine->step(0.01);
    } catch (const AccessError& e) {
        return e.what();
    }
    return "";
}
void touchB(SystemContext&, Table& t) { t.column<float>("b")[0] = 1.0f; }
}  // namespace

TEST_CASE("access: the test executables run with declared access checked") { CHECK(access::checking()); }

TEST_CASE("access: an undeclared column fails with the system's and the column's names") {
    OneSystem s(1, {"t", "t.a"}, {}, touchB);
    const std::string m = failure(s);
    CHECK(m.find("system 'test.system'") != std::string::npos);
    CHECK(m.find("'t.b'") != std::string::npos);
}

TEST_CASE("access: declared columns pass, in a parallelFor on worker threads too") {
    OneSystem s(2, {"t", "t.a"}, {"t.b"}, [](SystemContext& c, Table& t) {
        const Column<float> a = t.column<float>("a"), b = t.column<float>("b");
        c.jobs.parallelFor("test.loop", t.size(), 4, [&](IndexRange r, unsigned) {
            for (std::size_t i = r.begin; i < r.end; ++i) b[i] = a[i] + 1.0f;
        });
    });
    CHECK(failure(s).empty());
    CHECK(s.engine->world().table("t").column<float>("b")[63] == 1.0f);
}

TEST_CASE("access: the chunks of a parallelFor on worker threads run as the calling system") {
    std::vector<const SystemDesc*> seen(16, nullptr);
    std::vector<std::thread::id> threads(16);
    OneSystem s(2, {"t"}, {}, [&](SystemContext& c, Table& t) {
        // 16 chunks that take a while: TBB hands some to the other thread.
        c.jobs.parallelFor("test.loop", t.size(), 4, [&](IndexRange r, unsigned) {
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
            seen[r.begin / 4] = access::current();
            threads[r.begin / 4] = std::this_thread::get_id();
        });
    });
    CHECK(failure(s).empty());
    for (const SystemDesc* d : seen) {
        REQUIRE(d != nullptr);
        CHECK(d->name == "test.system");
    }
    std::sort(threads.begin(), threads.end());
    MESSAGE("chunks ran on " << std::unique(threads.begin(), threads.end()) - threads.begin() << " threads");
    CHECK(access::current() == nullptr);  // the host thread, after the step
}

TEST_CASE("access: an undeclared column inside a parallelFor chunk fails") {
    OneSystem s(2, {"t", "t.a"}, {}, [](SystemContext& c, Table& t) {
        const Column<float> b = t.column<float>("b");
        c.jobs.parallelFor("test.loop", t.size(), 4, [&](IndexRange r, unsigned) { b[r.begin] = 2.0f; });
    });
    CHECK(failure(s).find("system 'test.system' touched column 't.b'") != std::string::npos);
}

TEST_CASE("access: a column needs its table declared and writing the table covers every column") {
    OneSystem noTable(1, {"t.b"}, {}, touchB);
    CHECK(failure(noTable).find("its table 't'") != std::string::npos);
    OneSystem owner(1, {}, {"t"}, touchB);
    CHECK(failure(owner).empty());
}

TEST_CASE("access: adding, removing or reordering rows needs the table in the writes") {
    OneSystem reader(1, {"t", "t.a", "t.b"}, {}, [](SystemContext&, Table& t) { t.removeRow(0); });
    const std::string m = failure(reader);
    CHECK(m.find("system 'test.system' changed the rows of table 't'") != std::string::npos);
    OneSystem adder(1, {"t"}, {"t.a"}, [](SystemContext&, Table& t) { t.add(1); });
    CHECK(failure(adder).find("'test.system'") != std::string::npos);
    OneSystem writer(1, {}, {"t"}, [](SystemContext&, Table& t) { t.add(1); });
    CHECK(failure(writer).empty());
    CHECK(writer.engine->world().table("t").size() == 65);
}

TEST_CASE("access: host code outside a system, or with checking off, is not checked") {
    OneSystem s(1, {"t", "t.a"}, {}, touchB);
    Table& t = s.engine->world().table("t");
    t.column<float>("b")[1] = 3.0f;  // between steps: no system runs
    t.add(1);
    CHECK(t.size() == 65);
    access::setChecking(false);
    const std::string m = failure(s);
    access::setChecking(true);
    CHECK(m.empty());
    CHECK_FALSE(failure(s).empty());
}

TEST_CASE("access: a system extended by another module may touch what was added") {
    JobGraph g;
    for (const char* n : {"x", "y", "z"}) g.declareResource(n);
    g.add({"s", {"x", "z"}, {}, [](SystemContext&) {}});
    g.extend("s", {"y"}, {"z"});
    CHECK(g.system(0).reads == std::vector<std::string>{"x", "y"});
    CHECK(g.system(0).writes == std::vector<std::string>{"z"});
    CHECK_THROWS_AS(g.extend("nobody", {"x"}, {}), JobGraphError);
}
