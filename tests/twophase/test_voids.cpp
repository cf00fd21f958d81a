// The void grid (AirVoids.h): a resting pool encloses nothing; a cavity carved inside the
// liquid is one closed void whose measured volume is the cavity's; a crater open to the sky
// is not a void.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "TwoPhaseTestUtil.h"
#include "minnaert/sph/twophase/AirVoids.h"

using namespace mn;
using namespace mn::sph;

namespace {

struct Pool {
    TbbJobSystem jobs{2};
    std::unique_ptr<test::TwoPhaseScene> scene;
    float V0 = 0;
    Pool() {
        test::PoolOptions o;
        o.spacing = 0.01f;
        o.width = 0.16f;
        o.depth = 0.16f;
        o.height = 0.24f;
        scene = std::make_unique<test::TwoPhaseScene>(test::poolJson(o), jobs);
        V0 = scene->sim->phases()[kLiquid].particleMass / scene->sim->phases()[kLiquid].restDensity;
        scene->sim->step(jobs, 1e-4f);  // a grid on these positions
    }
    // Removes the liquid within r of c; returns how many.
    std::size_t carve(Vec3f c, float r) {
        std::size_t removed = 0;
        Table& t = scene->sim->table();
        for (std::size_t i = t.size(); i-- > 0;) {
            if (lengthSquared(scene->sim->view().position[i] - c) < r * r) {
                t.removeRow(i);
                ++removed;
            }
        }
        scene->sim->step(jobs, 1e-4f);  // the grid again, on the remaining rows
        return removed;
    }
    twophase::AirVoids build() {
        twophase::AirVoids v;
        const ParticleView P = scene->sim->view();
        v.build(jobs, scene->sim->container(), std::span<const Vec3f>(P.position, P.count),
                std::span<const std::uint8_t>(P.phase, P.count), scene->sph.spacing);
        return v;
    }
    std::size_t closed(const twophase::AirVoids& v) const {
        std::size_t n = 0;
        for (std::size_t c = 0; c < v.componentCount(); ++c) n += !v.open(std::int32_t(c));
        return n;
    }
};

}  // namespace

TEST_CASE("voids: a resting pool encloses no air; the space above it is one open component") {
    Pool pool;
    const twophase::AirVoids v = pool.build();
    CHECK(pool.closed(v) == 0);
    REQUIRE(v.componentCount() >= 1);
    CHECK(v.open(0));
}

TEST_CASE("voids: a cavity in the liquid is one closed void, its volume measured within 15 %") {
    for (const float r : {0.022f, 0.026f, 0.030f}) {
        Pool pool;
        const std::size_t removed = pool.carve({0, 0.07f, 0}, r);
        const twophase::AirVoids v = pool.build();
        REQUIRE(pool.closed(v) == 1);
        std::int32_t c = 0;
        while (v.open(c)) ++c;
        const ParticleView P = pool.scene->sim->view();
        const auto m = v.measure(c, pool.scene->sim->kernels(), pool.scene->sim->grid(),
                                 std::span<const Vec3f>(P.position, P.count), std::span<const Vec3f>(P.velocity, P.count),
                                 std::span<const std::uint8_t>(P.phase, P.count), pool.V0);
        const double hole = double(removed) * pool.V0;
        MESSAGE("radius " << r << ": removed " << removed << " particles (" << hole << " m^3), void of "
                          << v.cellCount(c) << " cells, measured " << m.volume << " m^3 ("
                          << m.volume / pool.V0 << " V0)");
        CHECK(m.volume == doctest::Approx(hole).epsilon(0.15));
        CHECK(m.emptiest.size() == v.cellCount(c));
    }
}

TEST_CASE("voids: a crater open to the sky is not a void") {
    Pool pool;
    pool.carve({0, 0.16f, 0}, 0.04f);  // a hemisphere cut into the free surface
    const twophase::AirVoids v = pool.build();
    CHECK(pool.closed(v) == 0);
}
