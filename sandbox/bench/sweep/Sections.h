#pragma once
// The parts of bench_sweep, each writing one CSV table (docs/BENCHMARKS.md; validation and
// the stability map: docs/VALIDATION.md):
//   sweep      solver x spacing x time-step factor on the standard cases ->
//              sweep_runs.csv (one row per run) and sweep.csv (one row per run and
//              error metric, with the Pareto front of error against cost marked)
//   stability  solver x time-step factor x liquid/air density ratio -> stability.csv
//   scaling    time per particle-step from 10k particles up, 1 and 2 threads -> scaling.csv
//   sound      wave-table oscillator against an exact damped sinusoid -> sound_oscillator.csv;
//              bubble radius rules against known spheres -> sound_radius.csv
//   knobs      the same scene with and without air, bubbles, sub-grid bubbles,
//              surface, coarser spacing -> knobs.csv
//   validation the scene files of scenes/validation/ against published references
//              (ValidationSection.cpp) -> validation.csv (one row per run and metric,
//              Pareto front marked), validation_profile.csv (the tank's pressure
//              against depth), validation_front.csv (dam-break front against
//              time), validation_reference.csv (the experiments' points),
//              validation_order.csv (convergence order in the spacing),
//              validation_anchor.csv (the reference library's dam break beside ours),
//              validation_voices.csv (rendered bubble voices against Minnaert's
//              frequency, Devin's damping and the glide model; VoiceValidation.cpp),
//              validation_rise.csv, validation_rise_track.csv and
//              validation_rise_order.csv (a resolved bubble's rise against the
//              spherical-cap terminal speed, its own Pareto front and convergence
//              order; RiseValidation.cpp)
//              validation_laplace.csv (a resting bubble's pressure jump per run),
//              validation_drop.csv and validation_drop_series.csv (an oscillating
//              drop's fit per run and its elongation against time)
//              validation_impact.csv (drop impacts against the regular-entrainment band
//              in Froude-Weber space; ImpactValidation.cpp)
#include <functional>
#include <string>
#include <vector>

#include "Csv.h"

namespace mn::bench {

struct SweepOptions {
    bool quick = false;                 // tiny configuration (the test suite): seconds
    std::size_t maxParticles = 1000000;  // scaling: largest particle count
    std::vector<std::string> scenes;    // sweep: empty = all standard cases
    std::vector<std::string> solvers;   // empty = every registered pressure solver
    bool oneThread = true;              // also time every sweep run on 1 thread
    std::string sceneDir = "scenes";    // validation: where scenes/validation/ is
    std::function<void(const std::string&)> log;  // progress lines (may be empty)
};

struct SweepTables {
    CsvTable runs{{"x"}};
    CsvTable front{{"x"}};
};

SweepTables runSweep(const SweepOptions& options);
CsvTable runStabilityMap(const SweepOptions& options);
CsvTable runScaling(const SweepOptions& options);
CsvTable runOscillatorAccuracy(const SweepOptions& options);
CsvTable runRadiusAccuracy(const SweepOptions& options);
CsvTable runKnobs(const SweepOptions& options);
// The mixer's cost [ns per voice-sample] with the interpolation named ("none",
// "linear", "cubic") and a sine table of tableLength: the fastest batch of 8
// blocks of 1024 voices (64 when quick) over 2 s (1 s). NaN without the audio module.
double mixerNsPerVoiceSample(const std::string& interpolation, int tableLength, bool quick);

struct ValidationTables {
    CsvTable runs{{"x"}}, profile{{"x"}}, front{{"x"}}, reference{{"x"}}, order{{"x"}}, anchor{{"x"}};
    CsvTable voices{{"x"}};
    CsvTable rise{{"x"}}, riseTrack{{"x"}}, riseOrder{{"x"}};
    CsvTable laplace{{"x"}}, drop{{"x"}}, dropSeries{{"x"}};
    CsvTable impact{{"x"}};
};
// Runs the cases --scenes names (hydrostatic, dambreak, laplace, drop, anchor, voices, rise, impact; empty: all);
// the tables of the cases not run stay empty.
ValidationTables runValidation(const SweepOptions& options);
// The voices case alone: one row per rendered voice (VoiceValidation.cpp).
CsvTable runVoiceValidation(const SweepOptions& options);
// The rise case alone: fills tables.rise, riseTrack and riseOrder (RiseValidation.cpp).
void runRiseValidation(const SweepOptions& options, ValidationTables& tables);
// The drop-impact case alone: one row per run (ImpactValidation.cpp).
CsvTable runImpactValidation(const SweepOptions& options);
// Oguz & Prosperetti 1990's regular-entrainment band at a Froude number: the Weber
// numbers 41.3 Fr^0.179 and 48.3 Fr^0.247 (Fr = V^2 / (g d), We = rho V^2 d / sigma,
// d the drop diameter); "below", "in" or "above" for a point.
struct ImpactBand {
    double lower, upper;
};
ImpactBand impactBand(double froude);
const char* impactBandRegion(double froude, double weber);

// Default settings marked on the charts.
inline constexpr const char* kDefaultSolver = "dfsph";
inline constexpr double kDefaultDtFactor = 1.0;

}  // namespace mn::bench
