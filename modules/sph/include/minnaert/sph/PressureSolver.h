#pragma once
// Pressure solvers, one per file under modules/sph/src/solvers/, chosen by name
// in the scene (solver.method) through one registration table
// (src/solvers/SolverRegistry.cpp):
//   "wcsph" weakly compressible, the thesis's state equation p = k (rho - rho0)
//           (3.10, 3.19, 3.20) and pressure force 3.12
//   "tait"  weakly compressible with Tait's equation p = B ((rho/rho0)^gamma - 1),
//           B = rho0 c^2 / gamma (Becker & Teschner 2007)
//   "dfsph" divergence-free SPH (Bender & Koschier 2015/2017): divergence solve
//           and constant-density solve to a configurable average density error
//
// Order inside one step (Simulation::step):
//   grid -> density (+ boundary) -> solver.prepare -> forces (acceleration)
//   -> v += dt a -> solver.divergenceSolve -> solver.pressureSolve -> x += dt v -> clamp
// A weakly compressible solver computes pressure and adds its velocity change in
// pressureSolve; DFSPH makes the predicted velocity divergence-free in
// divergenceSolve (that projection carries the pressure that holds the liquid up) and
// removes the density drift in pressureSolve.
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "minnaert/sph/Force.h"

namespace mn::sph {

enum class DensityEstimate {
    Mass,    // rho_i = sum_j m_j W_ij (thesis 3.3)
    Number,  // rho_i = m_i sum_j W_ij (Solenthaler & Pajarola 2008, eq. 4; for large density ratios)
};

struct SolverConfig {
    std::string method = "dfsph";
    float tolerance = 0.001f;            // DFSPH: average density error to reach (fraction of rho0)
    float divergenceTolerance = 0.1f;    // DFSPH: average max(D rho/Dt, 0) / rho0 to reach [1/s]
    float maxErrorFactor = 4.0f;         // DFSPH: and no particle's error above this times the tolerance ...
    float maxErrorRelative = 0.1f;       // ... or, if larger, this share of its rate scale |v| / h
    int minIterations = 2;
    int maxIterations = 100;
    float relaxation = 0.5f;             // DFSPH Jacobi relaxation omega (IISPH uses 0.5)
    float chebyshevRho = 0.9f;           // DFSPH: Chebyshev acceleration's spectral radius (0: off)
    bool divergenceSolve = true;
    bool warmStart = true;
    float warmStartScale = 0.0f;         // DFSPH: share of last step's multipliers kept (density solve)
    bool wallPressure = true;            // DFSPH: wall samples carry their own pressure (WallConstraints.h)
    bool gradientCorrection = false;     // DFSPH: kernel-gradient correction of the pressure terms
    bool gradientSmoothing = true;       // with it: L averaged over the neighbourhood (energy-safe)
    float speedOfSound = 0;              // WCSPH/Tait [m/s]; 0 = 10 sqrt(2 g H) from the scene
    float taitExponent = 7.0f;           // gamma
    bool clampNegativePressure = true;   // WCSPH: p = max(p, 0) (no tensile instability)
    DensityEstimate densityEstimate = DensityEstimate::Mass;
    float supportFactor = 2.0f;          // h = supportFactor * spacing
    int reorderInterval = 16;            // steps between spatial reorders (0: never)
};

struct SolverStats {
    int iterations = 0;           // density solve iterations of the last step
    int divergenceIterations = 0;
    float densityError = 0;       // final predicted average density error (fraction)
    float divergenceError = 0;
};

class PressureSolver {
public:
    virtual ~PressureSolver() = default;
    virtual const char* name() const = 0;
    // After densities are computed (solver scratch, factors).
    virtual void prepare(ForceContext& /*ctx*/) {}
    // After v += dt a (DFSPH: divergence solve).
    virtual void divergenceSolve(ForceContext& /*ctx*/) {}
    // After divergenceSolve: pressure (WCSPH: p and its velocity change; DFSPH: density solve).
    virtual void pressureSolve(ForceContext& ctx) = 0;
    // Largest stable step [s] (WCSPH: acoustic CFL).
    virtual float maxTimeStep(const ForceContext& /*ctx*/, float /*maxSpeed*/) const {
        return std::numeric_limits<float>::infinity();
    }
    const SolverStats& stats() const { return stats_; }
    // Pressure of each boundary particle [Pa] (container().boundary() order), if the
    // solver computes one (DFSPH with wallPressure); empty otherwise.
    virtual std::span<const float> boundaryPressure() const { return {}; }

protected:
    SolverStats stats_{};
};

using PressureSolverCreator = std::unique_ptr<PressureSolver> (*)(const SolverConfig&);
struct PressureSolverMethod {
    const char* name;
    PressureSolverCreator create;
    const char* description;
};
const std::vector<PressureSolverMethod>& pressureSolverMethods();
std::vector<std::string> pressureSolverNames();
// Throws std::invalid_argument listing the valid names.
std::unique_ptr<PressureSolver> makePressureSolver(const SolverConfig& config);

}  // namespace mn::sph
