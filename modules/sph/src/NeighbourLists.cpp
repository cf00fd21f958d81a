#include "minnaert/sph/NeighbourLists.h"

#include <algorithm>
#include <numeric>

#include "NeighbourSearch.h"

namespace mn::sph {

std::size_t NeighbourLists::totalPairs() const {
    return std::accumulate(counts.begin(), counts.end(), std::size_t(0));
}

void buildFluidNeighbours(JobSystem& jobs, const NeighbourGrid& grid, const std::uint8_t* phase,
                          const PhaseTable& phases, float radius, NeighbourLists& out) {
    const std::size_t n = grid.pointCount();
    const float r2 = radius * radius;
    const float r2Wide = r2 * (1.0f + 1e-4f);
    const float slack = pruneSlack(grid);
    const float w = radius * (1.0f + 1e-4f) + slack;  // x-window half-width [m]
    const float* X = grid.sortedX();
    const float* Y = grid.sortedY();
    const float* Z = grid.sortedZ();
    const auto sorted = grid.sortedIndices();
    const auto occupied = grid.occupiedCells();
    if (out.stride == 0) out.stride = 64;
    out.counts.resize(n);
    bool anyAirAirExcluded = false;
    for (std::size_t a = 0; a < kPhaseCount; ++a)
        for (std::size_t b = 0; b < kPhaseCount; ++b) anyAirAirExcluded |= !phases.interacts[a][b];
    bool useMask = phase != nullptr && anyAirAirExcluded;
    if (useMask && n > 0) {
        // One phase that interacts with itself (a liquid-only scene): nothing to mask.
        std::uint8_t diff = 0;
        for (std::size_t i = 0; i < n; ++i) diff |= std::uint8_t(phase[i] ^ phase[0]);
        if (diff == 0 && phase[0] < kPhaseCount && phases.interacts[phase[0]][phase[0]]) useMask = false;
    }

    for (;;) {
        out.indices.resize(n * out.stride);
        out.distances2.resize(n * out.stride);
        const FluidChunkArgs args{&grid, X, Y, Z, sorted.data(), occupied.data(), r2, r2Wide, slack, w, useMask, phase,
                                  &phases, out.stride, out.indices.data(), out.distances2.data(), out.counts.data()};
        const std::uint32_t stride = out.stride;
        std::vector<std::uint32_t> maxCount;
        const std::uint32_t needed = parallelReduce(
            jobs, "sph.neighbours.fluid", occupied.size(), 32, std::uint32_t(0), maxCount,
            [&](IndexRange r) { return fluidChunk(args, r); },
            [](std::uint32_t a, std::uint32_t b) { return std::max(a, b); });
        out.overflow = 0;
        if (needed <= stride) break;
        if (out.limit > 0 && needed > out.limit) {
            out.overflow = needed;  // reported by the caller; the lists stay cut at the stride
            break;
        }
        // Grow and rebuild: never drop a neighbour.
        out.stride = needed + needed / 4 + 4;
        if (out.limit > 0) out.stride = std::min(out.stride, out.limit);
    }
}

void buildBoundaryNeighbours(JobSystem& jobs, const NeighbourGrid& boundaryGrid,
                             std::span<const Vec3f> localQueries, float radius, NeighbourLists& out) {
    const std::size_t n = localQueries.size();
    const float r2 = radius * radius;
    const float r2Wide = r2 * (1.0f + 1e-4f);
    const float slack = pruneSlack(boundaryGrid);
    const float w = radius * (1.0f + 1e-4f) + slack;  // x-window half-width [m]
    const float* X = boundaryGrid.sortedX();
    const std::uint32_t* S = boundaryGrid.sortedIndices().data();
    const float* Y = boundaryGrid.sortedY();
    const float* Z = boundaryGrid.sortedZ();
    if (out.stride == 0) out.stride = 48;
    out.counts.resize(n);
    const CellCoord dims = boundaryGrid.dims();
    // Most fluid particles are far from every wall: their cell's stencil is empty.
    const std::uint8_t* near = boundaryGrid.stencilOccupied().data();
    for (;;) {
        out.indices.resize(n * out.stride);
        const std::uint32_t stride = out.stride;
        std::vector<std::uint32_t> maxCount;
        const std::uint32_t needed = parallelReduce(
            jobs, "sph.neighbours.boundary", n, 1024, std::uint32_t(0), maxCount,
            [&](IndexRange r) {
                std::uint32_t localMax = 0;
                Row rows[9];
                std::uint32_t lo[9], hi[9];
                std::vector<std::uint32_t> hit;
                // Consecutive queries (fluid rows, reordered by cell, by x inside a cell)
                // mostly share a boundary cell and come in ascending x: reuse its stencil
                // rows, and walk each row's x-window (p.x - w, p.x + w) forward from the
                // last query's, as the fluid lists do; a new cell or a step back in x
                // starts the windows again.
                CellCoord lastCell{-2, -2, -2};
                float lastX = 0;
                int nrows = 0;
                for (std::size_t i = r.begin; i < r.end; ++i) {
                    const Vec3f p = localQueries[i];
                    const CellCoord c = boundaryGrid.cellOf(p);
                    std::uint32_t cnt = 0;
                    const bool inGrid = boundaryGrid.inside(c);
                    if (boundaryGrid.pointCount() > 0 && c.x >= -1 && c.y >= -1 && c.z >= -1 &&
                        c.x <= dims.x && c.y <= dims.y && c.z <= dims.z && (!inGrid || near[boundaryGrid.cellIndex(c)])) {
                        const bool newCell = !(c == lastCell);
                        if (newCell) {
                            nrows = stencilRows(boundaryGrid, c, rows);
                            lastCell = c;
                            std::size_t total = 0;
                            for (int row = 0; row < nrows; ++row) total += rows[row].end - rows[row].begin;
                            if (hit.size() < total + kSearchSpare) hit.resize(total + kSearchSpare);
                        }
                        if (newCell || p.x < lastX)
                            for (int row = 0; row < nrows; ++row) lo[row] = hi[row] = rows[row].begin;
                        lastX = p.x;
                        cnt = boundaryCandidates(X, Y, Z, S, rows, nrows, lo, hi, p, w, slack, r2, r2Wide, hit.data());
                        std::copy_n(hit.data(), std::min(cnt, stride), out.indices.data() + i * stride);
                    }
                    out.counts[i] = std::min(cnt, stride);
                    localMax = std::max(localMax, cnt);
                }
                return localMax;
            },
            [](std::uint32_t a, std::uint32_t b) { return std::max(a, b); });
        if (needed <= stride) break;
        out.stride = needed + needed / 4 + 4;
    }
}

}  // namespace mn::sph
