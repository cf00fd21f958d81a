#pragma once
// Private to the SPH module: the fluid's boundary lists of a step, the same lists,
// bit for bit and in the same order, as buildBoundaryNeighbours builds from scratch,
// without searching the grid again for every particle every step.
//
// The walls do not move in the container's frame. Each row keeps a candidate list: the
// boundary samples within radius + skin of where the row was when the list was made
// (local frame), found in a second boundary grid of cell radius + skin. While the row
// holds the same entity and has moved less than the skin since, every sample within
// radius of it is among its candidates, and the step's list is the candidates within
// radius by buildBoundaryNeighbours' own float test ((dx dx + dy dy) + dz dz < r^2, with
// d = sample - query). Candidates are kept in the boundary grid's sorted order, which is
// the order a fresh search lists them in (its stencil rows are ascending ranges of that
// order), so the lists come out identical. Rows that moved farther, or whose entity
// changed (a reorder, a removal, an added particle), get new candidates, all together in
// one search. Results do not depend on the thread count.
#include <cstdint>
#include <span>
#include <vector>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/engine/Storage.h"
#include "minnaert/sph/NeighbourGrid.h"
#include "minnaert/sph/NeighbourLists.h"

namespace mn::sph {

class BoundaryListCache {
public:
    // `grid` bins `samples` (the boundary's local positions, in that order) with cell size
    // `radius`, as Container::boundaryGrid does; `queries` are the local positions of the
    // rows of `rows` (the particle table, whose entities say which rows kept their
    // particle). `skin` > 0 [m].
    void build(JobSystem& jobs, const NeighbourGrid& grid, std::span<const Vec3f> samples,
               std::span<const Vec3f> queries, const Table& rows, float radius, float skin, NeighbourLists& out);

    // Rows whose candidates were searched again in the last build (for tests).
    std::size_t lastSearched() const { return lastSearched_; }

private:
    void setUp(JobSystem& jobs, const NeighbourGrid& grid, std::span<const Vec3f> samples, float radius, float skin);

    const void* gridKey_ = nullptr;
    const void* samplesKey_ = nullptr;
    std::size_t sampleCount_ = 0;
    float radius_ = 0, skin_ = 0;
    NeighbourGrid wide_;                  // the samples, cell radius + skin
    std::vector<std::uint32_t> rank_;     // sample -> its position in grid's sorted order
    std::vector<std::uint32_t> order_;    // that sorted order: position -> sample
    // Per row: entity and position when its candidates were found, and the candidates
    // (sorted positions, ascending) at [i * stride_, i * stride_ + count_[i]).
    std::vector<Entity> entity_;
    std::vector<Vec3f> anchor_;
    std::vector<std::uint32_t> count_, cand_;
    std::uint32_t stride_ = 0;
    std::vector<std::uint8_t> flag_;
    std::vector<std::uint32_t> stale_;
    std::vector<Vec3f> staleQueries_;
    NeighbourLists found_;
    std::size_t lastSearched_ = 0;
};

}  // namespace mn::sph
