#pragma once
// "More particles than memory allows": an estimate of the particle count and
// the memory a scene needs, made from the scene file before anything is
// allocated, checked against a budget (half the available memory by default).
//
// The estimate reads the raw JSON (after the modules' readers have checked it):
// liquid and air block volumes and drops divided by spacing^3, plus boundary
// particles on the container walls (area / spacing^2 per layer, container.layers
// or kBoundaryLayers). Bytes per particle cover the SPH columns, neighbour lists,
// the sort scratch and the other modules' per-particle data (docs/SCENES.md).
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace mn::runtime {

struct ParticleEstimate {
    double spacing = 0;           // [m]
    double liquidParticles = 0;   // blocks + drops
    double airParticles = 0;
    double boundaryParticles = 0;
    double bytes = 0;             // estimated memory [B]
    double total() const { return liquidParticles + airParticles + boundaryParticles; }
};

// Measured: resting_tank at 5 mm (180k liquid, ~66k boundary particles)
// peaked at 299 MiB resident against 19 MiB for the same scene at 2 cm; the old
// figures (640 B and 160 B, one boundary layer) were 2.4 x low.
inline constexpr double kBytesPerFluidParticle = 1600;    // columns, neighbours (~40 x 8 B), sort scratch, other modules
inline constexpr double kBytesPerBoundaryParticle = 400;  // position, volume, neighbours, grid
inline constexpr int kBoundaryLayers = 2;  // the SPH module's default: ceil(h / spacing), h = 2 spacing
inline constexpr double kMaxParticles = 2.0e9;            // 32-bit indices in the modules

ParticleEstimate estimateParticles(const nlohmann::json& scene, double defaultSpacing);
// Memory [B] for the estimate's particle counts.
double estimateBytes(const ParticleEstimate& e);

// Half of MemAvailable (or of physical memory when /proc/meminfo is absent) [B].
double defaultMemoryBudget();

// Human-readable bytes: "1.5 GiB".
std::string formatBytes(double bytes);

}  // namespace mn::runtime
