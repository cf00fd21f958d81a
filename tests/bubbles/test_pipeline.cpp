// The pipeline and the engine module: events with acoustics, scene keys,
// thread-count independence of the whole frame.
#include <doctest/doctest.h>

#include <random>
#include <thread>

#include "Synthetic.h"
#include "minnaert/bubbles/BubblePipeline.h"
#include "minnaert/bubbles/BubblesModule.h"
#include "minnaert/engine/Config.h"
#include "minnaert/engine/Engine.h"

using namespace mn;
using namespace mn::bubbles;

namespace {
constexpr float dx = 0.01f;
BubblesConfig config() {
    BubblesConfig c;
    applySpacing(c, dx);
    return c;
}
std::vector<Vec3f> ball(Vec3f c, float r) {
    std::vector<Vec3f> out;
    for (float z = -r; z <= r; z += dx)
        for (float y = -r; y <= r; y += dx)
            for (float x = -r; x <= r; x += dx)
                if (x * x + y * y + z * z <= r * r) out.push_back(c + Vec3f{x, y, z});
    return out;
}
// A pool with air balls at the given centres: air first (stable ids), then liquid lattice.
mnt::Particles scene(const std::vector<Vec3f>& air, float surface) {
    mnt::Particles p;
    for (Vec3f a : air) p.add(a, 1);
    for (int z = 0; z < 30; ++z)
        for (int y = 0; y < 40; ++y)
            for (int x = 0; x < 30; ++x) {
                const Vec3f q{(x + 0.5f) * dx, (y + 0.5f) * dx, (z + 0.5f) * dx};
                if (q.y >= surface) continue;
                bool nearAir = false;
                for (const Vec3f& a : air) nearAir = nearAir || lengthSquared(q - a) < 0.6f * dx * dx;
                if (!nearAir) p.add(q, 0);
            }
    return p;
}
}  // namespace

TEST_CASE("Pipeline: a rising bubble's created and popped events carry Minnaert acoustics") {
    BubblesConfig c = config();
    BubblePipeline pipe(c);
    std::vector<BubbleEvent> got;
    SerialJobSystem jobs;
    const auto b = ball({0.15f, 0.08f, 0.15f}, 0.025f);
    double t = 0;
    for (float y = 0; y < 0.3f; y += 0.01f, t += 1.0 / 60) {
        std::vector<Vec3f> air;
        for (Vec3f q : b) air.push_back(q + Vec3f{0, y, 0});
        auto p = scene(air, 0.3f);
        pipe.runFrame(jobs, t + 1.0 / 60, 1.0 / 60, {p.position, p.phase, p.velocity, {}}, p.id);
        // an event happened inside the frame that saw it, not at its end
        for (const BubbleEvent& e : pipe.frameEvents()) {
            CHECK(e.time <= t + 1.0 / 60);
            CHECK(e.time > t);
            got.push_back(e);
        }
    }
    REQUIRE(got.size() == 2);
    CHECK(got[0].kind == BubbleEventKind::Created);
    CHECK(got[1].kind == BubbleEventKind::Popped);
    const auto a = pipe.acoustics().evaluate(got[0].radius, got[0].depth);
    CHECK(got[0].frequency == doctest::Approx(a.frequency));
    CHECK(got[0].decayRate == doctest::Approx(a.decayRate));
    CHECK(got[0].glide == doctest::Approx(0.1));
    // a 2.5 cm bubble rings near 130 Hz (f0 R ~ 3.3 Hz m)
    CHECK(got[0].frequency * got[0].radius == doctest::Approx(3.29).epsilon(0.02));
    CHECK(pipe.stats().events == 2);
}

TEST_CASE("Pipeline: the same events on 1 and 2 threads (clustering, tracking, sub-grid)") {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0, 1);
    std::vector<std::vector<BubbleEvent>> out;
    for (int threads : {1, 2}) {
        auto jobs = makeJobSystem(unsigned(threads));
        BubblePipeline pipe(config());
        rng.seed(3);
        std::vector<Vec3f> centres;
        for (int k = 0; k < 12; ++k) centres.push_back({0.05f + 0.2f * u(rng), 0.05f + 0.15f * u(rng), 0.05f + 0.2f * u(rng)});
        std::vector<BubbleEvent> all;
        for (int f = 0; f < 8; ++f) {
            std::vector<Vec3f> air;
            for (Vec3f& cpos : centres) {
                cpos.y += 0.02f;
                for (Vec3f q : ball(cpos, 0.015f)) air.push_back(q);
            }
            auto p = scene(air, 0.3f);
            for (std::size_t i = 0; i < p.velocity.size(); ++i)
                if (p.position[i].y > 0.27f && p.position[i].x < 0.15f) p.velocity[i] = {0, -2, 0};
            pipe.runFrame(*jobs, f / 60.0, 1.0 / 60, {p.position, p.phase, p.velocity, {}}, p.id);
            all.insert(all.end(), pipe.frameEvents().begin(), pipe.frameEvents().end());
        }
        out.push_back(all);
    }
    REQUIRE(out[0].size() > 10);
    REQUIRE(out[0].size() == out[1].size());
    for (std::size_t k = 0; k < out[0].size(); ++k) {
        CHECK(out[0][k].bubbleId == out[1][k].bubbleId);
        CHECK(out[0][k].kind == out[1][k].kind);
        CHECK(out[0][k].radius == out[1][k].radius);
        CHECK(out[0][k].position == out[1][k].position);
        CHECK(out[0][k].frequency == out[1][k].frequency);
    }
}

TEST_CASE("BubblesModule: frame systems on the engine make the events from the particles table") {
    SerialJobSystem jobs;
    Engine engine(jobs);
    BubblesConfig c = config();
    auto& mod = engine.emplaceModule<BubblesModule>(c);
    engine.build();
    CHECK(engine.frameGraph().hasEdge("bubbles.cluster", "bubbles.track"));
    CHECK(engine.frameGraph().hasEdge("bubbles.track", "bubbles.subgrid"));
    CHECK(engine.frameGraph().hasEdge("bubbles.subgrid", "bubbles.emit"));
    Table& t = engine.world().table("particles");
    auto p = scene(ball({0.15f, 0.1f, 0.15f}, 0.02f), 0.3f);
    t.add(p.position.size());
    auto pos = t.column<Vec3f>("position");
    auto ph = t.column<std::uint8_t>("phase");
    for (std::size_t i = 0; i < p.position.size(); ++i) {
        pos[i] = p.position[i];
        ph[i] = p.phase[i];
    }
    engine.frame(1.0 / 60);
    REQUIRE(mod.pipeline().frameEvents().size() == 1);
    CHECK(mod.pipeline().frameEvents()[0].kind == BubbleEventKind::Created);
    CHECK(mod.pipeline().frameEvents()[0].radius == doctest::Approx(0.02f).epsilon(0.1));
    CHECK(mod.pipeline().bubbles().bubbles.size() == 1);
    // the air escapes (rows removed): the bubble pops next frame
    for (std::size_t k = 0; k < t.size();)
        if (ph[k] == 1) t.removeRow(k);
        else ++k;
    engine.frame(1.0 / 60);
    REQUIRE(mod.pipeline().frameEvents().size() == 1);
    CHECK(mod.pipeline().frameEvents()[0].kind == BubbleEventKind::Popped);
}

TEST_CASE("readBubblesConfig: keys, defaults from spacing and gravity, errors name the field") {
    auto s = ConfigReader::fromString(R"({"spacing": 0.01, "gravity": [0, 0, -9.81],
        "bubbles": {"criterion": "pressure", "pressureThreshold": 50, "radius": "farthest",
                    "subgrid": {"enabled": false, "seed": 7}, "excitation": {"merged": 0.5, "retrigger": 0.1}},
        "acoustics": {"damping": "vanDenDoel"}})");
    const BubblesConfig c = readBubblesConfig(s);
    CHECK(c.cluster.criterion == TrappedCriterion::Pressure);
    CHECK(c.cluster.pressureThreshold == 50);
    CHECK(c.cluster.cellSize == doctest::Approx(0.02f));
    CHECK(c.cluster.airParticleVolume == doctest::Approx(1e-6f));
    CHECK(c.cluster.upAxis == 2);
    CHECK(c.tracker.radiusRule == RadiusRule::Farthest);
    CHECK_FALSE(c.subgrid.enabled);
    CHECK(c.subgrid.seed == 7);
    CHECK(c.acoustics.damping == acoustics::DampingModel::VanDenDoel);
    CHECK(c.excitation.merged == 0.5f);
    CHECK(c.excitation.retrigger == 0.1);
    CHECK(c.excitation.created == 1.0f);
    auto exc = ConfigReader::fromString(R"({"bubbles": {"excitation": {"popped": -1}}})");
    CHECK_THROWS_WITH_AS(readBubblesConfig(exc), doctest::Contains("popped"), ConfigError);
    auto typo = ConfigReader::fromString(R"({"bubbles": {"criterium": "all"}})");
    CHECK_THROWS_AS(readBubblesConfig(typo), ConfigError);
    auto bad = ConfigReader::fromString(R"({"bubbles": {"criterion": "colour"}})");
    CHECK_THROWS_WITH_AS(readBubblesConfig(bad), doctest::Contains("enclosed"), ConfigError);
    auto range = ConfigReader::fromString(R"({"bubbles": {"subgrid": {"hinzeRadius": 0.01}}})");
    CHECK_THROWS_AS(readBubblesConfig(range), ConfigError);
}
