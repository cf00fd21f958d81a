// Diffuse spray, foam and bubbles (Ihmsen et al. 2012): where they spawn, how each class
// moves, the cap, thread independence, the scene keys.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "SurfaceTestUtil.h"
#include "minnaert/engine/Config.h"
#include "minnaert/engine/JobSystem.h"
#include "minnaert/surface/DiffuseParticles.h"
#include "minnaert/surface/SurfaceSettings.h"

using namespace mn;
using namespace mn::surface;

namespace {

constexpr float kSpacing = 0.01f;

DiffuseSettings settings() {
    DiffuseSettings s;
    s.spacing = kSpacing;
    return s;
}

// A pool of liquid at rest: 30 x 10 x 30 particles, velocities of SPH noise (<= 2 cm/s).
struct Liquid {
    std::vector<Vec3f> x, v;
    DiffuseInput input() const { return {x, v}; }
};
Liquid restingPool() {
    Liquid l;
    l.x = test::particleBlock({-0.15f, 0, -0.15f}, 30, 10, 30, kSpacing);
    for (std::size_t i = 0; i < l.x.size(); ++i)
        l.v.push_back({0.02f * std::sin(float(i)), 0.01f * std::cos(float(3 * i)), 0.02f * std::sin(float(7 * i))});
    return l;
}
// A sheet 20 x 3 x 20 particles thrown upwards at 3 m/s, spreading sideways like a crown.
Liquid upwardSheet(Vec3f origin = {-0.1f, 0.2f, -0.1f}) {
    Liquid l;
    l.x = test::particleBlock(origin, 20, 3, 20, kSpacing);
    const Vec3f c = origin + Vec3f{0.1f, 0, 0.1f};
    for (const Vec3f& p : l.x) l.v.push_back(Vec3f{0, 3.0f, 0} + (p - c) * 10.0f);
    return l;
}

}  // namespace

TEST_CASE("spray: a resting pool spawns none, a fast upward sheet spawns some") {
    SerialJobSystem jobs;
    DiffuseParticles pool(settings());
    const Liquid rest = restingPool();
    for (int k = 0; k < 10; ++k) pool.step(jobs, rest.input(), 1.0f / 30);
    CHECK(pool.size() == 0);

    DiffuseParticles sheet(settings());
    const Liquid up = upwardSheet();
    sheet.step(jobs, up.input(), 1.0f / 30);
    MESSAGE("spawned by the sheet in one frame: " << sheet.size());
    CHECK(sheet.size() > 20);
    CHECK(sheet.stats().spawned == sheet.size());
}

TEST_CASE("spray: spawns only where the liquid moves fast") {
    SerialJobSystem jobs;
    // The resting pool and, apart from it, the fast sheet: every new particle lies within the
    // cylinder swept by a fast particle in dt (v dt + a spacing).
    Liquid both = restingPool();
    const Liquid up = upwardSheet({0.3f, 0.0f, -0.1f});
    both.x.insert(both.x.end(), up.x.begin(), up.x.end());
    both.v.insert(both.v.end(), up.v.begin(), up.v.end());
    DiffuseParticles d(settings());
    const float dt = 1.0f / 30;
    d.step(jobs, both.input(), dt);
    REQUIRE(d.size() > 0);
    for (Vec3f p : d.positions()) {
        CHECK(p.x > 0.2f);  // the pool ends at x = 0.15, the sheet starts at 0.3 (edges move out at 1 m/s)
        CHECK(p.y >= -kSpacing);
        CHECK(p.y < 0.03f + 5.0f * dt + kSpacing);
    }
}

TEST_CASE("spray: falls ballistically without drag, exponentially with it") {
    SerialJobSystem jobs;
    const Vec3f x0{0, 1, 0}, v0{1.5f, 2.0f, -0.5f}, g{0, -9.81f, 0};
    const DiffuseInput none{};  // no liquid: the particle is spray throughout
    for (float drag : {0.0f, 2.0f}) {
        DiffuseSettings s = settings();
        s.drag = drag;
        DiffuseParticles d(s);
        REQUIRE(d.add(x0, v0, DiffuseKind::Spray, 1.0f));
        const float dt = 1.0f / 30;
        for (int k = 0; k < 24; ++k) d.step(jobs, none, dt);
        REQUIRE(d.size() == 1);
        CHECK(d.kinds()[0] == DiffuseKind::Spray);
        const float t = 24 * dt;
        Vec3f expected;
        if (drag == 0) {
            expected = x0 + v0 * t + g * (0.5f * t * t);
        } else {
            // dv/dt = g - k v: x = x0 + v_inf t + (v0 - v_inf)(1 - e^(-k t)) / k, v_inf = g / k.
            const Vec3f vInf = g * (1.0f / drag);
            expected = x0 + vInf * t + (v0 - vInf) * ((1.0f - std::exp(-drag * t)) / drag);
        }
        const Vec3f err = d.positions()[0] - expected;
        MESSAGE("drag " << drag << ": error " << length(err) << " m after " << t << " s");
        CHECK(length(err) < 1e-4f);
        // Foam ages, spray does not: still its whole lifetime.
        CHECK(d.lifeFraction(0) == doctest::Approx(1.0f));
    }
}

TEST_CASE("spray: foam rides the liquid and expires, bubbles rise, leaving the container removes") {
    SerialJobSystem jobs;
    Liquid pool = restingPool();
    for (Vec3f& v : pool.v) v = {0.1f, 0, 0};  // the whole pool drifts at 0.1 m/s
    DiffuseSettings s = settings();
    s.lifetime = 0.5f;
    DiffuseParticles d(s);
    const Vec3f foam0{0, 0.1f - 0.5f * kSpacing, 0};  // on the top layer of particles
    const Vec3f bubble0{0.05f, 0.04f, 0.05f};          // deep inside
    d.add(foam0, {}, DiffuseKind::Foam, 0.4f);
    d.add(bubble0, {}, DiffuseKind::Bubble, 0.4f);
    const float dt = 0.1f;
    d.step(jobs, pool.input(), dt);
    REQUIRE(d.size() == 2);
    CHECK(d.kinds()[0] == DiffuseKind::Foam);
    CHECK(d.kinds()[1] == DiffuseKind::Bubble);
    CHECK(d.positions()[0].x == doctest::Approx(foam0.x + 0.1f * dt).epsilon(1e-3));
    CHECK(d.positions()[0].y == doctest::Approx(foam0.y));
    CHECK(d.lifeFraction(0) == doctest::Approx(0.75f));
    CHECK(d.positions()[1].y > bubble0.y);  // buoyancy
    CHECK(d.velocities()[1].x == doctest::Approx(0.1f * (1 - std::pow(0.5f, 6))));  // dragged along (eq. 10, 6 substeps)
    const float bubbleX = d.positions()[1].x;
    for (int k = 0; k < 3; ++k) d.step(jobs, pool.input(), dt);
    // The foam's 0.4 s are over; the bubble (which ages only once it is foam) is not.
    REQUIRE(d.size() == 1);
    CHECK(d.positions()[0].x > bubbleX);
    // A container ending at y = 0.03 leaves nothing above it.
    DiffuseInput walls = pool.input();
    walls.inside = [](Vec3f x) { return x.y < 0.03f; };
    d.step(jobs, walls, dt);
    CHECK(d.size() == 0);
    CHECK(d.stats().removed == 1);
}

TEST_CASE("spray: the cap holds") {
    SerialJobSystem jobs;
    DiffuseSettings s = settings();
    s.maxParticles = 50;
    s.trappedAirRate = s.waveCrestRate = 1e5f;
    DiffuseParticles d(s);
    const Liquid up = upwardSheet();
    for (int k = 0; k < 5; ++k) {
        d.step(jobs, up.input(), 1.0f / 30);
        CHECK(d.size() <= 50);
    }
    CHECK(d.size() == 50);
    CHECK_FALSE(d.add({}, {}, DiffuseKind::Spray, 1.0f));
}

TEST_CASE("spray: the same particles on 1 and 2 threads") {
    SerialJobSystem serial;
    TbbJobSystem two(2);
    DiffuseParticles a(settings()), b(settings());
    Liquid l = upwardSheet();
    const Liquid pool = restingPool();
    l.x.insert(l.x.end(), pool.x.begin(), pool.x.end());
    l.v.insert(l.v.end(), pool.v.begin(), pool.v.end());
    for (int k = 0; k < 6; ++k) {
        a.step(serial, l.input(), 1.0f / 30);
        b.step(two, l.input(), 1.0f / 30);
        for (std::size_t i = 0; i < l.x.size(); ++i) l.x[i] = l.x[i] + l.v[i] * (1.0f / 30);
    }
    REQUIRE(a.size() > 100);
    REQUIRE(a.size() == b.size());
    bool same = true;
    for (std::size_t i = 0; i < a.size(); ++i)
        same = same && a.positions()[i] == b.positions()[i] && a.velocities()[i] == b.velocities()[i] &&
               a.kinds()[i] == b.kinds()[i];
    CHECK(same);
    CHECK(a.stats().spray + a.stats().foam + a.stats().bubble == a.size());
}

TEST_CASE("spray config: defaults, values, errors naming the field") {
    ConfigReader plain = ConfigReader::fromString("{}");
    const SurfaceConfig c = readSurfaceConfig(plain);
    CHECK(c.spray.enabled);
    CHECK(c.spray.maxParticles == 20000);
    ConfigReader set = ConfigReader::fromString(
        R"({"surface": {"spray": {"enabled": false, "maxParticles": 500, "radius": 0.002, "drag": 0}}})");
    const SurfaceConfig v = readSurfaceConfig(set);
    CHECK_FALSE(v.spray.enabled);
    CHECK(v.spray.maxParticles == 500);
    CHECK(v.spray.radius == doctest::Approx(0.002));
    CHECK(makeDiffuseSettings(v.spray, 0.01f, {0, -9.81f, 0}).maxParticles == 500);

    auto errorOf = [](const std::string& json) -> std::string {
        try {
            ConfigReader scene = ConfigReader::fromString(json, "scene.json");
            readSurfaceConfig(scene);
        } catch (const ConfigError& e) {
            return e.what();
        }
        return "";
    };
    CHECK(errorOf(R"({"surface": {"spray": {"maxParticles": -1}}})").find("surface.spray.maxParticles") !=
          std::string::npos);
    CHECK(errorOf(R"({"surface": {"spray": {"radius": 0}}})").find("spray.radius") != std::string::npos);
    CHECK(errorOf(R"({"surface": {"spray": {"lifetime": 0}}})").find("spray.lifetime") != std::string::npos);
    CHECK(errorOf(R"({"surface": {"spray": {"speedMin": 4, "speedMax": 3}}})").find("speedMax") !=
          std::string::npos);
    CHECK(errorOf(R"({"surface": {"spray": {"cap": 3}}})").find("cap") != std::string::npos);
    CHECK(errorOf(R"({"surface": {"spray": true}})").find("spray") != std::string::npos);

    DiffuseSettings s = settings();
    s.spacing = 0;
    CHECK_THROWS_WITH_AS(DiffuseParticles{s}, doctest::Contains("spacing"), std::invalid_argument);
    SerialJobSystem jobs;
    DiffuseParticles d(settings());
    CHECK_THROWS_AS(d.step(jobs, {}, 0.0f), std::invalid_argument);
    const std::vector<Vec3f> xs(3), vs(2);
    CHECK_THROWS_AS(d.step(jobs, DiffuseInput{xs, vs}, 0.1f), std::invalid_argument);
}
