#include "StabilityClassifier.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mn::bench {

const char* verdictName(Verdict v) {
    switch (v) {
        case Verdict::Stable: return "stable";
        case Verdict::NaN: return "nan";
        case Verdict::Escape: return "escape";
        case Verdict::RunawayEnergy: return "runaway_energy";
        case Verdict::Stalled: return "stalled";
        case Verdict::Restless: return "restless";
    }
    return "?";
}

double EnergyBudget::freeFallSpeed() const { return std::sqrt(2.0 * gravity * std::max(height, 0.0)); }

StabilityClassifier::StabilityClassifier(EnergyBudget budget, StabilityCriteria criteria)
    : budget_(budget), criteria_(criteria) {}

void StabilityClassifier::fail(Verdict v, const StepSample& s, std::string why) {
    if (verdict_ != Verdict::Stable) return;
    verdict_ = v;
    failStep_ = s.step;
    failTime_ = s.time;
    char at[96];
    std::snprintf(at, sizeof at, " at step %llu, t = %.4g s", static_cast<unsigned long long>(s.step), s.time);
    reason_ = std::string(verdictName(v)) + ": " + why + at;
}

Verdict StabilityClassifier::observe(const StepSample& s) {
    ++samples_;
    last_ = s;
    if (verdict_ != Verdict::Stable) return verdict_;
    if (!std::isfinite(s.kineticEnergy) || !std::isfinite(s.maxSpeed) || !std::isfinite(s.dt) ||
        !std::isfinite(s.time)) {
        fail(Verdict::NaN, s, "non-finite diagnostics");
        return verdict_;
    }
    if (s.lost > 0) {
        fail(Verdict::Escape, s, std::to_string(s.lost) + " particle(s) left the container");
        return verdict_;
    }
    const double budget = budget_.releasable() + criteria_.energyFloor;
    const double ratio = s.kineticEnergy / budget;
    peakEnergyRatio_ = std::max(peakEnergyRatio_, ratio);
    if (ratio > criteria_.energyFactor) {
        char why[128];
        std::snprintf(why, sizeof why, "kinetic energy %.3g J = %.3g x the releasable %.3g J", s.kineticEnergy, ratio,
                      budget);
        fail(Verdict::RunawayEnergy, s, why);
        return verdict_;
    }
    const double speedLimit = criteria_.speedFactor * budget_.freeFallSpeed() + budget_.initialMaxSpeed;
    if (s.maxSpeed > speedLimit) {
        char why[128];
        std::snprintf(why, sizeof why, "max speed %.3g m/s above %.3g m/s", s.maxSpeed, speedLimit);
        fail(Verdict::RunawayEnergy, s, why);
        return verdict_;
    }
    if (criteria_.settleTime > 0 && s.time >= criteria_.settleTime && std::isfinite(s.maxLiquidSpeed)) {
        calmMaxSpeed_ = std::max(calmMaxSpeed_, s.maxLiquidSpeed);
        calmEnergy_.push_back({s.time, s.liquidKineticEnergy});
        if (s.maxLiquidSpeed > criteria_.calmSpeed) {
            char why[160];
            std::snprintf(why, sizeof why, "liquid moves at %.3g m/s after the settle time %.3g s (calm: <= %.3g m/s)",
                          s.maxLiquidSpeed, criteria_.settleTime, criteria_.calmSpeed);
            fail(Verdict::Restless, s, why);
        }
    }
    return verdict_;
}

Verdict StabilityClassifier::finish() {
    if (verdict_ != Verdict::Stable || !(criteria_.settleTime > 0)) return verdict_;
    if (calmEnergy_.size() < 4) {
        fail(Verdict::Restless, last_, "the run ended before the rest check's settle time");
        return verdict_;
    }
    // Mean liquid kinetic energy over the first and the last half of the time after settling.
    const double tMid = 0.5 * (calmEnergy_.front().first + calmEnergy_.back().first);
    double a = 0, b = 0;
    int na = 0, nb = 0;
    for (const auto& [t, e] : calmEnergy_) (t < tMid ? (a += e, ++na) : (b += e, ++nb));
    a /= std::max(na, 1), b /= std::max(nb, 1);
    if (b > a && b > criteria_.calmEnergy) {
        char why[160];
        std::snprintf(why, sizeof why, "liquid kinetic energy does not decay after the settle time (%.3g J -> %.3g J)",
                      a, b);
        fail(Verdict::Restless, last_, why);
    }
    return verdict_;
}

Verdict StabilityClassifier::observeError(const std::string& message, bool nonFinite) {
    StepSample s = last_;
    s.step += 1;
    std::string m = message.size() > 160 ? message.substr(0, 160) + "..." : message;
    fail(nonFinite ? Verdict::NaN : Verdict::Stalled, s, "simulation stopped (" + m + ")");
    return verdict_;
}

}  // namespace mn::bench
