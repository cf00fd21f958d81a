#include <doctest/doctest.h>

#include <cmath>

#include "CaseRunner.h"
#include "StabilityClassifier.h"

using namespace mn::bench;

namespace {
// 1000 kg of water in a 0.25 m container: it can release m g H = 2452 J.
EnergyBudget budget() {
    EnergyBudget b;
    b.mass = 1000;
    b.height = 0.25;
    return b;
}
StepSample sample(std::uint64_t step, double ke, double vmax = 1.0, std::size_t lost = 0) {
    StepSample s;
    s.step = step;
    s.time = 1e-3 * double(step);
    s.dt = 1e-3;
    s.kineticEnergy = ke;
    s.maxSpeed = vmax;
    s.lost = lost;
    return s;
}
}  // namespace

TEST_CASE("classifier: a sloshing series that stays within the energy budget is stable") {
    StabilityClassifier c(budget());
    for (int i = 0; i < 1000; ++i) c.observe(sample(std::uint64_t(i), 1200 + 1000 * std::sin(0.01 * i), 2.0));
    CHECK(c.stable());
    CHECK(c.reason() == "stable");
    CHECK(c.peakEnergyRatio() < 1.0);
}

TEST_CASE("classifier: NaN, escape and runaway energy are each flagged with the step") {
    {
        StabilityClassifier c(budget());
        c.observe(sample(1, 10));
        c.observe(sample(2, NAN));
        CHECK(c.verdict() == Verdict::NaN);
        CHECK(c.failStep() == 2);
        c.observe(sample(3, 10));  // the first failure sticks
        CHECK(c.verdict() == Verdict::NaN);
    }
    {
        StabilityClassifier c(budget());
        c.observe(sample(1, 10, 1.0, 3));
        CHECK(c.verdict() == Verdict::Escape);
        CHECK(c.reason().find("3 particle") != std::string::npos);
    }
    {
        // Energy doubling every 10 steps: runaway once above 2 x 2452 J.
        StabilityClassifier c(budget());
        std::uint64_t failed = 0;
        for (int i = 0; i < 400 && c.stable(); ++i) {
            c.observe(sample(std::uint64_t(i), 1.0 * std::pow(2.0, i / 10.0), 1.0));
            failed = std::uint64_t(i);
        }
        CHECK(c.verdict() == Verdict::RunawayEnergy);
        // 2^(i/10) > 4904 first at i = 123
        CHECK(failed == 123);
    }
    {
        // A single particle far faster than free fall through the container.
        StabilityClassifier c(budget());
        c.observe(sample(1, 10, 10.0 * std::sqrt(2 * 9.81 * 0.25) + 0.1));
        CHECK(c.verdict() == Verdict::RunawayEnergy);
    }
    {
        StabilityClassifier c(budget());
        c.observeError("sph: step 5: particle row 3 became non-finite", true);
        CHECK(c.verdict() == Verdict::NaN);
        StabilityClassifier d(budget());
        d.observeError("more than 10000 substeps", false);
        CHECK(d.verdict() == Verdict::Stalled);
    }
}

TEST_CASE("classifier on real runs: a huge fixed time step is unstable, the default adaptive step is stable") {
    CaseSpec s;
    s.scene = "dambreak";
    s.solver = "wcsph";
    s.spacing = 0.015;
    s.duration = 0.2;
    s.threads = 2;
    const CaseResult stable = runCase(s);
    CHECK_MESSAGE(stable.verdict == Verdict::Stable, stable.reason);
    CHECK(stable.simulatedSeconds == doctest::Approx(0.2).epsilon(1e-3));

    s.fixedStep = 0.02;  // ~100 x the acoustic CFL step of this scene
    const CaseResult unstable = runCase(s);
    CHECK_MESSAGE(unstable.verdict != Verdict::Stable, unstable.reason);
    MESSAGE("huge fixed step: " << unstable.reason);
}

namespace {
// A pool's liquid at rest: speeds before settleTime are free, after it they must stay calm.
StepSample restSample(std::uint64_t step, double vLiquid, double keLiquid) {
    StepSample s = sample(step, keLiquid, vLiquid);
    s.maxLiquidSpeed = vLiquid;
    s.liquidKineticEnergy = keLiquid;
    return s;
}
StabilityCriteria restCriteria() {
    StabilityCriteria c;
    c.settleTime = 0.5;   // sample(): t = 1 ms x step
    c.calmSpeed = 0.05;
    c.calmEnergy = 1e-3;
    return c;
}
}  // namespace

TEST_CASE("classifier rest check: calm after the settle time is stable, motion or growing energy is restless") {
    {
        // Sloshing at 0.3 m/s while settling, then decaying below 5 cm/s: stable.
        StabilityClassifier c(budget(), restCriteria());
        for (int i = 0; i < 1000; ++i) {
            const double v = i < 500 ? 0.3 : 0.04 * std::exp(-0.005 * (i - 500));
            c.observe(restSample(std::uint64_t(i), v, 10 * v * v));
        }
        CHECK(c.finish() == Verdict::Stable);
        CHECK(c.calmMaxSpeed() == doctest::Approx(0.04));
    }
    {
        // A liquid particle at 6 cm/s after the settle time: restless, at that step.
        StabilityClassifier c(budget(), restCriteria());
        for (int i = 0; i < 1000 && c.stable(); ++i) c.observe(restSample(std::uint64_t(i), i == 700 ? 0.06 : 0.01, 1e-4));
        CHECK(c.verdict() == Verdict::Restless);
        CHECK(c.failStep() == 700);
        CHECK(c.reason().find("0.06 m/s") != std::string::npos);
    }
    {
        // Speeds below the bound but energy growing above the floor: restless at the end.
        StabilityClassifier c(budget(), restCriteria());
        for (int i = 0; i < 1000; ++i) c.observe(restSample(std::uint64_t(i), 0.03, 1e-3 * (1 + 1e-3 * i)));
        CHECK(c.stable());
        CHECK(c.finish() == Verdict::Restless);
        CHECK(c.reason().find("does not decay") != std::string::npos);
        // The same growth below the floor is round-off at rest: stable.
        StabilityClassifier d(budget(), restCriteria());
        for (int i = 0; i < 1000; ++i) d.observe(restSample(std::uint64_t(i), 0.001, 1e-6 * (1 + 1e-3 * i)));
        CHECK(d.finish() == Verdict::Stable);
    }
    {
        // A run that ends before the settle time cannot show that it calms.
        StabilityClassifier c(budget(), restCriteria());
        for (int i = 0; i < 100; ++i) c.observe(restSample(std::uint64_t(i), 0.001, 1e-6));
        CHECK(c.finish() == Verdict::Restless);
        // Without a settle time the check is off: fast liquid is no failure by itself.
        StabilityClassifier d(budget());
        for (int i = 0; i < 1000; ++i) d.observe(restSample(std::uint64_t(i), 1.0, 1.0));
        CHECK(d.finish() == Verdict::Stable);
    }
}

TEST_CASE("rest case on real runs: the default DFSPH pool with trapped air calms, factor 8 does not") {
    CaseSpec s;
    s.scene = "rest";
    s.solver = "dfsph";
    s.spacing = 0.01;
    s.duration = kRestDuration;
    s.settleTime = kRestSettleTime;
    s.threads = 2;
    s.wallLimit = 600;
    const CaseResult calm = runCase(s);
    CHECK_MESSAGE(calm.verdict == Verdict::Stable, calm.reason);
    CHECK(calm.simulatedSeconds == doctest::Approx(kRestDuration).epsilon(1e-3));
    CHECK(calm.calmMaxSpeed <= 0.05);
    CHECK(calm.air == 0);  // the trapped air rose and left; the calm pool made none
    MESSAGE("rest, dfsph factor 1: largest liquid speed after " << kRestSettleTime << " s: " << calm.calmMaxSpeed
                                                                << " m/s");
    s.dtFactor = 8;
    const CaseResult restless = runCase(s);
    CHECK_MESSAGE(restless.verdict == Verdict::Restless, restless.reason);
    MESSAGE("rest, dfsph factor 8: " << restless.reason);
}
