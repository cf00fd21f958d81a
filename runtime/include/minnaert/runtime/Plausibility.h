#pragma once
// Is the run's state physically plausible? The stability classifier of the sweep
// bench (sandbox/bench/sweep/StabilityClassifier.h: energy from nowhere, runaway
// speeds, escapes, NaN, a collapsed time step) fed with every step's
// diagnostics, plus a bound on the liquid's peak density error (the classifier
// does not look at density). A run that leaves the plausible range says so in
// metrics.json ("status": "implausible", "stability": {...}) and in a warning.
// Numbers only: nothing here changes the simulation.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#if MN_HAVE_SPH
namespace mn::sph {
class Simulation;
struct Diagnostics;
}  // namespace mn::sph
#endif
namespace mn::bench {
class StabilityClassifier;
}

namespace mn::runtime {

// Peak density error (max over steps of the liquid's max(rho/rho0 - 1, 0)) above
// which a run is implausible: a particle at twice the rest density of a liquid.
// The shipped scenes peak at 0.02-0.2 (the default scene's drops: 0.2), the issue's
// DFSPH run with a trusted 0.1 s step at 3.72.
inline constexpr double kMaxPlausibleDensityError = 1.0;

class Plausibility {
public:
#if MN_HAVE_SPH
    // The energy budget from the simulation's initial state (after initialize) and
    // the scene's drops and container motion.
    explicit Plausibility(const sph::Simulation& sim);
    void observe(const sph::Diagnostics& d);
#else
    Plausibility();
#endif
    ~Plausibility();
    void observeError(const std::string& message);

    bool plausible() const;
    // Why not (empty when plausible): one line per reason.
    std::vector<std::string> problems() const;
    nlohmann::json json() const;

private:
    std::unique_ptr<bench::StabilityClassifier> classifier_;  // null without the sweep's classifier
    double releasable_ = 0;
    double peakDensityError_ = 0, peakDensityTime_ = 0;
    std::uint64_t steps_ = 0;
};

}  // namespace mn::runtime
