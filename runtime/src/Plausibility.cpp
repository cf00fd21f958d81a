#include "minnaert/runtime/Plausibility.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#if MN_HAVE_STABILITY
#include <StabilityClassifier.h>
#endif
#if MN_HAVE_SPH
#include <minnaert/sph/Diagnostics.h>
#include <minnaert/sph/Simulation.h>
#endif

namespace mn::runtime {

#if MN_HAVE_SPH
Plausibility::Plausibility(const sph::Simulation& sim) {
#if MN_HAVE_STABILITY
    const sph::SceneConfig& c = sim.config();
    const auto& phases = c.phases;
    const sph::ParticleView P = sim.view();
    bench::EnergyBudget b;
    double v2max = 0;
    for (std::size_t i = 0; i < P.count; ++i) {
        const double m = phases[P.phase[i]].particleMass;
        const double v2 = lengthSquared(P.velocity[i]);
        b.mass += m;
        b.initialKinetic += 0.5 * m * v2;
        v2max = std::max(v2max, v2);
    }
    b.initialMaxSpeed = std::sqrt(v2max);
    // Drops come later: their mass (and their speed) is in the budget from the start.
    const double rho = phases[sph::kLiquid].restDensity;
    for (const sph::Drop& d : c.drops) {
        const double m = rho * 4.0 / 3.0 * std::numbers::pi * double(d.radius) * d.radius * d.radius;
        const double v2 = lengthSquared(d.velocity);
        b.mass += m;
        b.initialKinetic += 0.5 * m * v2;
        b.initialMaxSpeed = std::max(b.initialMaxSpeed, std::sqrt(v2));
    }
    b.gravity = std::max(double(length(c.gravity)), 1e-6);
    b.height = c.container.shape == sph::ContainerShape::Box ? c.container.size.y : c.container.height;
    // A shaken container does work: the liquid may move at twice the walls' top speed.
    const sph::ContainerMotion& mo = c.container.motion;
    const double extent = c.container.shape == sph::ContainerShape::Box
                              ? 0.5 * length(c.container.size)
                              : std::hypot(double(c.container.radius), double(c.container.height));
    const double wall = 2 * std::numbers::pi * (double(mo.translationFrequency) * length(mo.translationAmplitude) +
                                                double(mo.rotationFrequency) * std::fabs(mo.rotationAmplitude) * extent);
    b.extraEnergy = 0.5 * b.mass * (2 * wall) * (2 * wall);
    b.initialMaxSpeed += 2 * wall;
    releasable_ = b.releasable();
    classifier_ = std::make_unique<bench::StabilityClassifier>(b);
#else
    (void)sim;
#endif
}

void Plausibility::observe(const sph::Diagnostics& d) {
    ++steps_;
    if (d.maxDensityError > peakDensityError_ || !std::isfinite(d.maxDensityError)) {
        peakDensityError_ = d.maxDensityError;
        peakDensityTime_ = d.time;
    }
#if MN_HAVE_STABILITY
    bench::StepSample s;
    s.step = d.step;
    s.time = d.time;
    s.dt = d.dt;
    s.kineticEnergy = d.kineticEnergy;
    s.maxSpeed = d.maxSpeed;
    s.lost = d.lost;
    classifier_->observe(s);
#endif
}
#else
Plausibility::Plausibility() = default;
#endif

Plausibility::~Plausibility() = default;

void Plausibility::observeError(const std::string& message) {
#if MN_HAVE_STABILITY
    if (classifier_) {
        const bool nonFinite = message.find("non-finite") != std::string::npos ||
                               message.find("nan") != std::string::npos || message.find("inf") != std::string::npos;
        classifier_->observeError(message, nonFinite);
    }
#else
    (void)message;
#endif
}

bool Plausibility::plausible() const { return problems().empty(); }

std::vector<std::string> Plausibility::problems() const {
    std::vector<std::string> p;
#if MN_HAVE_STABILITY
    if (classifier_ && !classifier_->stable()) p.push_back("unstable run: " + classifier_->reason());
#endif
    if (!(peakDensityError_ <= kMaxPlausibleDensityError)) {
        std::ostringstream o;
        o.precision(3);
        o << "peak density error " << 100 * peakDensityError_ << " % at t = " << peakDensityTime_
          << " s, above the plausible " << 100 * kMaxPlausibleDensityError
          << " % (the time step or the solver's tolerance is too loose)";
        p.push_back(o.str());
    }
    return p;
}

nlohmann::json Plausibility::json() const {
    nlohmann::json j;
    j["plausible"] = plausible();
    j["steps"] = steps_;
    j["peakDensityError"] = std::isfinite(peakDensityError_) ? peakDensityError_ : -1.0;
    j["densityErrorLimit"] = kMaxPlausibleDensityError;
#if MN_HAVE_STABILITY
    if (classifier_) {
        j["verdict"] = bench::verdictName(classifier_->verdict());
        j["reason"] = classifier_->reason();
        j["peakEnergyRatio"] = std::isfinite(classifier_->peakEnergyRatio()) ? classifier_->peakEnergyRatio() : -1.0;
        j["releasableEnergy"] = releasable_;
    }
#endif
    j["problems"] = problems();
    return j;
}

}  // namespace mn::runtime
