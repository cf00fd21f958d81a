#include <doctest/doctest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/engine/Storage.h"
#include "minnaert/sph/NeighbourGrid.h"
#include "minnaert/sph/NeighbourLists.h"
#include "minnaert/sph/SimdTargets.h"

using namespace mn;
using namespace mn::sph;

namespace {
std::vector<Vec3f> randomPoints(std::size_t n, float extent, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-extent, extent);
    std::vector<Vec3f> p(n);
    for (auto& x : p) x = {u(rng), u(rng) * 0.5f, u(rng)};
    return p;
}
}  // namespace

TEST_CASE("grid: cells, ranges and sorted order are consistent") {
    SerialJobSystem jobs;
    const auto pts = randomPoints(5000, 1.0f, 1);
    NeighbourGrid g;
    g.build(jobs, pts, 0.1f);
    std::vector<int> seen(pts.size(), 0);
    std::size_t total = 0;
    for (std::uint32_t c = 0; c < g.cellCount(); ++c) {
        CHECK(g.cellIndex(g.cellCoord(c)) == c);
        for (std::uint32_t i : g.cellPoints(c)) {
            ++seen[i];
            CHECK(g.cellIndex(g.cellOf(pts[i])) == c);
        }
        total += g.cellPoints(c).size();
    }
    CHECK(total == pts.size());
    CHECK(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
    for (std::size_t k = 0; k < pts.size(); ++k) CHECK(g.sortedPositions()[k] == pts[g.sortedIndices()[k]]);
}

TEST_CASE("grid: neighbour lists equal a brute-force search, on 1 and 2 threads") {
    const auto pts = randomPoints(3000, 0.5f, 7);
    const float h = 0.08f;
    PhaseTable phases;
    std::vector<std::uint8_t> phase(pts.size(), kLiquid);
    std::mt19937 rng(3);
    for (auto& p : phase) p = (rng() % 3 == 0) ? kAir : kLiquid;
    SerialJobSystem serial;
    TbbJobSystem two(2);
    NeighbourGrid g1, g2;
    g1.build(serial, pts, h);
    g2.build(two, pts, h);
    CHECK(std::equal(g1.sortedIndices().begin(), g1.sortedIndices().end(), g2.sortedIndices().begin()));
    {
        NeighbourLists a, b;
        buildFluidNeighbours(serial, g1, phase.data(), phases, h, a);
        buildFluidNeighbours(two, g2, phase.data(), phases, h, b);
        for (std::size_t i = 0; i < pts.size(); ++i) {
            std::set<std::uint32_t> brute;
            for (std::size_t j = 0; j < pts.size(); ++j)
                if (j != i && lengthSquared(pts[i] - pts[j]) < h * h && !(phase[i] == kAir && phase[j] == kAir))
                    brute.insert(std::uint32_t(j));
            const auto la = a.of(i), lb = b.of(i);
            CHECK(std::set<std::uint32_t>(la.begin(), la.end()) == brute);
            CHECK(std::equal(la.begin(), la.end(), lb.begin(), lb.end()));  // same order: deterministic
        }
    }
}

TEST_CASE("grid: cells are sorted by x and lists carry exact squared distances, far from the origin too") {
    // Far from the origin the float cell bounds and the binning round differently:
    // the x-window and row pruning of the list build must still keep every pair.
    for (const Vec3f offset : {Vec3f{0, 0, 0}, Vec3f{1000.0f, -500.0f, 250.0f}}) {
        auto pts = randomPoints(2500, 0.4f, 21);
        for (auto& p : pts) p = p + offset;
        const float h = 0.07f;
        SerialJobSystem jobs;
        NeighbourGrid g;
        g.build(jobs, pts, h);
        for (const std::uint32_t c : g.occupiedCells()) {
            const auto cell = g.cellPoints(c);
            for (std::size_t k = 1; k < cell.size(); ++k) {
                const float a = pts[cell[k - 1]].x, b = pts[cell[k]].x;
                CHECK((a < b || (a == b && cell[k - 1] < cell[k])));
            }
        }
        PhaseTable phases;
        NeighbourLists l;
        buildFluidNeighbours(jobs, g, nullptr, phases, h, l);
        std::size_t pairs = 0;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            std::set<std::uint32_t> brute;
            for (std::size_t j = 0; j < pts.size(); ++j)
                if (j != i && lengthSquared(pts[i] - pts[j]) < h * h) brute.insert(std::uint32_t(j));
            const auto li = l.of(i);
            const auto di = l.distances2Of(i);
            CHECK(std::set<std::uint32_t>(li.begin(), li.end()) == brute);
            for (std::size_t t = 0; t < li.size(); ++t) CHECK(di[t] == lengthSquared(pts[i] - pts[li[t]]));
            pairs += brute.size();
        }
        CHECK(pairs > 10 * pts.size());  // the case is dense enough to mean something
    }
}

TEST_CASE("grid: every SIMD target stores the same fluid and boundary lists, bit for bit") {
    // Random sets (with the phase mask, and 1000 m from the origin), a lattice (ties in
    // x, pairs at exactly the lattice spacing) and a dense cluster (the stride grows),
    // searched on each Highway target this CPU runs and compared with the first (best).
    struct Case {
        std::vector<Vec3f> pts;
        float h;
        bool mask;
    };
    std::vector<Case> cases;
    cases.push_back({randomPoints(4000, 0.5f, 31), 0.08f, true});
    auto far = randomPoints(3000, 0.4f, 32);
    for (auto& p : far) p = p + Vec3f{1000.0f, -500.0f, 250.0f};
    cases.push_back({far, 0.07f, false});
    std::vector<Vec3f> lattice;
    for (int k = 0; k < 14; ++k)
        for (int j = 0; j < 14; ++j)
            for (int i = 0; i < 14; ++i) lattice.push_back({0.01f * float(i), 0.01f * float(j), 0.01f * float(k)});
    cases.push_back({lattice, 0.02f, false});
    cases.push_back({randomPoints(300, 0.02f, 33), 0.1f, false});
    const std::vector<std::string> targets = simdTargets();
    REQUIRE(!targets.empty());
    MESSAGE("SIMD targets compiled and supported here: " << [&] {
        std::string s;
        for (const auto& t : targets) s += t + " ";
        return s;
    }());
    CHECK_THROWS_AS(setSimdTarget("NO_SUCH_TARGET"), std::invalid_argument);
    TbbJobSystem two(2);
    PhaseTable phases;
    for (const Case& c : cases) {
        std::vector<std::uint8_t> phase(c.pts.size(), kLiquid);
        std::mt19937 rng(5);
        for (auto& p : phase) p = (rng() % 3 == 0) ? kAir : kLiquid;
        NeighbourGrid g;
        g.build(two, c.pts, c.h);
        // Boundary lists: the first half of the points as walls, every point a query
        // (in grid order, so the row windows walk forward as in a step).
        const std::vector<Vec3f> walls(c.pts.begin(), c.pts.begin() + std::ptrdiff_t(c.pts.size() / 2));
        NeighbourGrid gb;
        gb.build(two, walls, c.h);
        const std::vector<Vec3f> queries(g.sortedPositions().begin(), g.sortedPositions().end());
        NeighbourLists first, firstB;
        for (const std::string& t : targets) {
            CAPTURE(t);
            setSimdTarget(t);
            CHECK(simdTarget() == t);
            NeighbourLists l, lb;
            buildFluidNeighbours(two, g, c.mask ? phase.data() : nullptr, phases, c.h, l);
            buildBoundaryNeighbours(two, gb, queries, c.h, lb);
            CHECK(l.totalPairs() > 10 * c.pts.size());
            CHECK(lb.totalPairs() > c.pts.size());
            if (t == targets.front()) {
                first = l;
                firstB = lb;
                continue;
            }
            REQUIRE(l.size() == first.size());
            CHECK(l.totalPairs() == first.totalPairs());
            CHECK(lb.totalPairs() == firstB.totalPairs());
            bool same = true;
            for (std::size_t i = 0; i < c.pts.size(); ++i) {
                const auto a = l.of(i), b = first.of(i);
                const auto da = l.distances2Of(i), db = first.distances2Of(i);
                const auto ba = lb.of(i), bb = firstB.of(i);
                same = same && std::equal(a.begin(), a.end(), b.begin(), b.end()) &&
                       std::memcmp(da.data(), db.data(), da.size() * sizeof(float)) == 0 &&
                       std::equal(ba.begin(), ba.end(), bb.begin(), bb.end());
            }
            CHECK(same);
        }
        setSimdTarget("");
    }
    CHECK(simdTarget() == targets.front());
}

TEST_CASE("grid: stride grows so no neighbour is dropped in a dense cluster") {
    SerialJobSystem jobs;
    auto pts = randomPoints(400, 0.02f, 5);  // all within one support radius
    NeighbourGrid g;
    g.build(jobs, pts, 0.1f);
    PhaseTable phases;
    NeighbourLists l;
    buildFluidNeighbours(jobs, g, nullptr, phases, 0.1f, l);
    for (std::size_t i = 0; i < pts.size(); ++i) CHECK(l.of(i).size() == pts.size() - 1);
}

TEST_CASE("grid: boundary neighbour lists equal brute force") {
    SerialJobSystem jobs;
    const auto bnd = randomPoints(2000, 0.5f, 11);
    NeighbourGrid g;
    g.build(jobs, bnd, 0.1f);
    // Random order (every query starts its row windows afresh), and queries ordered
    // by cell and by x inside a cell as the fluid rows come (the windows walk forward).
    auto ordered = randomPoints(12000, 0.7f, 13);
    std::sort(ordered.begin(), ordered.end(), [&](Vec3f a, Vec3f b) {
        const CellCoord ca = g.cellOf(a), cb = g.cellOf(b);
        const auto key = [](CellCoord c) { return std::tuple(c.z, c.y, c.x); };
        return key(ca) != key(cb) ? key(ca) < key(cb) : a.x < b.x;
    });
    for (const auto& q : {randomPoints(500, 0.7f, 12), ordered}) {
        NeighbourLists l;
        buildBoundaryNeighbours(jobs, g, q, 0.1f, l);
        std::size_t pairs = 0;
        bool same = true;
        for (std::size_t i = 0; i < q.size(); ++i) {
            std::set<std::uint32_t> brute;
            for (std::size_t j = 0; j < bnd.size(); ++j)
                if (lengthSquared(q[i] - bnd[j]) < 0.01f) brute.insert(std::uint32_t(j));
            same = same && std::set<std::uint32_t>(l.of(i).begin(), l.of(i).end()) == brute;
            pairs += brute.size();
        }
        CHECK(same);
        CHECK(pairs > 2 * q.size());  // dense enough to mean something
    }
}

TEST_CASE("grid: reorder a table by cell with Table::permute") {
    SerialJobSystem jobs;
    const auto pts = randomPoints(1000, 0.5f, 2);
    Table t("particles");
    auto pos = t.addColumn<Vec3f>("position");
    auto id = t.addColumn<std::uint32_t>("id");
    t.add(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
        pos[i] = pts[i];
        id[i] = std::uint32_t(i);
    }
    NeighbourGrid g;
    g.build(jobs, pos.span(), 0.1f);
    t.permute(g.sortedIndices());
    g.renumberAfterPermute();
    for (std::size_t k = 0; k < pts.size(); ++k) {
        CHECK(pos[k] == pts[id[k]]);
        CHECK(g.sortedIndices()[k] == k);
        CHECK(g.pointCells()[k] == g.cellIndex(g.cellOf(pos[k])));
    }
}

TEST_CASE("grid: bad input is reported") {
    SerialJobSystem jobs;
    NeighbourGrid g;
    std::vector<Vec3f> p{{0, 0, 0}, {NAN, 0, 0}};
    CHECK_THROWS_WITH_AS(g.build(jobs, p, 0.1f), doctest::Contains("point 1"), std::invalid_argument);
    CHECK_THROWS_AS(g.build(jobs, std::vector<Vec3f>{{0, 0, 0}}, 0.0f), std::invalid_argument);
    CHECK_THROWS_AS(g.build(jobs, std::vector<Vec3f>{{0, 0, 0}, {1e6f, 1e6f, 1e6f}}, 1e-3f), std::invalid_argument);
}
