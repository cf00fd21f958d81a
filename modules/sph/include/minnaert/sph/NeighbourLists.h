#pragma once
// Stored neighbour lists (fixed stride per particle), built once per step from
// a NeighbourGrid and used by every pass of the step (iterative solvers run
// many passes, so the lists pay for themselves; DESIGN.md performance notes).
//
// Fluid lists hold, for particle i, every j != i with |xi - xj| < h whose phases
// interact (PhaseTable::interacts, thesis table 3.1: air-air pairs are left
// out), ascending by sorted grid position, each with its squared distance
// (distances2, so density and viscosity need not gather positions again).
// Boundary lists hold boundary particle indices within h.
// Built per cell: the grid sorts each cell by x, so each of the 9 x-rows of the
// 3x3x3 stencil is one range sorted by x; the cell's points, in ascending x and
// four at a time, test only the row's x-window (p.x - h, p.x + h), found by
// pointers that only move forward, and skip rows whose [y, z] slab is farther
// than h (both prunings widened by a slack so they never drop a pair the exact
// float test keeps); the distance test runs 16 candidates at a time with compress
// stores where the CPU has AVX-512, else 4 (the best Highway target this CPU runs, see
// SimdTargets.h): the same lists on every target, bit for bit.
// Boundary queries skip cells with no boundary point in their stencil; while
// consecutive queries share a boundary cell and x ascends (fluid rows come by
// cell, by x inside a cell), each row's x-window walks forward as above.
// The stride grows when a particle has more neighbours than it (rebuild), so
// nothing is ever dropped (up to `limit`, see NeighbourLists).
#include <cstdint>
#include <span>
#include <vector>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/engine/Math.h"
#include "minnaert/sph/NeighbourGrid.h"
#include "minnaert/sph/Particles.h"

namespace mn::sph {

struct NeighbourLists {
    std::uint32_t stride = 0;
    // Fluid lists: the stride grows to any count unless `limit` (0: none) is set; past it
    // the build stops growing, the lists are cut at the stride, and `overflow` holds the
    // largest count found (0 when nothing was cut). A count far beyond a rest
    // neighbourhood only happens when particles collapse onto each other (a blown-up
    // run), and would otherwise take n^2 memory.
    std::uint32_t limit = 0;
    std::uint32_t overflow = 0;
    std::vector<std::uint32_t> counts;   // per particle
    std::vector<std::uint32_t> indices;  // particle i's list at [i*stride, i*stride+counts[i])
    // Fluid lists only: |x_i - x_j|^2 [m^2] of each entry (same layout as indices,
    // computed as lengthSquared(x_i - x_j), bit for bit), valid for the positions the
    // lists were built on: the current step's until integration moves the particles.
    std::vector<float> distances2;

    std::span<const std::uint32_t> of(std::size_t i) const {
        return {indices.data() + i * stride, counts[i]};
    }
    std::span<const float> distances2Of(std::size_t i) const {
        return {distances2.data() + i * stride, counts[i]};
    }
    std::size_t size() const { return counts.size(); }
    std::size_t totalPairs() const;
};

// Per-pair scratch for one particle's list (capacity >= stride, rounded up to 8):
// hot loops gather a pair's data here in list order, compute the pair factors in
// a separate loop the compiler vectorises (square roots, divisions), then sum in
// list order. Make one per parallel chunk.
struct PairScratch {
    std::vector<float> storage;
    float *dx, *dy, *dz, *a, *b, *c;
    explicit PairScratch(std::size_t capacity) : storage(6 * ((capacity + 7) & ~std::size_t(7))) {
        const std::size_t cap = (capacity + 7) & ~std::size_t(7);
        dx = storage.data();
        dy = dx + cap;
        dz = dy + cap;
        a = dz + cap;
        b = a + cap;
        c = b + cap;
    }
};

// Fluid-fluid lists for all points of `grid` (built on the same positions).
// `phase` may be null (all interact).
void buildFluidNeighbours(JobSystem& jobs, const NeighbourGrid& grid, const std::uint8_t* phase,
                          const PhaseTable& phases, float radius, NeighbourLists& out);

// Lists of boundary points (binned in `boundaryGrid`, in the container's local
// frame) near each query point; queries are given in the same local frame.
void buildBoundaryNeighbours(JobSystem& jobs, const NeighbourGrid& boundaryGrid,
                             std::span<const Vec3f> localQueries, float radius, NeighbourLists& out);

}  // namespace mn::sph
