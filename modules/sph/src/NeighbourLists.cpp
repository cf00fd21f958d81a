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
    // Most fluid particles are far from every wall: their cell's stencil is empty.
    const std::uint8_t* near = boundaryGrid.stencilOccupied().data();
    for (;;) {
        out.indices.resize(n * out.stride);
        const std::uint32_t stride = out.stride;
        std::vector<std::uint32_t> maxCount;
        const BoundaryChunkArgs args{&boundaryGrid, X, Y, Z, S, near, localQueries.data(), r2, r2Wide, slack, w,
                                     stride, out.indices.data(), out.counts.data()};
        const std::uint32_t needed = parallelReduce(
            jobs, "sph.neighbours.boundary", n, 1024, std::uint32_t(0), maxCount,
            [&](IndexRange r) { return boundaryChunk(args, r); },
            [](std::uint32_t a, std::uint32_t b) { return std::max(a, b); });
        if (needed <= stride) break;
        out.stride = needed + needed / 4 + 4;
    }
}

}  // namespace mn::sph
