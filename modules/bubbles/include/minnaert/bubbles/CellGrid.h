#pragma once
// A uniform cell grid for clustering: cubic cells of edge `cellSize` over the
// bounding box of the points, padded by one cell on every side (so every
// occupied cell's 6 face neighbours are inside), cell corners at multiples of
// cellSize (a lattice fixed in the world). Same layout and conventions as
// mn::sph::NeighbourGrid (cellIndex = x + nx (y + ny z), ascending point indices
// per cell, occupied cells ascending). It is always built from the points
// (build()). Why not the SPH step's grid ("sph.grid"): clustering needs each
// particle's cell at the frame's end, and that grid is of the positions before
// the frame's last step moved them (a particle that crossed a cell face is in
// another cell; no widened query recovers membership) and of the rows before the
// two-phase step added or removed air; its origin follows the particles' lower
// bound, and its edge is the SPH support, not the bubbles' cellSize (docs/BUBBLES.md).
//
// Build: point cells in parallel (engine parallelFor), then a serial counting
// sort (stable, so each cell's points are ascending: deterministic).
//
// Thread safety: build() from one thread; queries from any thread afterwards.
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/engine/Math.h"

namespace mn::bubbles {

struct Cell3 {
    int x = 0, y = 0, z = 0;
    int operator[](int a) const { return a == 0 ? x : (a == 1 ? y : z); }
    int& operator[](int a) { return a == 0 ? x : (a == 1 ? y : z); }
    friend bool operator==(Cell3, Cell3) = default;
};

class CellGrid {
public:
    // Throws std::invalid_argument for cellSize <= 0, a non-finite point, or
    // more than maxCells() cells.
    void build(JobSystem& jobs, std::span<const Vec3f> points, float cellSize);
    static constexpr std::size_t maxCells() { return std::size_t(1) << 27; }

    float cellSize() const { return cellSize_; }
    Vec3f origin() const { return origin_; }
    Cell3 dims() const { return dims_; }
    std::size_t cellCount() const { return cellBegin_.empty() ? 0 : cellBegin_.size() - 1; }
    std::size_t pointCount() const { return sorted_.size(); }

    Cell3 cellOf(Vec3f p) const {
        return {int(std::floor((p.x - origin_.x) * invCell_)), int(std::floor((p.y - origin_.y) * invCell_)),
                int(std::floor((p.z - origin_.z) * invCell_))};
    }
    bool inside(Cell3 c) const {
        return c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < dims_.x && c.y < dims_.y && c.z < dims_.z;
    }
    std::uint32_t cellIndex(Cell3 c) const { return std::uint32_t(c.x + dims_.x * (c.y + dims_.y * c.z)); }
    Cell3 cellCoord(std::uint32_t index) const {
        const int x = int(index % std::uint32_t(dims_.x));
        const int rest = int(index / std::uint32_t(dims_.x));
        return {x, rest % dims_.y, rest / dims_.y};
    }
    // Point indices of one cell (ascending).
    std::span<const std::uint32_t> cellPoints(std::uint32_t cell) const {
        return {sorted_.data() + cellBegin_[cell], sorted_.data() + cellBegin_[cell + 1]};
    }
    std::uint32_t cellSizeOf(std::uint32_t cell) const { return cellBegin_[cell + 1] - cellBegin_[cell]; }
    std::span<const std::uint32_t> pointCells() const { return pointCell_; }
    std::span<const std::uint32_t> occupiedCells() const { return occupied_; }

private:
    float cellSize_ = 0, invCell_ = 0;
    Vec3f origin_{};
    Cell3 dims_{};
    std::vector<std::uint32_t> cellBegin_, pointCell_, sorted_, occupied_, cursor_;
    std::vector<Vec3f> lo_, hi_;  // per-chunk bounds scratch
};

}  // namespace mn::bubbles
