#pragma once
// Non-pressure forces: one force per file under modules/sph/src/forces/, named
// after the method (Gravity, Viscosity_Thesis, later SurfaceTension_Thesis,
// Buoyancy_Thesis ...), each behind this small interface, and ONE registration
// table from method name to creator (src/forces/ForceRegistry.cpp). Adding a
// method = one new file + one line in that table (CMake globs src/*/*.cpp).
//
// A force ADDS accelerations [m/s^2] into ctx.particles.acceleration, which the
// simulation zeroes before the force pass. Forces run in registration order on
// the current step's densities and neighbour lists (air-air pairs are already
// left out of the lists, thesis table 3.1); a force that needs other pairs
// can use ctx.grid (the fluid grid of this step, built on positions).
// Parallel loops go through ctx.jobs; results must not depend on the thread
// count (no atomics on floats; write only row i in the body for particle i).
#include <limits>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/engine/Math.h"
#include "minnaert/engine/Storage.h"
#include "minnaert/engine/Trace.h"
#include "minnaert/sph/Container.h"
#include "minnaert/sph/Kernels.h"
#include "minnaert/sph/NeighbourGrid.h"
#include "minnaert/sph/NeighbourLists.h"
#include "minnaert/sph/Particles.h"

namespace mn::sph {

struct ForceContext {
    JobSystem& jobs;
    Trace* trace;                        // may be null
    Table& table;                        // the "particles" table (for a force's own columns)
    ParticleView particles;              // position, velocity, acceleration, density, pressure, phase
    const PhaseTable& phases;
    const Kernels& kernels;              // kernels.supportRadius = h
    const NeighbourGrid& grid;           // fluid grid of this step
    const NeighbourLists& neighbours;    // fluid-fluid lists (interacting pairs only)
    const NeighbourLists& boundaryNeighbours;  // fluid-boundary lists
    const Container& container;          // container.boundary(): positions, velocities, volumes
    Vec3f gravity;                       // [m/s^2]
    float spacing;                       // initial particle spacing [m]
    float dt;                            // this step [s]
    double time;                         // at the start of the step [s]
    std::uint64_t step;
};

class Force {
public:
    virtual ~Force() = default;
    virtual const char* name() const = 0;
    // Adds this force's acceleration into ctx.particles.acceleration.
    virtual void apply(ForceContext& ctx) = 0;
    // Largest stable step this force allows [s] (time-step hook); inf = no limit.
    virtual float maxTimeStep(const ForceContext& /*ctx*/) const {
        return std::numeric_limits<float>::infinity();
    }
    // Before the first step: registers the columns of `table` this force keeps (a column
    // added during the step would change the table under sph.forces) and names the
    // resources it writes beyond the acceleration ("particles.<column>"), which the
    // simulation adds to sph.forces' declared access.
    virtual void declare(Table& /*table*/, std::vector<std::string>& /*writes*/) {}
};

// Parameters handed to a creator: named numbers (SI) and vectors, filled by
// whoever reads the scene section of that force.
struct ForceParameters {
    std::unordered_map<std::string, double> numbers;
    std::unordered_map<std::string, Vec3f> vectors;
    double number(const std::string& key, double fallback) const {
        auto it = numbers.find(key);
        return it == numbers.end() ? fallback : it->second;
    }
    Vec3f vector(const std::string& key, Vec3f fallback) const {
        auto it = vectors.find(key);
        return it == vectors.end() ? fallback : it->second;
    }
};

// A force chosen by method name, as in a scene file.
struct ForceSpec {
    std::string method;           // a name in forceMethodNames()
    ForceParameters parameters;
};

using ForceCreator = std::unique_ptr<Force> (*)(const ForceParameters&);

struct ForceMethod {
    const char* name;
    ForceCreator create;
    const char* description;
};

// The registration table (src/forces/ForceRegistry.cpp).
const std::vector<ForceMethod>& forceMethods();
std::vector<std::string> forceMethodNames();
// Throws std::invalid_argument listing the valid names for an unknown method.
std::unique_ptr<Force> makeForce(const ForceSpec& spec);

}  // namespace mn::sph
