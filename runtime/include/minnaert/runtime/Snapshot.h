#pragma once
// A copy of the particle columns at one moment (SceneRunner::snapshot), for
// writers such as the sandbox's VTK snapshots.
#include <cstdint>
#include <vector>

#include "minnaert/engine/Math.h"

namespace mn::runtime {

// Columns of one snapshot (all of the same length, or empty when not known).
struct ParticleSnapshot {
    std::vector<Vec3f> position;   // [m]
    std::vector<Vec3f> velocity;   // [m/s]
    std::vector<std::uint8_t> phase;  // 0 liquid, 1 air
    std::vector<float> pressure;   // [Pa]
    std::vector<float> density;    // [kg/m^3]
    std::vector<std::int32_t> bubble;  // bubble id, -1 none
    std::size_t size() const { return position.size(); }
    void clear();
};

}  // namespace mn::runtime
