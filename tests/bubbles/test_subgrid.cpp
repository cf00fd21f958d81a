// Sub-grid bubbles: radius statistics (KS), entrainment regimes, drop impacts
// detected on particle data, riding the liquid, rising and popping.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "Synthetic.h"
#include "minnaert/bubbles/BubbleClusterer.h"
#include "minnaert/bubbles/Entrainment.h"
#include "minnaert/bubbles/SizeDistribution.h"
#include "minnaert/bubbles/SubgridBubbles.h"
#include "minnaert/engine/JobSystem.h"

using namespace mn;
using namespace mn::bubbles;

namespace {
// Kolmogorov-Smirnov statistic of samples against a CDF.
template <class Cdf>
double ksStatistic(std::vector<double> x, Cdf&& cdf) {
    std::sort(x.begin(), x.end());
    const double n = double(x.size());
    double d = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double f = cdf(x[i]);
        d = std::max({d, std::abs(f - double(i) / n), std::abs(double(i + 1) / n - f)});
    }
    return d;
}
constexpr double kKsCritical01 = 1.63;  // / sqrt(n): 1 % level

constexpr float dx = 0.01f;
ClusterConfig clusterConfig() {
    ClusterConfig c;
    c.cellSize = 2 * dx;
    c.airParticleVolume = dx * dx * dx;
    return c;
}
SubgridConfig subgridConfig() {
    SubgridConfig c;
    c.liquidParticleVolume = dx * dx * dx;
    return c;
}
}  // namespace

TEST_CASE("BrokenPowerLaw: CDF is monotone from 0 to 1 and its density follows the two slopes") {
    BrokenPowerLaw s(1e-4, 1e-3, 5e-3);
    CHECK(s.cdf(1e-4) == 0.0);
    CHECK(s.cdf(5e-3) == 1.0);
    double prev = 0;
    for (double r = 1e-4; r <= 5e-3; r *= 1.1) {
        CHECK(s.cdf(r) >= prev);
        prev = s.cdf(r);
    }
    // local slope of the density from finite differences of the CDF
    auto density = [&](double r) { return (s.cdf(r * 1.001) - s.cdf(r / 1.001)) / (r * 1.001 - r / 1.001); };
    CHECK(std::log(density(4e-4) / density(2e-4)) / std::log(2.0) == doctest::Approx(-1.5).epsilon(0.01));
    CHECK(std::log(density(4e-3) / density(2e-3)) / std::log(2.0) == doctest::Approx(-10.0 / 3.0).epsilon(0.01));
    // continuity at the Hinze scale
    CHECK(density(1e-3 * 1.01) / density(1e-3 / 1.01) == doctest::Approx(1.0).epsilon(0.05));
    // inverse CDF round trip
    for (double u : {0.01, 0.3, 0.7, 0.99}) CHECK(s.cdf(s.sample(u)) == doctest::Approx(u).epsilon(1e-9));
    CHECK_THROWS_AS(BrokenPowerLaw(1e-3, 1e-4, 5e-3), std::invalid_argument);
}

TEST_CASE("Sub-grid spawner: splash radii follow the configured Deane-Stokes spectrum (KS, fixed seed)") {
    SubgridBubbles sg(subgridConfig());
    std::vector<BubbleEvent> events;
    SubgridConfig big = subgridConfig();
    big.maxBubbles = 100000;
    SubgridBubbles spawner(big);
    spawner.spawnSplash(0.0, {0, 0, 0}, 5000, 0.01f, events);
    REQUIRE(events.size() == 5000);
    std::vector<double> radii;
    for (auto& e : events) {
        CHECK(e.kind == BubbleEventKind::Created);
        CHECK((e.flags & kSubgrid) != 0);
        radii.push_back(e.radius);
    }
    const double crit = kKsCritical01 / std::sqrt(double(radii.size()));
    const BrokenPowerLaw& spec = spawner.splashSpectrum();
    CHECK(ksStatistic(radii, [&](double r) { return spec.cdf(r); }) < crit);
    // the test has power: a spectrum with another small-size slope is rejected
    BrokenPowerLaw other(1e-4, 1e-3, 5e-3, 2.5, 10.0 / 3.0);
    CHECK(ksStatistic(radii, [&](double r) { return other.cdf(r); }) > crit);
}

TEST_CASE("Sub-grid spawner: regular-entrainment radii follow the configured log-normal (KS, fixed seed)") {
    SubgridConfig c = subgridConfig();
    c.maxBubbles = 100000;
    SubgridBubbles spawner(c);
    std::vector<BubbleEvent> events;
    for (int i = 0; i < 3000; ++i) spawner.spawnForImpact(0.0, {0, 0, 0}, 4.0, 1.0e-3, events);  // regular
    REQUIRE(events.size() == 3000);
    std::vector<double> radii;
    for (auto& e : events) radii.push_back(e.radius);
    const double crit = kKsCritical01 / std::sqrt(double(radii.size()));
    CHECK(ksStatistic(radii, [&](double r) { return spawner.regularRadius().cdf(r); }) < crit);
    LogNormalRadius shifted(0.25e-3, 0.15);
    CHECK(ksStatistic(radii, [&](double r) { return shifted.cdf(r); }) > crit);
}

TEST_CASE("Entrainment: Prosperetti & Oguz band picks rain-sized drops at terminal speed") {
    auto regime = [](double V, double d) { return classifyImpact(impactNumbers(V, d, 9.81, 998.2, 0.0728)); };
    CHECK(regime(4.0, 1.0e-3) == ImpactRegime::Regular);   // 1 mm drop at ~terminal speed
    CHECK(regime(3.7, 0.9e-3) == ImpactRegime::Regular);  // 0.9 mm at ~terminal speed
    CHECK(regime(0.5, 1.0e-3) == ImpactRegime::None);      // slow: coalesces, no bubble
    CHECK(regime(5.0, 20e-3) == ImpactRegime::Irregular);  // a resolved SPH-sized drop
    const ImpactNumbers n = impactNumbers(4.0, 1e-3, 9.81, 998.2, 0.0728);
    CHECK(n.froude == doctest::Approx(16.0 / (9.81e-3)));
    CHECK(n.weber == doctest::Approx(998.2 * 16.0 * 1e-3 / 0.0728));
    // terminal speed: Stokes for tiny bubbles, capped for mm ones
    CHECK(terminalRiseSpeed(50e-6, 9.81, 998.2, 1e-3) ==
          doctest::Approx(2 * 9.81 * 2.5e-9 * 998.2 / 9e-3));
    CHECK(terminalRiseSpeed(2e-3, 9.81, 998.2, 1e-3) == doctest::Approx(0.25));
}

TEST_CASE("Sub-grid: a drop falling into a pool is detected as an impact and spawns bubbles") {
    SerialJobSystem jobs;
    SubgridConfig c = subgridConfig();
    c.irregularMeanCount = 40;  // make sure an irregular impact spawns some
    c.splashes = false;
    SubgridBubbles sg(c);
    BubbleClusterer cl(clusterConfig());
    const float surface = 0.2f;
    const Vec3f dropCentre{0.2f, 0.3f, 0.2f};
    const float V = 2.0f;
    auto frame = [&](float shift, std::vector<BubbleEvent>& events, double t) {
        auto p = mnt::pool(dx, {0.4f, 0.2f, 0.4f}, surface, [](Vec3f) { return false; });
        const std::size_t poolCount = p.position.size();
        int nDrop = 0;
        for (float z = -0.02f; z <= 0.0201f; z += dx)
            for (float y = -0.02f; y <= 0.0201f; y += dx)
                for (float x = -0.02f; x <= 0.0201f; x += dx)
                    if (x * x + y * y + z * z <= 0.0201f * 0.0201f) {
                        p.add(dropCentre + Vec3f{x, y - shift, z}, 0, {0, -V, 0});
                        ++nDrop;
                    }
        // stable ids: pool first, then the drop (same order every frame)
        (void)poolCount;
        cl.cluster(jobs, {p.position, p.phase, p.velocity, {}});
        sg.update(jobs, t, 1.0 / 60, cl, p.position, p.id, events);
        return nDrop;
    };
    std::vector<BubbleEvent> events;
    const int nDrop = frame(0.0f, events, 0.0);  // drop in the air: no impact yet
    CHECK(sg.impacts().empty());
    CHECK(events.empty());
    frame(0.12f, events, 1.0 / 60);  // drop now inside the pool's top
    REQUIRE(sg.impacts().size() == 1);
    const Impact& imp = sg.impacts()[0];
    CHECK(imp.speed == doctest::Approx(V));
    const double d = 2.0 * std::cbrt(3.0 * nDrop * dx * dx * dx / (4.0 * 3.14159265));
    CHECK(imp.diameter == doctest::Approx(d));
    CHECK(imp.regime == ImpactRegime::Irregular);
    CHECK(imp.spawned > 0);
    CHECK(events.size() == imp.spawned);
    for (auto& e : events) {
        CHECK((e.flags & kSubgrid) != 0);
        CHECK(e.position.y < surface);
    }
}

TEST_CASE("Sub-grid: bubbles ride the liquid, rise at terminal speed and pop at the surface") {
    SerialJobSystem jobs;
    BubbleClusterer cl(clusterConfig());
    auto p = mnt::pool(dx, {0.4f, 0.4f, 0.4f}, 0.3f, [](Vec3f) { return false; });
    const float flow = 0.1f;
    for (auto& v : p.velocity) v = {flow, 0, 0};
    cl.cluster(jobs, {p.position, p.phase, p.velocity, {}});
    const float surface = cl.surfaceHeightAbove({0.2f, 0.1f, 0.2f});
    CHECK(surface == doctest::Approx(0.295f));
    SubgridBubbles sg(subgridConfig());
    std::vector<BubbleEvent> events;
    const Vec3f start{0.1f, surface - 0.05f, 0.2f};
    const float R = 0.5e-3f;
    // spawn through the public path: a splash of one bubble is random in radius, so place it
    // with spawnForImpact? No: use a regular impact with zero spread in radius.
    SubgridConfig c = subgridConfig();
    c.regularRadius = R;
    c.regularSpread = 0;
    SubgridBubbles one(c);
    one.spawnForImpact(0.0, start, 4.0, 1.0e-3, events, 0.05f);
    REQUIRE(one.size() == 1);
    const double dt = 1.0 / 120;
    double t = 0;
    const double rise = terminalRiseSpeed(R, 9.81, 998.2, 1e-3);
    while (one.size() == 1 && t < 2.0) {
        t += dt;
        one.advance(t, dt, cl, events);
        if (one.size() == 1) {
            CHECK(one.positions()[0].x == doctest::Approx(start.x + flow * t).epsilon(1e-3));
            CHECK(one.positions()[0].y == doctest::Approx(start.y + rise * t).epsilon(1e-3));
        }
    }
    REQUIRE(events.size() == 2);
    CHECK(events[0].kind == BubbleEventKind::Created);
    CHECK(events[1].kind == BubbleEventKind::Popped);
    CHECK(events[1].bubbleId == events[0].bubbleId);
    CHECK((events[1].flags & kAtSurface) != 0);
    // popped when the depth reached its radius, t = (0.05 - R) / rise: inside the frame that
    // found it (dt = 8 ms), where its depth met its radius
    CHECK(events[1].time == doctest::Approx((0.05 - R) / rise).epsilon(0.002));
    CHECK(events[1].time <= t);
    CHECK(events[1].time > t - dt);
}

TEST_CASE("Sub-grid: disabled in the scene means nothing spawns") {
    SerialJobSystem jobs;
    BubbleClusterer cl(clusterConfig());
    SubgridConfig c = subgridConfig();
    c.enabled = false;
    SubgridBubbles sg(c);
    auto p = mnt::pool(dx, {0.2f, 0.2f, 0.2f}, 0.15f, [](Vec3f) { return false; });
    for (auto& v : p.velocity) v = {0, -3, 0};
    cl.cluster(jobs, {p.position, p.phase, p.velocity, {}});
    std::vector<BubbleEvent> events;
    sg.update(jobs, 0, 1.0 / 60, cl, p.position, p.id, events);
    CHECK(events.empty());
}

TEST_CASE("Sub-grid: a plunging surface sheet entrains bubbles - a resting pool does not") {
    SerialJobSystem jobs;
    BubbleClusterer cl(clusterConfig());
    SubgridConfig c = subgridConfig();
    c.splashRate = 2e6;
    SubgridBubbles sg(c);
    auto p = mnt::pool(dx, {0.4f, 0.3f, 0.4f}, 0.25f, [](Vec3f) { return false; });
    std::vector<BubbleEvent> events;
    for (int f = 0; f < 3; ++f) {
        cl.cluster(jobs, {p.position, p.phase, p.velocity, {}});
        sg.update(jobs, f / 60.0, 1.0 / 60, cl, p.position, p.id, events);
    }
    CHECK(events.empty());
    // the top layer plunges down at 2 m/s onto the resting liquid
    for (std::size_t i = 0; i < p.position.size(); ++i)
        if (p.position[i].y > 0.22f) p.velocity[i] = {0, -2, 0};
    cl.cluster(jobs, {p.position, p.phase, p.velocity, {}});
    sg.update(jobs, 0.1, 1.0 / 60, cl, p.position, p.id, events);
    CHECK(events.size() > 10);
    for (auto& e : events) CHECK(e.position.y < 0.25f);
    // A Poisson process over the frame: births spread uniformly over (0.1 - dt, 0.1], not at its end.
    const double dt = 1.0 / 60;
    double sum = 0, sum2 = 0;
    for (auto& e : events) {
        CHECK(e.time <= 0.1);
        CHECK(e.time > 0.1 - dt);
        const double u = (e.time - (0.1 - dt)) / dt;
        sum += u;
        sum2 += u * u;
    }
    const double n = double(events.size()), mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    CHECK(mean == doctest::Approx(0.5).epsilon(0.5 / std::sqrt(n) * 3 / 0.5));
    CHECK(sd == doctest::Approx(std::sqrt(1.0 / 12)).epsilon(0.3));
}

TEST_CASE("Sub-grid: an impact's bubbles are born when the drop touches the pool, inside the frame") {
    SerialJobSystem jobs;
    SubgridConfig c = subgridConfig();
    c.irregularMeanCount = 40;
    c.splashes = false;
    SubgridBubbles sg(c);
    BubbleClusterer cl(clusterConfig());
    const float surface = 0.2f, V = 8.0f, r = 0.0201f;
    const double dt = 1.0 / 60;
    float lowest = 1e9f, top = -1e9f;
    auto frame = [&](float centreY, std::vector<BubbleEvent>& events, double t) {
        auto p = mnt::pool(dx, {0.4f, 0.2f, 0.4f}, surface, [](Vec3f) { return false; });
        for (const Vec3f& q : p.position) top = std::max(top, q.y);
        for (float z = -r; z <= r; z += dx)
            for (float y = -r; y <= r; y += dx)
                for (float x = -r; x <= r; x += dx)
                    if (x * x + y * y + z * z <= r * r) {
                        p.add(Vec3f{0.2f + x, centreY + y, 0.2f + z}, 0, {0, -V, 0});
                        if (t == 0) lowest = std::min(lowest, centreY + y);
                    }
        cl.cluster(jobs, {p.position, p.phase, p.velocity, {}});
        sg.update(jobs, t, dt, cl, p.position, p.id, events);
    };
    std::vector<BubbleEvent> events;
    frame(0.3f, events, 0.0);
    frame(0.3f - V * float(dt), events, dt);  // now inside the pool's top
    REQUIRE(sg.impacts().size() == 1);
    REQUIRE(!events.empty());
    // its lowest particle, falling freely from V, came within a spacing of the pool's top one
    const double gap = lowest - top - dx, g = 9.81;
    const double contact = (std::sqrt(V * V + 2 * g * gap) - V) / g;
    REQUIRE(contact < dt);
    CHECK(sg.impacts()[0].time == doctest::Approx(contact).epsilon(1e-3));
    for (auto& e : events) CHECK(e.time == doctest::Approx(contact).epsilon(1e-3));
}
