#pragma once
// Liquid surface from SPH particles: sparse, parallel Marching Cubes.
//
// Field: the thesis's density field (3.3) with the poly6 kernel of Mueller et
// al. 2003, divided by the rest density, so it reads 1 inside the liquid and 0
// away from it (a smoothed colour field, thesis 3.14, with liquid weight 1 and
// air weight 0):
//     phi(x) = sum_j w_j V W_poly6(x - x_j, R),   V = spacing^3.
// The surface is phi = iso; normals are -grad phi / |grad phi| (thesis 3.22),
// the gradient taken analytically from the kernel. The support radius R may
// be larger than the SPH smoothing length to smooth the particles' bumps.
// Rejected: Zhu & Bridson 2005 and Yu & Turk 2013 fields are smoother on flat
// parts but need a second pass (weighted mean positions, per-particle
// covariance) and Zhu-Bridson leaves artefacts in concave regions; phi vanishes
// exactly beyond R from every particle, which makes the sparse grid provably
// closed (see docs/SURFACE.md).
//
// Sparse grid: particles are binned into blocks of blockCells^3 cells (sorted
// 64-bit keys, no dense array); the sampled blocks are those within R of a
// particle's block bounds. Each sampled block is a job: its (B+1)^3 lattice
// points gather the particles of the 27 neighbouring blocks (splatting, in
// global key order so a lattice point on a block face gets bit-identical
// values in both blocks), and only blocks that straddle the iso level keep any
// output. Memory grows with the surface area; field work with the liquid volume.
//
// Thread safety: one extractor per thread of use; extract() runs its loops on
// the given job system and gives the same mesh on any number of threads.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/engine/Math.h"
#include "minnaert/engine/PointGrid.h"
#include "minnaert/surface/Mesh.h"
#include "minnaert/surface/MeshSmoothing.h"
#include "minnaert/surface/SurfaceSettings.h"

namespace mn::surface {

namespace detail {
class BlockMesher;
struct BlockCoord;
}

// Particle data the extractor reads (not owned; the SPH columns as spans).
struct Particles {
    std::span<const Vec3f> positions;
    // Optional per-particle weight in [0, 1] (e.g. liquid volume fraction); empty: 1.
    std::span<const float> weights = {};
    // Optional phase mask, nonzero = liquid; air particles (0) make no surface. Empty: all liquid.
    std::span<const std::uint8_t> liquid = {};
    // Optional factor in [0, 1] on the smoothing weight of a vertex, from its position and
    // (unsmoothed) normal: e.g. 0 on the free surface next to a container's wall, where
    // smoothing would round the liquid's rim away from the glass. Empty: 1.
    std::function<float(Vec3f position, Vec3f normal)> smoothingScale = {};
    // Optional: a grid over these positions' rows (the sph module's neighbour grid, world
    // resource "sph.grid"; engine/PointGrid.h). While it is current (the table's rows
    // unchanged since its build) the field reads the particles near a block from its cells,
    // widened by how far the particles have moved since (any cell size: a block's query
    // spans as many cells as it needs); otherwise, or when null, the extractor uses the
    // particles' own block order. The two give the same mesh up to the order of the
    // field's sums (vertices equal within 1e-6 relative, tested).
    const PointGridView* grid = nullptr;
};

struct ExtractionStats {
    std::size_t liquidParticles = 0;  // particles with weight > 0
    std::size_t occupiedBlocks = 0;   // blocks holding a liquid particle
    std::size_t sampledBlocks = 0;    // blocks whose lattice was evaluated
    std::size_t surfaceBlocks = 0;    // blocks the surface passes through (kept output)
    std::size_t surfaceCells = 0;     // cells with triangles
    std::size_t sampledPoints = 0;    // lattice points evaluated
    double binMs = 0;                 // binning particles into blocks
    double fieldMeshMs = 0;           // field + Marching Cubes (parallel)
    double mergeMs = 0;               // welding + output
    double smoothMs = 0;              // vertex weights + smoothing + normals (settings.smoothing)
    double totalMs = 0;
    bool usedGrid = false;            // the field read Particles::grid's cells
    float gridMotion = 0;             // then: the largest motion of a liquid particle since its build [m]
};

class SurfaceExtractor {
public:
    explicit SurfaceExtractor(const Settings& settings);
    ~SurfaceExtractor();
    SurfaceExtractor(const SurfaceExtractor&) = delete;
    SurfaceExtractor& operator=(const SurfaceExtractor&) = delete;

    const Settings& settings() const { return settings_; }

    // Replaces `mesh` with the surface of the particles. Throws
    // std::invalid_argument on mismatched span sizes or non-finite positions.
    void extract(JobSystem& jobs, const Particles& particles, Mesh& mesh);

    // Smoothing weight of every vertex of the last extracted mesh (settings.smoothing on):
    // from the particles' fullness two support radii inside the surface (1 under bulk
    // liquid, 0 in thin sheets and small drops).
    const std::vector<float>& vertexWeights() const { return vertexWeights_; }

    // Field value and gradient at x (slow, O(N); for tests and probes).
    float fieldAt(const Particles& particles, Vec3f x, Vec3f* gradient = nullptr) const;

    const ExtractionStats& stats() const { return stats_; }

private:
    Settings settings_;
    ExtractionStats stats_;
    std::unique_ptr<detail::BlockMesher> mesher_;
    // scratch kept between calls (no allocation once sizes settle)
    std::vector<std::uint64_t> keys_;         // per particle: its block's key (~0: not liquid)
    std::vector<std::uint32_t> bucketOf_;     // per particle: its block's index in blockKeys_ K^3 + sub-cell
    std::vector<std::uint32_t> chunkCounts_;  // binning: per chunk and bucket, count then slot
    std::vector<std::size_t> firstBad_;       // binning: per chunk, its first bad particle (n: none)
    std::vector<float> chunkMotion_;          // grid path: per chunk, the largest squared motion
    std::vector<Vec3f> sortedPositions_;
    std::vector<float> sortedWeights_;
    std::vector<std::uint64_t> blockKeys_;     // occupied, ascending
    std::vector<std::uint32_t> blockBegin_;    // particle range per occupied block (+1 end)
    std::vector<Vec3f> blockLower_, blockUpper_;  // particle bounds per occupied block
    std::vector<std::uint64_t> candidateKeys_;
    std::vector<detail::BlockCoord> sampledBlocks_;
    MeshSmoother smoother_;
    std::vector<float> vertexWeights_;
    // Each occupied block's K^3 sub-cells (edge blockWidth / K, about two spacings): the
    // block's particles are sorted by sub-cell, and sub-cell c of block b holds particles
    // [subBegin_[b K^3 + c], subBegin_[b K^3 + c + 1]).
    int subCells_ = 1;
    std::vector<std::uint32_t> subBegin_;
    // Liquid fullness at x (1 in bulk liquid), trilinear in the sub-cells' counts.
    float fullnessAt(Vec3f x, float blockWidth) const;
};

}  // namespace mn::surface
