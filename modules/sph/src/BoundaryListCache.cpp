#include "BoundaryListCache.h"

#include <algorithm>

namespace mn::sph {

void BoundaryListCache::setUp(JobSystem& jobs, const NeighbourGrid& grid, std::span<const Vec3f> samples, float radius,
                              float skin) {
    gridKey_ = &grid;
    samplesKey_ = samples.data();
    sampleCount_ = samples.size();
    radius_ = radius;
    skin_ = skin;
    wide_.build(jobs, samples, radius + skin);
    const std::span<const std::uint32_t> sorted = grid.sortedIndices();
    order_.assign(sorted.begin(), sorted.end());
    rank_.assign(samples.size(), 0);
    for (std::size_t k = 0; k < sorted.size(); ++k) rank_[sorted[k]] = std::uint32_t(k);
    entity_.clear();
    anchor_.clear();
    count_.clear();
    cand_.clear();
    stride_ = 0;
}

void BoundaryListCache::build(JobSystem& jobs, const NeighbourGrid& grid, std::span<const Vec3f> samples,
                              std::span<const Vec3f> queries, const Table& rows, float radius, float skin,
                              NeighbourLists& out) {
    if (gridKey_ != &grid || samplesKey_ != samples.data() || sampleCount_ != samples.size() || radius != radius_ ||
        skin != skin_ || grid.pointCount() != samples.size())
        setUp(jobs, grid, samples, radius, skin);
    const std::size_t n = queries.size();
    if (entity_.size() != n) {
        entity_.resize(n, Entity{});  // new rows: no entity, so searched below
        anchor_.resize(n);
        count_.resize(n, 0);
        cand_.resize(n * stride_);
    }

    // Rows to search again: another entity, or moved more than the skin (a margin of 1e-3
    // for the float distances) since their candidates were found.
    const float keep2 = (0.999f * skin) * (0.999f * skin);
    flag_.resize(n);
    jobs.parallelFor("sph.neighbours.boundary.stale", n, 2048, [&](IndexRange r, unsigned) {
        for (std::size_t i = r.begin; i < r.end; ++i)
            flag_[i] = !(entity_[i] == rows.entityAt(i)) || lengthSquared(queries[i] - anchor_[i]) > keep2;
    });
    stale_.clear();
    for (std::size_t i = 0; i < n; ++i)
        if (flag_[i]) stale_.push_back(std::uint32_t(i));
    lastSearched_ = stale_.size();
    if (!stale_.empty()) {
        staleQueries_.resize(stale_.size());
        for (std::size_t k = 0; k < stale_.size(); ++k) staleQueries_[k] = queries[stale_[k]];
        buildBoundaryNeighbours(jobs, wide_, staleQueries_, radius + skin, found_);
        std::uint32_t need = 0;
        for (std::size_t k = 0; k < stale_.size(); ++k) need = std::max(need, found_.counts[k]);
        if (need > stride_) {  // wider rows: lay the kept ones out again
            const std::uint32_t stride = need + need / 4 + 4;
            std::vector<std::uint32_t> wider(n * stride);
            for (std::size_t i = 0; i < n; ++i)
                std::copy_n(cand_.data() + i * stride_, count_[i], wider.data() + i * stride);
            cand_.swap(wider);
            stride_ = stride;
        }
        jobs.parallelFor("sph.neighbours.boundary.candidates", stale_.size(), 512, [&](IndexRange r, unsigned) {
            for (std::size_t k = r.begin; k < r.end; ++k) {
                const std::size_t i = stale_[k];
                const std::span<const std::uint32_t> list = found_.of(k);
                std::uint32_t* c = cand_.data() + i * stride_;
                for (std::size_t t = 0; t < list.size(); ++t) c[t] = rank_[list[t]];
                std::sort(c, c + list.size());
                count_[i] = std::uint32_t(list.size());
                entity_[i] = rows.entityAt(i);
                anchor_[i] = queries[i];
            }
        });
    }

    // The step's lists: the candidates within radius, by the fresh search's own test.
    const float r2 = radius * radius;
    out.stride = std::max<std::uint32_t>(stride_, 1);
    out.counts.resize(n);
    out.indices.resize(n * out.stride);
    jobs.parallelFor("sph.neighbours.boundary", n, 1024, [&](IndexRange r, unsigned) {
        for (std::size_t i = r.begin; i < r.end; ++i) {
            const Vec3f p = queries[i];
            const std::uint32_t* c = cand_.data() + i * stride_;
            std::uint32_t* o = out.indices.data() + i * out.stride;
            std::uint32_t cnt = 0;
            for (std::uint32_t t = 0; t < count_[i]; ++t) {
                const std::uint32_t s = order_[c[t]];
                const Vec3f q = samples[s];
                const float dx = q.x - p.x, dy = q.y - p.y, dz = q.z - p.z;
                const float d2 = (dx * dx + dy * dy) + dz * dz;
                o[cnt] = s;
                cnt += d2 < r2 ? 1u : 0u;
            }
            out.counts[i] = cnt;
        }
    });
}

}  // namespace mn::sph
