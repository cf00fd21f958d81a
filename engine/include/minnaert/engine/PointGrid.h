#pragma once
// A read-only view of a uniform grid over the rows of a table, as one module publishes
// it for others (the sph module's neighbour grid, world resource "sph.grid"; the frame
// systems that read it declare "sph.grid").
//
// Layout (that of mn::sph::NeighbourGrid): cubic cells of edge cellSize, cell (x, y, z)
// with 0 <= (x, y, z) < dims has the lower corner origin + (x, y, z) cellSize and the
// index x + dims.x (y + dims.y z); the points of cell c are at the sorted positions
// [cellBegin[c], cellBegin[c + 1]), and sorted position k holds table row sortedRows[k]:
// ascending cell index, inside a cell ascending x at the build (ties by row), so a run of
// cells along x is one contiguous range sorted by builtPositions' x (readers bisect it).
//
// The grid is of the positions the table's rows had when it was built (builtPositions,
// by sorted position): rows may have moved since. A reader bounds the motion itself (the
// largest |position - builtPositions| over the rows) and widens its queries by it. The
// view maps rows only while the table's rows are the same: rowsVersion is the table's
// Table::rowsVersion() at the build; after a row was added, removed or reordered the
// view is stale (current() is false) and a reader bins the points itself.
#include <array>
#include <cstdint>
#include <span>

#include "minnaert/engine/Math.h"
#include "minnaert/engine/Storage.h"

namespace mn {

struct PointGridView {
    const Table* table = nullptr;  // the rows the grid is over (null: nothing published yet)
    float cellSize = 0;            // [m]
    Vec3f origin{};                // lower corner of cell (0, 0, 0) [m]
    std::array<int, 3> dims{};     // cells per axis
    std::span<const std::uint32_t> cellBegin;   // dims.x dims.y dims.z + 1 offsets
    std::span<const std::uint32_t> sortedRows;  // sorted position -> table row
    std::span<const Vec3f> builtPositions;      // sorted position -> the row's position at the build
    std::uint64_t rowsVersion = 0;              // table->rowsVersion() at the build
    std::uint64_t step = 0;                     // the publisher's step count at the build

    // Built, and the table's rows unchanged since.
    bool current() const {
        return table != nullptr && cellSize > 0 && table->rowsVersion() == rowsVersion &&
               sortedRows.size() == table->size();
    }
    std::size_t cellCount() const { return cellBegin.empty() ? 0 : cellBegin.size() - 1; }
    std::uint32_t cellIndex(int x, int y, int z) const {
        return std::uint32_t(x + dims[0] * (y + dims[1] * z));
    }
};

}  // namespace mn
