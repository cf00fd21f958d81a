#pragma once
// The standard cases of the benchmark, as scene files (JSON text read through
// the modules' own readers, so a case runs exactly what a user's scene would).
// Small on purpose (a default sweep runs some hundred cases on 2 cores):
//   tank      resting tank: a box 0.10 x 0.15 x 0.10 m filled 0.10 m deep; error =
//             hydrostatic pressure against rho0 g depth, and density error
//   dambreak  a 0.08 x 0.10 x 0.06 m water column at one end of a 0.30 x 0.15 x 0.06 m
//             box; error = density error, energy drift, front against a finer run
//   bubble    a 1.5 cm radius ball of air 3.5 cm above the floor of a 0.08 x 0.12 x
//             0.08 m tank filled 0.10 m deep, rising; error = bubble count and radius
//             against a finer run
//   drop      a 1.2 cm drop falling at 1.5 m/s from 9 cm into a 0.12 x 0.12 x 0.12 m
//             pool filled 5 cm deep, entraining air; error = bubble count and radius
//             against a finer run
//   rest      a pool nobody disturbs: a 0.12 x 0.16 x 0.12 m box filled 8 cm deep with a
//             1.5 cm ball of trapped air 3 cm above the floor, entrainment on; the air
//             rises and leaves, and the pool must then calm (the stability map's rest
//             check, CaseSpec::settleTime)
// A case may instead name a scene file (CaseSpec::sceneFile, the validation cases
// of scenes/validation/), or carry a scene made in code (CaseSpec::sceneObject, the
// drop-impact grid): the scene is read as it stands, with its spacing and
// solver method replaced by the spec's; its energy budget, liquid height and
// length come from its container and the bounding box of its box and sphere fluid blocks.
// SI units. The time-step factor multiplies the step the adaptive controller
// chooses (CaseRunner): 1 is the modules' default.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "StabilityClassifier.h"

namespace mn::bench {

struct CaseSpec {
    std::string scene = "tank";   // tank | dambreak | bubble | drop | rest, or a label when sceneFile is set
    std::string sceneFile;        // a scene JSON file to run instead of the built-in case
    nlohmann::json sceneObject = nullptr;  // or a scene given whole (not null: run as a scene file is)
    bool hydrostatic = false;     // measure the hydrostatic pressure error (always for "tank")
    std::string solver = "dfsph"; // a name of mn::sph::pressureSolverNames()
    double spacing = 0.01;        // particle spacing [m]
    double dtFactor = 1.0;        // multiplies the adaptive time step
    double fixedStep = 0;         // > 0: fixed step [s] with the limits ignored (stability experiments)
    double densityRatio = 0;      // liquid/air rest density; 0: real air (998.2 / 1.204)
    double duration = 0.5;        // simulated time [s]
    unsigned threads = 2;
    bool air = true;              // bubble/drop: air phase on (off: liquid only)
    bool bubbles = false;         // cluster + track bubbles every frame
    bool subgrid = false;         // sub-grid bubbles every frame (needs bubbles)
    bool surface = false;         // extract the liquid surface every frame
    double frame = 1.0 / 60.0;    // [s] frame for per-frame systems
    double wallLimit = 120;       // [s] stop a run slower than this (verdict "stalled")
    double settleTime = 0;        // > 0: rest check from this time on (verdict "restless"; StabilityClassifier.h)
    double calmSpeed = 0.05;      // [m/s] rest check: the liquid's largest speed allowed after settleTime
};

const std::vector<std::string>& sceneNames();
// Throws std::invalid_argument for an unknown scene name, std::runtime_error naming
// the file when a scene file cannot be read or parsed.
nlohmann::json sceneJson(const CaseSpec& spec);
// Energy the scene can release (for the stability classifier).
EnergyBudget sceneBudget(const CaseSpec& spec);
// Height of the liquid before it moves [m] (energy drift is relative to M g of it).
double fluidHeight(const CaseSpec& spec);
// Volume of the liquid block (drops excluded) [m^3].
double liquidVolume(const CaseSpec& spec);
// Length of the container along x [m] (dam-break front error is relative to it).
double containerLength(const CaseSpec& spec);
// Liquid rest density of every case [kg/m^3].
inline constexpr double kLiquidRestDensity = 998.2;
inline constexpr double kAirRestDensity = 1.204;
// The rest case's check: calm from kRestSettleTime on, over a run of kRestDuration [s]
// (the trapped air has risen and left by about 0.5 s; the pool then has 0.3 s to calm).
inline constexpr double kRestSettleTime = 0.8;
inline constexpr double kRestDuration = 1.3;

}  // namespace mn::bench
