#pragma once
// Private to the SPH module: the pieces of the neighbour-list build that
// NeighbourLists.cpp and the per-target candidate tests (NeighbourSearchSimd.cpp,
// one Highway source compiled for every SIMD target) share. The helpers below are
// compiled for the baseline instruction set in every file that includes them.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/sph/NeighbourGrid.h"
#include "minnaert/sph/NeighbourLists.h"
#include "minnaert/sph/Particles.h"

namespace mn::sph {

// What one chunk of occupied cells needs from buildFluidNeighbours.
struct FluidChunkArgs {
    const NeighbourGrid* grid;
    const float *X, *Y, *Z;    // sorted coordinates (padded)
    const std::uint32_t* S;    // sorted position -> point index
    const std::uint32_t* occupied;
    float r2, r2Wide, slack, w;  // radius^2, widened radius^2, pruning slack, x-window half-width
    bool useMask;                // apply the phase table
    const std::uint8_t* phase;
    const PhaseTable* phases;
    std::uint32_t stride;
    std::uint32_t* indices;      // out: [i * stride, ...)
    float* distances2;
    std::uint32_t* counts;
};

// One x-row of the 3x3x3 stencil: three consecutive cells along x, i.e. one
// contiguous range of sorted positions, sorted by x (NeighbourGrid orders each
// cell by x). lo/hi are the [y, z] bounds of the row's cells [m].
struct Row {
    std::uint32_t begin, end;
    float ylo, yhi, zlo, zhi;
};

// Entries a hit buffer needs past its count: a compress stores a whole vector (up to
// HWY_LANES(float), 16 on AVX-512; 64 leaves room for any Highway target).
inline constexpr std::uint32_t kSearchSpare = 64;

// NeighbourSearchSimd.cpp, on the best SIMD target this CPU runs (Highway dispatch):
// the fluid lists of occupied cells [r.begin, r.end), returning the largest count found
// (stores at most `stride`).
std::uint32_t fluidChunk(const FluidChunkArgs& a, IndexRange r);
// What one chunk of boundary queries needs from buildBoundaryNeighbours.
struct BoundaryChunkArgs {
    const NeighbourGrid* grid;  // the boundary points, binned
    const float *X, *Y, *Z;     // sorted coordinates (padded)
    const std::uint32_t* S;     // sorted position -> point index
    const std::uint8_t* near;   // grid.stencilOccupied()
    const Vec3f* queries;
    float r2, r2Wide, slack, w;
    std::uint32_t stride;
    std::uint32_t* indices;     // out: [i * stride, ...)
    std::uint32_t* counts;
};
// The boundary lists of queries [r.begin, r.end): for each query, the stencil rows of its
// cell not pruned (rowGap2 >= r2Wide), each row's x-window walked forward to
// (p.x - w, p.x + w), every candidate with |x_k - p|^2 < r2 (ascending); returns the
// largest count found (stores at most `stride`).
std::uint32_t boundaryChunk(const BoundaryChunkArgs& a, IndexRange r);
// The Highway target (HWY_TARGET bit) the two above dispatch to now.
std::int64_t searchTarget();

namespace {

// The (non-empty) rows of the stencil around cell c.
inline int stencilRows(const NeighbourGrid& g, CellCoord c, Row (&rows)[9]) {
    const CellCoord d = g.dims();
    const int x0 = std::max(c.x - 1, 0), x1 = std::min(c.x + 1, d.x - 1);
    int count = 0;
    if (x0 > x1) return 0;
    const float cs = g.cellSize();
    const Vec3f o = g.origin();
    for (int dz = -1; dz <= 1; ++dz) {
        const int z = c.z + dz;
        if (z < 0 || z >= d.z) continue;
        for (int dy = -1; dy <= 1; ++dy) {
            const int y = c.y + dy;
            if (y < 0 || y >= d.y) continue;
            const std::uint32_t a = g.cellIndex({x0, y, z}), b = g.cellIndex({x1, y, z});
            const std::uint32_t rb = g.cellBegin(a), re = g.cellEnd(b);
            if (rb < re) rows[count++] = {rb, re, o.y + float(y) * cs, o.y + float(y + 1) * cs,
                                          o.z + float(z) * cs, o.z + float(z + 1) * cs};
        }
    }
    return count;
}

// Widening [m] of the geometric pruning below, so that it never drops a pair the
// exact test (float |d|^2 < r^2, as a brute-force search computes it) keeps: cell
// bounds are origin + c h in float while points are binned by floor((x - o) / h).
inline float pruneSlack(const NeighbourGrid& g) {
    const Vec3f o = g.origin();
    const CellCoord d = g.dims();
    const float cs = g.cellSize();
    const float extent = float(std::max({d.x, d.y, d.z})) * cs;
    const float mag = std::max({std::abs(o.x), std::abs(o.y), std::abs(o.z)}) + extent;
    return 1e-4f * cs + 1e-5f * mag;
}

// Squared distance [m^2] from p to the [y, z] slab of a row (a lower bound for
// every candidate of the row, made smaller by `slack`).
inline float rowGap2(const Row& row, Vec3f p, float slack) {
    const float gy = std::max(std::max(row.ylo - slack - p.y, p.y - row.yhi - slack), 0.0f);
    const float gz = std::max(std::max(row.zlo - slack - p.z, p.z - row.zhi - slack), 0.0f);
    return gy * gy + gz * gz;
}

}  // namespace
}  // namespace mn::sph
