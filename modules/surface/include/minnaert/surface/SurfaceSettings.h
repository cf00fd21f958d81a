#pragma once
// Parameters of one surface extraction (SI units) and the scene section that
// sets them.
//
// Scene keys (section "surface", all optional):
//   enabled       bool    true   extract a surface at all
//   cellSize      [m]     -      Marching Cubes cell edge (absolute)
//   resolution    [1]     1.0    cells per particle spacing (cellSize = spacing / resolution);
//                                give cellSize or resolution, not both
//   kernelRadius  [1]     2.0    support radius of the surface kernel, in particle spacings
//   iso           [1]     0.45   iso level of the normalised liquid field (1 = full liquid)
//   blockCells    [1]     8      cells per block edge of the sparse grid
//   smoothing     [1]     16     Taubin lambda|mu iterations on the mesh, weighted (MeshSmoothing.h); 0: off
//   spray         {...}          diffuse spray, foam and bubbles (DiffuseParticles.h)
#include <string>

#include "minnaert/engine/Config.h"
#include "minnaert/surface/DiffuseParticles.h"

namespace mn::surface {

// What a scene asks for; turned into Settings once the particle spacing is known.
struct SurfaceConfig {
    bool enabled = true;
    double cellSize = 0.0;      // [m]; 0: derived from resolution
    double resolution = 1.0;    // cells per particle spacing
    double kernelRadius = 2.0;  // in particle spacings
    double iso = 0.45;          // normalised field level
    int blockCells = 8;
    int smoothing = 16;
    SprayConfig spray;
};

struct Settings {
    float particleSpacing = 0.01f;  // [m] particle volume is spacing^3
    float supportRadius = 0.02f;    // [m] surface kernel support R
    float cellSize = 0.01f;         // [m] Marching Cubes cell edge
    float iso = 0.45f;              // normalised field level in (0, 1)
    int blockCells = 8;             // cells per block edge (raised so blockCells * cellSize >= R)
    int smoothing = 0;              // Taubin iterations (MeshSmoothing.h); 0: the Marching Cubes mesh

    // Throws std::invalid_argument naming the bad field.
    void validate() const;
};

// Reads the "surface" section of a scene (finish() is called on it).
SurfaceConfig readSurfaceConfig(ConfigReader& scene);

// Settings for particles of the given spacing [m].
Settings makeSettings(const SurfaceConfig& config, double particleSpacing);

}  // namespace mn::surface
