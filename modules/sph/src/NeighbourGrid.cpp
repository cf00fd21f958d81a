#include "minnaert/sph/NeighbourGrid.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <stdexcept>
#include <string>

namespace mn::sph {

namespace {
struct Bounds {
    Vec3f lo{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
             std::numeric_limits<float>::max()};
    Vec3f hi{-std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
             -std::numeric_limits<float>::max()};
    std::size_t bad = ~std::size_t(0);  // first non-finite point
};
}  // namespace

void NeighbourGrid::build(JobSystem& jobs, std::span<const Vec3f> points, float cellSize) {
    if (!(cellSize > 0) || !std::isfinite(cellSize))
        throw std::invalid_argument("NeighbourGrid: cell size must be positive and finite, got " +
                                    std::to_string(cellSize));
    cellSize_ = cellSize;
    invCell_ = 1.0f / cellSize;
    stencilOccupiedValid_ = false;
    const std::size_t n = points.size();
    const std::size_t grain = 4096;

    Bounds b;
    if (n > 0) {
        std::vector<Bounds> partials;
        b = parallelReduce(
            jobs, "sph.grid.bounds", n, grain, Bounds{}, partials,
            [&](IndexRange r) {
                Bounds l;
                for (std::size_t i = r.begin; i < r.end; ++i) {
                    const Vec3f p = points[i];
                    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) {
                        if (l.bad == ~std::size_t(0)) l.bad = i;
                        continue;
                    }
                    l.lo = {std::min(l.lo.x, p.x), std::min(l.lo.y, p.y), std::min(l.lo.z, p.z)};
                    l.hi = {std::max(l.hi.x, p.x), std::max(l.hi.y, p.y), std::max(l.hi.z, p.z)};
                }
                return l;
            },
            [](Bounds a, Bounds c) {
                Bounds o;
                o.lo = {std::min(a.lo.x, c.lo.x), std::min(a.lo.y, c.lo.y), std::min(a.lo.z, c.lo.z)};
                o.hi = {std::max(a.hi.x, c.hi.x), std::max(a.hi.y, c.hi.y), std::max(a.hi.z, c.hi.z)};
                o.bad = std::min(a.bad, c.bad);
                return o;
            });
        if (b.bad != ~std::size_t(0))
            throw std::invalid_argument("NeighbourGrid: point " + std::to_string(b.bad) + " is not finite");
    } else {
        b.lo = b.hi = Vec3f{};
    }
    // At least one cell of padding on each side (1.5 cells below, so rounding never
    // puts the lowest point in cell 0): the stencil of an occupied cell is inside.
    origin_ = b.lo - Vec3f{1.5f * cellSize, 1.5f * cellSize, 1.5f * cellSize};
    const double ex = (double(b.hi.x) - origin_.x) * invCell_, ey = (double(b.hi.y) - origin_.y) * invCell_,
                 ez = (double(b.hi.z) - origin_.z) * invCell_;
    const double cells = (std::floor(ex) + 2) * (std::floor(ey) + 2) * (std::floor(ez) + 2);
    if (cells > double(maxCells()))
        throw std::invalid_argument("NeighbourGrid: the points span " + std::to_string(cells) +
                                    " cells, more than " + std::to_string(maxCells()) +
                                    " (points spread too far for this cell size)");
    dims_ = {int(std::floor(ex)) + 2, int(std::floor(ey)) + 2, int(std::floor(ez)) + 2};
    const std::size_t nc = std::size_t(dims_.x) * std::size_t(dims_.y) * std::size_t(dims_.z);

    pointCell_.resize(n);
    count_ = n;
    sorted_.resize(n + kPad);
    for (std::size_t k = n; k < n + kPad; ++k) sorted_[k] = 0;
    sortedPos_.resize(n);
    cellBegin_.assign(nc + 1, 0);
    std::uint32_t* counts = cellBegin_.data() + 1;
    jobs.parallelFor("sph.grid.count", n, grain, [&](IndexRange r, unsigned) {
        for (std::size_t i = r.begin; i < r.end; ++i) {
            CellCoord c = cellOf(points[i]);
            // Guard rounding at the upper edge.
            c.x = std::clamp(c.x, 1, dims_.x - 2);
            c.y = std::clamp(c.y, 1, dims_.y - 2);
            c.z = std::clamp(c.z, 1, dims_.z - 2);
            const std::uint32_t ci = cellIndex(c);
            pointCell_[i] = ci;
            std::atomic_ref<std::uint32_t>(counts[ci]).fetch_add(1, std::memory_order_relaxed);
        }
    });
    occupied_.clear();
    for (std::size_t c = 0; c < nc; ++c) {
        if (counts[c]) occupied_.push_back(std::uint32_t(c));
        cellBegin_[c + 1] += cellBegin_[c];
    }
    cursor_.assign(cellBegin_.begin(), cellBegin_.end() - 1);
    jobs.parallelFor("sph.grid.scatter", n, grain, [&](IndexRange r, unsigned) {
        for (std::size_t i = r.begin; i < r.end; ++i) {
            const std::uint32_t k =
                std::atomic_ref<std::uint32_t>(cursor_[pointCell_[i]]).fetch_add(1, std::memory_order_relaxed);
            sorted_[k] = std::uint32_t(i);
        }
    });
    // Deterministic order inside each cell: ascending x, ties by point index (so a
    // stencil row of consecutive cells is sorted by x), then gather positions.
    sortedX_.resize(n + kPad);
    sortedY_.resize(n + kPad);
    sortedZ_.resize(n + kPad);
    for (std::size_t k = n; k < n + kPad; ++k) sortedX_[k] = sortedY_[k] = sortedZ_[k] = 0;
    jobs.parallelFor("sph.grid.sortCells", occupied_.size(), 256, [&](IndexRange r, unsigned) {
        for (std::size_t o = r.begin; o < r.end; ++o) {
            const std::uint32_t c = occupied_[o];
            std::uint32_t* first = sorted_.data() + cellBegin_[c];
            std::uint32_t* last = sorted_.data() + cellBegin_[c + 1];
            // Insertion sort: cells hold a handful of points.
            for (std::uint32_t* a = first + 1; a < last; ++a) {
                const std::uint32_t v = *a;
                const float xv = points[v].x;
                std::uint32_t* b2 = a;
                while (b2 > first) {
                    const std::uint32_t u = *(b2 - 1);
                    const float xu = points[u].x;
                    if (!(xu > xv || (xu == xv && u > v))) break;
                    *b2 = u;
                    --b2;
                }
                *b2 = v;
            }
            for (std::uint32_t* a = first; a < last; ++a) {
                const std::size_t k = std::size_t(a - sorted_.data());
                const Vec3f q = points[*a];
                sortedPos_[k] = q;
                sortedX_[k] = q.x;
                sortedY_[k] = q.y;
                sortedZ_[k] = q.z;
            }
        }
    });
}

std::span<const std::uint8_t> NeighbourGrid::stencilOccupied() const {
    if (!stencilOccupiedValid_) {
        stencilOccupied_.assign(cellCount(), 0);
        for (const std::uint32_t c : occupied_) forEachInStencil(cellCoord(c), [&](std::uint32_t n) { stencilOccupied_[n] = 1; });
        stencilOccupiedValid_ = true;
    }
    return stencilOccupied_;
}

void NeighbourGrid::renumberAfterPermute() {
    const std::size_t n = count_;
    chunkScratch_.resize(n);
    for (std::size_t k = 0; k < n; ++k) chunkScratch_[k] = pointCell_[sorted_[k]];
    pointCell_.swap(chunkScratch_);
    for (std::size_t k = 0; k < n; ++k) sorted_[k] = std::uint32_t(k);
}

}  // namespace mn::sph
