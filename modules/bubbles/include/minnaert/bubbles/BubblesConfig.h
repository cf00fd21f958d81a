#pragma once
// Configuration of the bubbles pipeline and its scene keys.
//
// Scene (all optional; see docs/BUBBLES.md):
//   "bubbles": { "enabled": true, "criterion": "enclosed" | "pressure" | "all",
//                "minParticles": 1, "minCoverage": 0.9, "minEnclosure": 0.5,
//                "pressureThreshold": 0, "cellSize": 2*spacing, "radius": "volume" | "farthest",
//                "popSurfaceDepth": 0.02,
//                "subgrid": { "enabled": true, "drops": true, "splashes": true,
//                             "maxDropParticles": 400, "regularRadius": 0.00022, "regularSpread": 0.15,
//                             "irregularMeanCount": 2, "splashSpeed": 0.5, "splashRate": 20000,
//                             "minRadius": 0.0001, "hinzeRadius": 0.001, "maxRadius": 0.005,
//                             "smallSlope": 1.5, "largeSlope": 3.333, "maxBubbles": 4096,
//                             "maxLifetime": 10, "seed": 1 },
//                "excitation": { "created": 1, "split": 0.3, "merged": 0.3, "popped": 0.1,
//                                "submergedOnly": true, "retrigger": 0.25 } }
//   "acoustics": see minnaert/acoustics/BubbleAcoustics.h
// Also read from the root (owned by the sph module, same defaults): "spacing"
// (particle volumes spacing^3, default cell size 2 spacing) and "gravity" (the up axis).
// A host that knows the SPH support radius may overwrite cluster.cellSize.
#include <cstddef>

#include "minnaert/acoustics/BubbleAcoustics.h"
#include "minnaert/bubbles/BubbleClusterer.h"
#include "minnaert/bubbles/BubbleTracker.h"
#include "minnaert/bubbles/Excitation.h"
#include "minnaert/bubbles/SubgridBubbles.h"

namespace mn {
class ConfigReader;
}

namespace mn::bubbles {

struct BubblesConfig {
    bool enabled = true;
    ClusterConfig cluster{};
    TrackerConfig tracker{};
    SubgridConfig subgrid{};
    ExcitationConfig excitation{};
    acoustics::AcousticsConfig acoustics{};
};

// Reads `bubbles` and `acoustics` (and `spacing`, `gravity`) from the scene root.
// Throws mn::ConfigError naming file and field.
BubblesConfig readBubblesConfig(ConfigReader& scene);

// Sets the fields that follow from the particle spacing [m] (particle volumes,
// cell size 2 spacing, Farthest-rule floor) and the up axis from gravity.
void applySpacing(BubblesConfig& config, float spacing);
void applyGravity(BubblesConfig& config, Vec3f gravity);

}  // namespace mn::bubbles
