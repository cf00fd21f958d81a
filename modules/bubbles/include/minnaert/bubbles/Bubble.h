#pragma once
// One resolved bubble of one frame: a connected group of grid cells holding
// trapped air particles (thesis 4.2.1) and what we measure on it.
#include <cstdint>

#include "minnaert/engine/Math.h"

namespace mn::bubbles {

inline constexpr std::uint32_t kNoBubble = ~0u;

struct Bubble {
    std::uint32_t id = 0;             // persistent id given by the tracker (0 = not tracked yet)
    std::uint32_t particleCount = 0;  // air particles
    std::uint32_t cellCount = 0;      // grid cells
    float volume = 0;                 // air volume [m^3]: what its particles carry (ClusterInput::volumes),
                                      // else count * air particle volume
    float radiusVolume = 0;           // volume-equivalent sphere (3 V / (4 pi))^(1/3) [m]
    float radiusFarthest = 0;         // thesis 4.2.2: half the largest distance between two
                                      // of its air particles [m] (0 for a single particle)
    Vec3f centre{};                   // centroid of its air particles [m]
    Vec3f farthestMidpoint{};         // thesis 4.2.2 position: midpoint of the farthest pair [m]
    Vec3f velocity{};                 // mean air particle velocity [m/s]
    float depth = 0;                  // centre below the free surface above it [m] (>= 0)
    float coverage = 1;               // fraction of its cell columns with liquid directly above
    float enclosure = 1;              // fraction of its boundary cell faces touching liquid/solid
};

}  // namespace mn::bubbles
