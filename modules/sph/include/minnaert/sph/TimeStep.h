#pragma once
// Adaptive time step: the smallest of
//   CFL         dt <= cfl * spacing / v_max                (fastest particle)
//   force       dt <= forceFactor * sqrt(h / a_max)        (Monaghan 1992)
//   gravity     dt <= gravityFactor * sqrt(spacing / |g|)  (the pressure solve's settling, measured)
//   viscosity   dt <= viscosityFactor * h^2 rho0 / mu      (explicit diffusion)
//   solver      e.g. WCSPH acoustic CFL dt <= cfl * h / (c + v_max)
//   forces      Force::maxTimeStep
//   extra       hooks added with Simulation::addTimeStepLimit (e.g. air displacement per step)
// clamped to [minStep, maxStep]. Mode "fixed" uses `fixedStep` (still capped by
// the limits unless `trustFixed`).
#include <string>

namespace mn::sph {

struct TimeStepConfig {
    bool adaptive = true;
    float cfl = 0.4f;
    float forceFactor = 0.25f;
    // Gravity moves a particle g dt^2 in a step, which the pressure solve must take out of
    // a column of fluid; past about 0.15 sqrt(s / g) DFSPH's relaxed Jacobi stops settling
    // a deep resting tank (5 mm spacing at 4.1 ms: 33 + 22 updates a step and 10 % peak
    // density error; 2.4 ms: 4 + 2 and 0.2 %). 0: off.
    float gravityFactor = 0.15f;
    float viscosityFactor = 0.125f;
    float minStep = 1.0e-6f;   // [s]
    float maxStep = 5.0e-3f;   // [s]
    float fixedStep = 1.0e-3f; // [s] (adaptive == false)
    bool trustFixed = false;   // fixed mode: ignore the limits (for stability experiments)
    int maxSubsteps = 10000;   // per advance() call; more throws SimulationError
};

}  // namespace mn::sph
