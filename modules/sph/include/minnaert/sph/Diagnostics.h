#pragma once
// Diagnostics of every step (always on, cheap: one parallel reduction).
#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "minnaert/sph/Particles.h"

namespace mn::sph {

struct Diagnostics {
    std::uint64_t step = 0;        // steps done
    double time = 0;               // simulated time after the step [s]
    float dt = 0;                  // last step [s]
    std::string dtLimit;           // which limit chose dt ("cfl", "force", "viscosity", "solver", "max", ...)
    float avgDensityError = 0;     // liquid: mean of max(rho/rho0 - 1, 0) at the step's start positions
    float maxDensityError = 0;     // liquid: max of the same
    float solverDensityError = 0;  // DFSPH: final predicted average density error
    int solverIterations = 0;
    int divergenceIterations = 0;
    std::uint64_t solverIterationsTotal = 0;      // summed over every step so far
    std::uint64_t divergenceIterationsTotal = 0;  // likewise
    double kineticEnergy = 0;      // sum 1/2 m v^2 [J]
    float maxSpeed = 0;            // [m/s]
    std::size_t count = 0;
    std::array<std::size_t, kPhaseCount> phaseCount{};
    std::size_t projected = 0;     // particles put back inside the walls this step
    std::size_t lost = 0;          // particles outside the container after projection (must stay 0)
    std::size_t spawned = 0;       // particles created so far by drops
    double totalMass = 0;          // [kg]
};

// Milliseconds per stage, summed since the last reset (always on, for benchmarks and UI).
struct StageTimes {
    double emit = 0, grid = 0, density = 0, divergence = 0, forces = 0, pressure = 0, integrate = 0;
    std::uint64_t steps = 0;
    double total() const { return emit + grid + density + divergence + forces + pressure + integrate; }
};

// Thrown when the simulation cannot go on (non-finite values, too many substeps);
// the message names the step and the particle.
class SimulationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace mn::sph
