// Tracking: created, merged, split, popped; a pop only follows a creation.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <set>

#include "Synthetic.h"
#include "minnaert/bubbles/BubbleClusterer.h"
#include "minnaert/bubbles/BubbleTracker.h"
#include "minnaert/engine/JobSystem.h"

using namespace mn;
using namespace mn::bubbles;

namespace {
constexpr float dx = 0.01f;
ClusterConfig config() {
    ClusterConfig c;
    c.cellSize = 2 * dx;
    c.airParticleVolume = dx * dx * dx;
    return c;
}

// A fixed set of air particles (two groups) moved frame by frame inside a pool
// whose liquid lattice is rebuilt around them (the liquid ids do not matter).
struct Scene {
    std::vector<Vec3f> air;
    float surface = 0.35f;
    // Columns (x, z, half width) emptied of liquid above y = holeFrom: an opening in the cover.
    std::vector<Vec3f> holes;
    float holeFrom = 0.0f;
    mnt::Particles build() const {
        mnt::Particles p;
        for (std::size_t k = 0; k < air.size(); ++k) p.add(air[k], 1);
        // liquid lattice, skipping lattice points near an air particle
        for (int z = 0; z < 40; ++z)
            for (int y = 0; y < 60; ++y)
                for (int x = 0; x < 40; ++x) {
                    const Vec3f q{(x + 0.5f) * dx, (y + 0.5f) * dx, (z + 0.5f) * dx};
                    if (q.y >= surface) continue;
                    bool inHole = false;
                    for (const Vec3f& h : holes)
                        inHole = inHole || (q.y > holeFrom && std::abs(q.x - h.x) < h.z && std::abs(q.z - h.y) < h.z);
                    if (inHole) continue;
                    bool nearAir = false;
                    for (const Vec3f& a : air) nearAir = nearAir || lengthSquared(q - a) < 0.6f * dx * dx;
                    if (!nearAir) p.add(q, 0);
                }
        // liquid ids after the air ids: stable across frames as long as counts match; the
        // tracker only looks at air particles in bubbles, so they need not be.
        return p;
    }
};

std::vector<Vec3f> blob(Vec3f c, float r) {
    std::vector<Vec3f> out;
    for (float z = -r; z <= r; z += dx)
        for (float y = -r; y <= r; y += dx)
            for (float x = -r; x <= r; x += dx)
                if (x * x + y * y + z * z <= r * r) out.push_back(c + Vec3f{x, y, z});
    return out;
}

struct Run {
    SerialJobSystem jobs;
    BubbleClusterer clusterer{config()};
    BubbleTracker tracker{};
    std::vector<BubbleEvent> events;
    double time = 0;
    bool hysteresis = false;  // give the clusterer last frame's trapped particles
    std::vector<std::uint8_t> was;
    std::size_t frame(const Scene& s) {
        auto p = s.build();
        ClusterInput in{p.position, p.phase, p.velocity, {}};
        if (hysteresis) {
            tracker.trappedLastUpdate(p.id, was);
            in.wasTrapped = was;
        }
        BubbleSet& set = const_cast<BubbleSet&>(clusterer.cluster(jobs, in));
        tracker.update(time, set, p.id, events);
        time += 1.0 / 60;
        return set.bubbles.size();
    }
    std::size_t count(BubbleEventKind k) const {
        std::size_t n = 0;
        for (auto& e : events) n += e.kind == k;
        return n;
    }
};

// Every id ends at most once and only after its birth (created or split).
void checkLifecycle(const std::vector<BubbleEvent>& events) {
    std::set<std::uint32_t> born, ended;
    for (const BubbleEvent& e : events) {
        switch (e.kind) {
            case BubbleEventKind::Created:
            case BubbleEventKind::Split:
                CHECK(born.insert(e.bubbleId).second);
                break;
            case BubbleEventKind::Merged:
                CHECK(born.count(e.bubbleId) == 1);
                CHECK(born.count(e.otherId) == 1);
                CHECK(ended.insert(e.otherId).second);
                break;
            case BubbleEventKind::Popped:
                CHECK(born.count(e.bubbleId) == 1);
                CHECK(ended.insert(e.bubbleId).second);
                break;
        }
    }
}
}  // namespace

TEST_CASE("Tracking: a bubble rising to the surface gives created then popped (at the surface)") {
    Run run;
    Scene s;
    const std::vector<Vec3f> b = blob({0.2f, 0.1f, 0.2f}, 0.03f);
    std::size_t frames = 0;
    for (float y = 0.0f; y < 0.35f; y += 0.01f, ++frames) {
        s.air.clear();
        for (Vec3f q : b) s.air.push_back(q + Vec3f{0, y, 0});
        run.frame(s);
    }
    REQUIRE(run.events.size() == 2);
    CHECK(run.events[0].kind == BubbleEventKind::Created);
    CHECK(run.events[1].kind == BubbleEventKind::Popped);
    CHECK(run.events[1].bubbleId == run.events[0].bubbleId);
    CHECK((run.events[1].flags & kAtSurface) != 0);
    CHECK(run.events[1].time > run.events[0].time);
    CHECK(run.events[0].radius == doctest::Approx(0.03f).epsilon(0.1));
    CHECK(run.events[0].depth > run.events[1].depth);
    checkLifecycle(run.events);
}

TEST_CASE("Tracking: two bubbles moving together merge - the merged bubble keeps one id") {
    Run run;
    Scene s;
    const auto a = blob({0.0f, 0.0f, 0.0f}, 0.025f);
    for (float gap = 0.1f; gap > 0.0f; gap -= 0.01f) {
        s.air.clear();
        for (Vec3f q : a) s.air.push_back(q + Vec3f{0.2f - gap, 0.15f, 0.2f});
        for (Vec3f q : a) s.air.push_back(q + Vec3f{0.2f + gap, 0.15f, 0.2f});
        run.frame(s);
    }
    CHECK(run.count(BubbleEventKind::Created) == 2);
    CHECK(run.count(BubbleEventKind::Merged) == 1);
    CHECK(run.count(BubbleEventKind::Popped) == 0);
    CHECK(run.tracker.liveCount() == 1);
    checkLifecycle(run.events);
}

TEST_CASE("Tracking: a bubble pulled apart splits into two ids - removing it pops both") {
    Run run;
    Scene s;
    const auto a = blob({0.0f, 0.0f, 0.0f}, 0.025f);
    for (float gap = 0.0f; gap < 0.1f; gap += 0.01f) {
        s.air.clear();
        for (Vec3f q : a) s.air.push_back(q + Vec3f{0.2f - gap, 0.15f, 0.2f});
        for (Vec3f q : a) s.air.push_back(q + Vec3f{0.2f + gap, 0.15f, 0.2f});
        run.frame(s);
    }
    CHECK(run.count(BubbleEventKind::Created) == 1);
    CHECK(run.count(BubbleEventKind::Split) == 1);
    CHECK(run.tracker.liveCount() == 2);
    s.air.clear();  // the air vanishes (removed by the solver)
    run.frame(s);
    CHECK(run.count(BubbleEventKind::Popped) == 2);
    for (auto& e : run.events)
        if (e.kind == BubbleEventKind::Popped) CHECK((e.flags & kAtSurface) == 0);  // vanished at depth
    checkLifecycle(run.events);
}

TEST_CASE("Tracking: a recycled entity slot is not the old particle") {
    Run run;
    Scene s;
    s.air = blob({0.2f, 0.15f, 0.2f}, 0.025f);
    auto p = s.build();
    BubbleSet& set = const_cast<BubbleSet&>(run.clusterer.cluster(run.jobs, {p.position, p.phase, p.velocity, {}}));
    run.tracker.update(0, set, p.id, run.events);
    for (auto& e : p.id) ++e.generation;  // every particle died and its slot was reused
    BubbleSet& set2 = const_cast<BubbleSet&>(run.clusterer.cluster(run.jobs, {p.position, p.phase, p.velocity, {}}));
    run.tracker.update(0.1, set2, p.id, run.events);
    CHECK(run.count(BubbleEventKind::Created) == 2);
    CHECK(run.count(BubbleEventKind::Popped) == 1);
    checkLifecycle(run.events);
}

TEST_CASE("Tracking: hysteresis - a bubble whose cover flickers is not popped and created again; an opening still pops it") {
    // A bubble just under the surface; one column of the liquid above it comes and goes
    // every frame, so its coverage flickers across minCoverage.
    Scene s;
    s.air = blob({0.2f, 0.27f, 0.2f}, 0.03f);
    s.holeFrom = 0.29f;
    // (x, z, half width): two cell columns of the eleven above the bubble.
    const std::vector<Vec3f> hole{{0.19f, 0.21f, 0.011f}, {0.21f, 0.21f, 0.011f}};
    auto coverage = [&](bool open) {
        ClusterConfig c = config();
        c.minCoverage = 0;
        c.keepCoverage = 0;
        Scene t = s;
        if (open) t.holes = hole;
        SerialJobSystem jobs;
        BubbleClusterer cl(c);
        auto p = t.build();
        const BubbleSet& set = cl.cluster(jobs, {p.position, p.phase, p.velocity, {}});
        REQUIRE(set.bubbles.size() == 1);
        return set.bubbles[0].coverage;
    };
    const float closed = coverage(false), open = coverage(true);
    CAPTURE(closed);
    CAPTURE(open);
    const ClusterConfig def = config();
    REQUIRE(closed >= def.minCoverage);                             // a bubble when covered
    REQUIRE(open < def.minCoverage);                                // not a new bubble with the hole
    REQUIRE(open >= def.keepCoverage);                              // but an old one stays one
    for (bool hysteresis : {false, true}) {
        Run run;
        run.hysteresis = hysteresis;
        for (int f = 0; f < 12; ++f) {
            s.holes.clear();
            if (f % 2 == 1) s.holes = hole;
            run.frame(s);
        }
        CAPTURE(hysteresis);
        if (hysteresis) {
            CHECK(run.count(BubbleEventKind::Created) == 1);
            CHECK(run.count(BubbleEventKind::Popped) == 0);
            // Opened wide above the whole bubble: it pops, hysteresis or not.
            s.holes = {Vec3f{0.2f, 0.2f, 0.06f}};
            run.frame(s);
            CHECK(run.count(BubbleEventKind::Popped) == 1);
        } else {
            CHECK(run.count(BubbleEventKind::Created) == 6);  // without: every covered frame a new bubble
            CHECK(run.count(BubbleEventKind::Popped) >= 5);
        }
        checkLifecycle(run.events);
    }
}
