#pragma once
// Uniform neighbour grid (thesis 3.1.3). The SPH step builds it (sph.grid) and
// publishes it as the world resource "sph.grid" (a mn::PointGridView, PointGrid.h):
// surface extraction's field reads it in the frame. The bubbles module builds its
// own CellGrid (same layout, a lattice fixed in the world, the frame's end
// positions: BubbleClusterer.h, docs/BUBBLES.md); the spray bins the liquid
// particles itself (DiffuseParticles.h).
//
// Layout: cubic cells of edge `cellSize` (the SPH module uses the support
// radius h) covering the bounding box of the points, padded by one cell on
// every side (1.5 cells below) so the 27-cell stencil of any occupied cell stays inside the grid.
// Integer cell coordinates c = (cx, cy, cz), 0 <= c < dims(), map to a linear
// cell index  cellIndex(c) = cx + dims.x * (cy + dims.y * cz)  and back with
// cellCoord(index). Point -> cell: floor((p - origin) / cellSize).
//
// Build: a parallel counting sort. Each point's cell index is computed in
// parallel; counts per cell by atomic increments; an exclusive prefix sum gives
// compact ranges [cellBegin(c), cellEnd(c)) into sortedIndices(); points are
// scattered with atomic cursors and every cell's range is then sorted by x
// (ties by point index), so the result is the same on any thread count
// (deterministic) and the cells of one x-row of the grid, being consecutive,
// form one range sorted by x (the neighbour lists search x-windows of it).
//
// sortedIndices() is a permutation of [0, n): sorted position k holds point
// sortedIndices()[k]. It is exactly the `newToOld` argument of
// mn::Table::permute, so reordering every particle column by cell is
// `table.permute(grid.sortedIndices())` (then rebuild the grid).
// sortedPositions() holds the points in that order, so the candidates of one
// cell are contiguous in memory; sortedX/Y/Z() the same coordinates as separate
// arrays (structure of arrays for vectorised distance tests, padded with
// paddedTail() zeros so a 4-wide load from the last point stays in bounds;
// sortedIndices().data() is padded the same way).
//
// Queries: forEachInStencil visits the (up to) 27 cells around a cell;
// forEachNeighbour visits every point within a radius <= cellSize of a point.
// Flood fills over 6-neighbour cells use cellCoord/cellIndex/inside directly.
//
// Rejected: spatial hashing (needs no bounds but costs a hash per lookup and
// collisions; the container bounds the domain anyway), Morton order (measured
// no gain for this size, see DESIGN.md), per-worker histograms (cells outnumber
// what per-chunk counts can afford).
//
// Thread safety: build() from one thread (it runs parallel loops itself);
// queries from any number of threads after build().
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/engine/Math.h"

namespace mn::sph {

struct CellCoord {
    int x = 0, y = 0, z = 0;
    friend bool operator==(CellCoord, CellCoord) = default;
};

class NeighbourGrid {
public:
    // Bins `points` into cells of edge `cellSize` [m]. Throws std::invalid_argument
    // for a non-positive cell size, a non-finite point, or a grid above
    // maxCells() cells.
    void build(JobSystem& jobs, std::span<const Vec3f> points, float cellSize);

    // After table.permute(sortedIndices()): point k is now the point at sorted
    // position k, so the ranges stay and the indices become the identity.
    void renumberAfterPermute();

    float cellSize() const { return cellSize_; }
    Vec3f origin() const { return origin_; }     // corner of cell (0,0,0) [m]
    CellCoord dims() const { return dims_; }
    std::size_t cellCount() const { return cellBegin_.empty() ? 0 : cellBegin_.size() - 1; }
    std::size_t pointCount() const { return count_; }
    static constexpr std::size_t maxCells() { return std::size_t(1) << 27; }

    // Cell of a point (not clamped; check with inside()).
    CellCoord cellOf(Vec3f p) const {
        return {int(std::floor((p.x - origin_.x) * invCell_)),
                int(std::floor((p.y - origin_.y) * invCell_)),
                int(std::floor((p.z - origin_.z) * invCell_))};
    }
    bool inside(CellCoord c) const {
        return c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < dims_.x && c.y < dims_.y && c.z < dims_.z;
    }
    std::uint32_t cellIndex(CellCoord c) const {
        return std::uint32_t(c.x + dims_.x * (c.y + dims_.y * c.z));
    }
    CellCoord cellCoord(std::uint32_t index) const {
        const int x = int(index % std::uint32_t(dims_.x));
        const int rest = int(index / std::uint32_t(dims_.x));
        return {x, rest % dims_.y, rest / dims_.y};
    }
    // Range of sorted positions [begin, end) of one cell.
    std::uint32_t cellBegin(std::uint32_t cell) const { return cellBegin_[cell]; }
    std::uint32_t cellEnd(std::uint32_t cell) const { return cellBegin_[cell + 1]; }
    // All cells' ranges: cellCount() + 1 offsets (cell c is [offsets[c], offsets[c + 1])).
    std::span<const std::uint32_t> cellOffsets() const { return cellBegin_; }
    // Point indices of one cell (by ascending x, ties by index).
    std::span<const std::uint32_t> cellPoints(std::uint32_t cell) const {
        return {sorted_.data() + cellBegin_[cell], sorted_.data() + cellBegin_[cell + 1]};
    }
    // Cell index of every input point (by input index).
    std::span<const std::uint32_t> pointCells() const { return pointCell_; }
    // Sorted position -> point index (a permutation; Table::permute's newToOld).
    std::span<const std::uint32_t> sortedIndices() const { return {sorted_.data(), count_}; }
    // Points in sorted order.
    std::span<const Vec3f> sortedPositions() const { return sortedPos_; }
    // Their coordinates as separate arrays, pointCount() + paddedTail() long.
    const float* sortedX() const { return sortedX_.data(); }
    const float* sortedY() const { return sortedY_.data(); }
    const float* sortedZ() const { return sortedZ_.data(); }
    static constexpr std::size_t paddedTail() { return kPad; }
    // Non-empty cells, ascending (cell indices).
    std::span<const std::uint32_t> occupiedCells() const { return occupied_; }

    // Per cell: 1 if any cell of its 3x3x3 stencil holds a point (a query there may
    // have neighbours), else 0. Computed on first use after build(): make the
    // first call from one thread (then safe to read from any).
    std::span<const std::uint8_t> stencilOccupied() const;

    // f(cellIndex) for every cell of the 3x3x3 stencil around c inside the grid.
    template <class F>
    void forEachInStencil(CellCoord c, F&& f) const {
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const CellCoord n{c.x + dx, c.y + dy, c.z + dz};
                    if (inside(n)) f(cellIndex(n));
                }
    }
    // f(pointIndex, distanceSquared) for every point with |p - x| < radius
    // (radius <= cellSize; the point itself included if it is in the grid).
    template <class F>
    void forEachNeighbour(Vec3f p, float radius, F&& f) const {
        const float r2 = radius * radius;
        forEachInStencil(cellOf(p), [&](std::uint32_t cell) {
            for (std::uint32_t k = cellBegin_[cell]; k < cellBegin_[cell + 1]; ++k) {
                const float d2 = lengthSquared(sortedPos_[k] - p);
                if (d2 < r2) f(sorted_[k], d2);
            }
        });
    }

private:
    static constexpr std::size_t kPad = 8;
    float cellSize_ = 0, invCell_ = 0;
    Vec3f origin_{};
    CellCoord dims_{};
    std::vector<std::uint32_t> cellBegin_;  // cellCount + 1 prefix sums
    std::vector<std::uint32_t> cursor_;     // scatter scratch
    std::vector<std::uint32_t> pointCell_;  // input index -> cell
    std::size_t count_ = 0;
    std::vector<std::uint32_t> sorted_;     // sorted position -> input index (+ kPad zeros)
    std::vector<Vec3f> sortedPos_;
    std::vector<float> sortedX_, sortedY_, sortedZ_;
    std::vector<std::uint32_t> occupied_;
    std::vector<std::uint32_t> chunkScratch_;
    mutable std::vector<std::uint8_t> stencilOccupied_;
    mutable bool stencilOccupiedValid_ = false;
};

}  // namespace mn::sph
