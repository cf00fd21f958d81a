// The neighbour-list candidate tests and the fluid lists' cell walk: one source for
// every SIMD target. Google Highway compiles this file once per target in HWY_TARGETS
// (hwy/foreach_target.h: on x86-64 EMU128, SSSE3, SSE4, AVX2 and AVX3, i.e. AVX-512;
// EMU128 alone with MN_SCALAR) and fluidChunk / boundaryCandidates call the best one this
// CPU runs (HWY_DYNAMIC_DISPATCH; setSimdTarget narrows the choice).
// The fluid candidate tests run 16 lanes with compress stores on AVX-512 and 4 lanes with
// branchless lane stores on the other targets (SearchTag); the boundary ones 4 lanes on all. The lists are exact, so every width stores
// the same lists in the same order with the same distances, bit for bit (tested): each
// |d|^2 is (dx dx + dy dy) + dz dz in lane-wise IEEE operations, and CMake compiles this
// file with -ffp-contract=off so no target fuses them into multiply-adds.
// The headers are included once, before the per-target code, so the standard library,
// Eigen and the engine are compiled for the baseline instruction set only; the helpers
// of NeighbourSearch.h are too (the per-target code calls them).
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include "NeighbourSearch.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "NeighbourSearchSimd.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace mn::sph {
namespace HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;

static_assert(HWY_LANES(float) <= kSearchSpare, "a compress store may write past the hit buffers");
static_assert(!HWY_MEM_OPS_MIGHT_FAULT || HWY_LANES(float) <= NeighbourGrid::paddedTail(),
              "a full load from the last point must stay in the grid's padded arrays");
#if !(HWY_TARGET <= HWY_AVX3)
static_assert(HWY_LANES(float) <= NeighbourGrid::paddedTail(), "the lane stores read S past hi");
#endif

// p[0, N) with the lanes off in m zero. Where masked loads do not suppress faults (and
// Highway 1.0.3's needs aligned data) a whole vector is loaded: the grid's arrays are
// padded for it.
template <class D, typename T>
HWY_INLINE hn::Vec<D> LoadTail(D d, hn::Mask<D> m, const T* p) {
#if HWY_MEM_OPS_MIGHT_FAULT
    return hn::IfThenElseZero(m, hn::LoadU(d, p));
#else
    return hn::MaskedLoad(m, d, p);
#endif
}

// The candidate tests' vector: AVX-512's full 16 lanes (compress stores); 4 lanes below,
// where branchless lane stores of 8 lanes measured slower than 4 (bench_sph, AVX2).
#if HWY_TARGET <= HWY_AVX3
using SearchTag = hn::ScalableTag<float>;
#else
using SearchTag = hn::CappedTag<float, 4>;
#endif

// First position k in [a, end) of a row sorted by x with X[k] > x (kStrict: >= x)
// when X[a-1] <= x: walks forward 8 at a time (two groups of 4, padded arrays), without
// data-dependent branches in the usual case of a short step (branch mispredictions cost
// more than the tests).
template <bool kStrict>
HWY_INLINE std::uint32_t AdvanceTo(const float* X, std::uint32_t a, std::uint32_t end, float x) {
    const hn::FixedTag<float, 4> d;
    const auto v = hn::Set(d, x);
    for (;;) {
        const auto q0 = hn::LoadU(d, X + a), q1 = hn::LoadU(d, X + a + 4);
        // Lanes still before x are a prefix (the row is sorted): the first one that is not.
        const intptr_t f0 = hn::FindFirstTrue(d, hn::Not(kStrict ? hn::Lt(q0, v) : hn::Le(q0, v)));
        const intptr_t f1 = hn::FindFirstTrue(d, hn::Not(kStrict ? hn::Lt(q1, v) : hn::Le(q1, v)));
        if (f0 >= 0) return std::min(a + std::uint32_t(f0), end);
        if (f1 >= 0) return std::min(a + 4 + std::uint32_t(f1), end);
        a += 8;
        if (a >= end) return end;
    }
}

// Appends, for each of Q query points p[q] (sorted position self0 + q, left out when
// kSelf), the point index S[k] of every sorted position k in [lo, hi) with
// |x_k - p|^2 < r2, ascending k, and (kDist) that squared distance. A full vector of
// candidates is loaded once per block of queries (the last, partial one by a masked
// load: lanes past hi are off); each query's hits are compressed to the front of a
// vector and stored whole, so the buffers need kSearchSpare entries past the count.
template <class D, bool kDist, int Q, bool kSelf>
HWY_INLINE void block(const float* X, const float* Y, const float* Z, const std::uint32_t* S, std::uint32_t lo,
                      std::uint32_t hi, std::uint32_t self0, const Vec3f* p, float r2, std::uint32_t* const* out,
                      float* const* out2, std::uint32_t* cnt) {
    const D d;
    const hn::RebindToUnsigned<decltype(d)> du;
    const std::uint32_t N = std::uint32_t(hn::Lanes(d));
    const auto rr = hn::Set(d, r2);
    const auto lane = hn::Iota(du, 0);
    for (std::uint32_t k = lo; k < hi; k += N) {
        const auto keep = hn::FirstN(d, hi - k);
        auto x = hn::Zero(d), y = hn::Zero(d), z = hn::Zero(d);
        auto idx = hn::Zero(du);  // (AVX-512 only: the narrower targets read S per lane)
        if (hi - k >= N) {
            x = hn::LoadU(d, X + k);
            y = hn::LoadU(d, Y + k);
            z = hn::LoadU(d, Z + k);
            idx = hn::LoadU(du, S + k);
        } else {
            x = LoadTail(d, keep, X + k);
            y = LoadTail(d, keep, Y + k);
            z = LoadTail(d, keep, Z + k);
            idx = LoadTail(du, hn::RebindMask(du, keep), S + k);
        }
        for (int q = 0; q < Q; ++q) {
            const auto dx = hn::Sub(x, hn::Set(d, p[q].x));
            const auto dy = hn::Sub(y, hn::Set(d, p[q].y));
            const auto dz = hn::Sub(z, hn::Set(d, p[q].z));
            // Same operation order as lengthSquared: (dx dx + dy dy) + dz dz.
            const auto d2 = hn::Add(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy)), hn::Mul(dz, dz));
            auto hit = hn::And(hn::Lt(d2, rr), keep);
            if constexpr (kSelf) {
                // self - k wraps past every lane when self < k.
                const std::uint32_t self = self0 + std::uint32_t(q);
                hit = hn::AndNot(hn::RebindMask(d, hn::Eq(lane, hn::Set(du, self - k))), hit);
            }
            if (hn::AllFalse(d, hit)) continue;
#if HWY_TARGET <= HWY_AVX3
            // AVX-512: a compress instruction puts the hits first; one whole store each.
            const std::uint32_t c = cnt[q];
            hn::StoreU(hn::Compress(idx, hn::RebindMask(du, hit)), du, out[q] + c);
            if constexpr (kDist) hn::StoreU(hn::Compress(d2, hit), d, out2[q] + c);
            cnt[q] = c + std::uint32_t(hn::CountTrue(d, hit));
#else
            // Narrower targets (Highway 1.0.3 emulates Compress there with a table it copies
            // on every call): each lane written, the count advanced by its bit (branchless).
            std::uint8_t bytes[8] = {};
            hn::StoreMaskBits(d, hit, bytes);
            std::uint64_t bits;
            std::memcpy(&bits, bytes, sizeof bits);
            HWY_ALIGN float e[HWY_LANES(float)];
            if constexpr (kDist) hn::Store(d2, d, e);
            std::uint32_t c = cnt[q];
            for (std::uint32_t l = 0; l < N; ++l) {
                out[q][c] = S[k + l];  // (padded: S is read past hi only within the grid's tail)
                if constexpr (kDist) out2[q][c] = e[l];
                c += std::uint32_t(bits >> l) & 1u;
            }
            cnt[q] = c;
#endif
        }
    }
}

}  // namespace

constexpr int kBlock = 4;  // points of a cell tested together against each candidate group

// The fluid lists of occupied cells [r.begin, r.end): returns the largest count
// found (stores at most `stride`).
std::uint32_t FluidChunk(const FluidChunkArgs& A, IndexRange r) {
    const NeighbourGrid& grid = *A.grid;
    const float *X = A.X, *Y = A.Y, *Z = A.Z;
    const std::uint32_t* S = A.S;
    const float r2 = A.r2, r2Wide = A.r2Wide, slack = A.slack, w = A.w;
    const std::uint32_t stride = A.stride;
    std::uint32_t localMax = 0;
    Row rows[9];
    std::uint32_t lo[9], hi[9];
    std::vector<std::uint32_t> hit;
    std::vector<float> hitD2;
    for (std::size_t o = r.begin; o < r.end; ++o) {
        const std::uint32_t cell = A.occupied[o];
        const int nrows = stencilRows(grid, grid.cellCoord(cell), rows);
        std::size_t total = 0;
        int selfRow = -1;  // the row holding the cell itself
        for (int row = 0; row < nrows; ++row) {
            lo[row] = hi[row] = rows[row].begin;
            total += rows[row].end - rows[row].begin;
            if (rows[row].begin <= grid.cellBegin(cell) && grid.cellBegin(cell) < rows[row].end) selfRow = row;
        }
        const std::size_t per = total + kSearchSpare;  // hit buffer per query
        if (hit.size() < kBlock * per) {
            hit.resize(kBlock * per);
            hitD2.resize(kBlock * per);
        }
        std::uint32_t* hitQ[kBlock];
        float* hitD2Q[kBlock];
        for (int q = 0; q < kBlock; ++q) {
            hitQ[q] = hit.data() + std::size_t(q) * per;
            hitD2Q[q] = hitD2.data() + std::size_t(q) * per;
        }
        // The cell's points come in ascending x, taken kBlock at a time: each
        // row's x-window (first p.x - h, last p.x + h) only moves forward; rows
        // whose [y, z] slab is out of every point's reach are skipped.
        const std::uint32_t cellEnd = grid.cellEnd(cell);
        for (std::uint32_t k0 = grid.cellBegin(cell); k0 < cellEnd; k0 += kBlock) {
            const int nq = int(std::min<std::uint32_t>(kBlock, cellEnd - k0));
            Vec3f p[kBlock];
            std::uint32_t cnt[kBlock] = {};
            for (int q = 0; q < nq; ++q) p[q] = {X[k0 + q], Y[k0 + q], Z[k0 + q]};
            const float xmin = p[0].x - w, xmax = p[nq - 1].x + w;
            for (int row = 0; row < nrows; ++row) {
                const Row& R = rows[row];
                float gap2 = rowGap2(R, p[0], slack);
                for (int q = 1; q < nq; ++q) gap2 = std::min(gap2, rowGap2(R, p[q], slack));
                if (gap2 >= r2Wide) continue;
                // (A skipped row's window stays behind: walking on from there is still right.)
                const std::uint32_t a = AdvanceTo<false>(X, lo[row], R.end, xmin);
                const std::uint32_t b = AdvanceTo<true>(X, hi[row] > a ? hi[row] : a, R.end, xmax);
                lo[row] = a;
                hi[row] = b;
                const bool self = row == selfRow;
                switch (nq) {
                    case 4:
                        if (self) block<SearchTag, true, 4, true>(X, Y, Z, S, a, b, k0, p, r2, hitQ, hitD2Q, cnt);
                        else block<SearchTag, true, 4, false>(X, Y, Z, S, a, b, k0, p, r2, hitQ, hitD2Q, cnt);
                        break;
                    case 3:
                        if (self) block<SearchTag, true, 3, true>(X, Y, Z, S, a, b, k0, p, r2, hitQ, hitD2Q, cnt);
                        else block<SearchTag, true, 3, false>(X, Y, Z, S, a, b, k0, p, r2, hitQ, hitD2Q, cnt);
                        break;
                    case 2:
                        if (self) block<SearchTag, true, 2, true>(X, Y, Z, S, a, b, k0, p, r2, hitQ, hitD2Q, cnt);
                        else block<SearchTag, true, 2, false>(X, Y, Z, S, a, b, k0, p, r2, hitQ, hitD2Q, cnt);
                        break;
                    default:
                        if (self) block<SearchTag, true, 1, true>(X, Y, Z, S, a, b, k0, p, r2, hitQ, hitD2Q, cnt);
                        else block<SearchTag, true, 1, false>(X, Y, Z, S, a, b, k0, p, r2, hitQ, hitD2Q, cnt);
                }
            }
            for (int q = 0; q < nq; ++q) {
                // The phase table, then store (ascending sorted position: rows in cell order).
                const std::uint32_t i = S[k0 + q];
                std::uint32_t* hq = hitQ[q];
                float* dq = hitD2Q[q];
                std::uint32_t kept = cnt[q];
                if (A.useMask) {
                    const std::uint8_t pi = A.phase[i];
                    kept = 0;
                    for (std::uint32_t h = 0; h < cnt[q]; ++h) {
                        const std::uint32_t j = hq[h];
                        hq[kept] = j;
                        dq[kept] = dq[h];
                        kept += A.phases->interacts[pi][A.phase[j]] ? 1u : 0u;
                    }
                }
                std::copy_n(hq, std::min(kept, stride), A.indices + std::size_t(i) * stride);
                std::copy_n(dq, std::min(kept, stride), A.distances2 + std::size_t(i) * stride);
                A.counts[i] = std::min(kept, stride);
                localMax = std::max(localMax, kept);
            }
        }
    }
    return localMax;
}

std::uint32_t BoundaryChunk(const BoundaryChunkArgs& A, IndexRange r) {
    const NeighbourGrid& g = *A.grid;
    const float *X = A.X, *Y = A.Y, *Z = A.Z;
    const std::uint32_t* S = A.S;
    const float r2 = A.r2, r2Wide = A.r2Wide, slack = A.slack, w = A.w;
    const std::uint32_t stride = A.stride;
    const CellCoord dims = g.dims();
    std::uint32_t localMax = 0;
    Row rows[9];
    std::uint32_t lo[9], hi[9];
    std::vector<std::uint32_t> hit;
    // Consecutive queries (fluid rows, reordered by cell, by x inside a cell) mostly share
    // a boundary cell and come in ascending x: reuse its stencil rows, and walk each row's
    // x-window (p.x - w, p.x + w) forward from the last query's, as the fluid lists do; a
    // new cell or a step back in x starts the windows again.
    CellCoord lastCell{-2, -2, -2};
    float lastX = 0;
    int nrows = 0;
    for (std::size_t i = r.begin; i < r.end; ++i) {
        const Vec3f p = A.queries[i];
        const CellCoord c = g.cellOf(p);
        std::uint32_t cnt = 0;
        const bool inGrid = g.inside(c);
        if (g.pointCount() > 0 && c.x >= -1 && c.y >= -1 && c.z >= -1 && c.x <= dims.x && c.y <= dims.y &&
            c.z <= dims.z && (!inGrid || A.near[g.cellIndex(c)])) {
            const bool newCell = !(c == lastCell);
            if (newCell) {
                nrows = stencilRows(g, c, rows);
                lastCell = c;
                std::size_t total = 0;
                for (int row = 0; row < nrows; ++row) total += rows[row].end - rows[row].begin;
                if (hit.size() < total + kSearchSpare) hit.resize(total + kSearchSpare);
            }
            if (newCell || p.x < lastX)
                for (int row = 0; row < nrows; ++row) lo[row] = hi[row] = rows[row].begin;
            lastX = p.x;
            std::uint32_t* outs[1] = {hit.data()};
            for (int row = 0; row < nrows; ++row) {
                const Row& R = rows[row];
                if (rowGap2(R, p, slack) >= r2Wide) continue;
                // (A skipped row's window stays behind: walking on from there is still right.)
                const std::uint32_t a = AdvanceTo<false>(X, lo[row], R.end, p.x - w);
                const std::uint32_t b = AdvanceTo<true>(X, hi[row] > a ? hi[row] : a, R.end, p.x + w);
                lo[row] = a;
                hi[row] = b;
                // 4 lanes on every target: a boundary row's x-window holds a few candidates.
                block<hn::CappedTag<float, 4>, false, 1, false>(X, Y, Z, S, a, b, ~0u, &p, r2, outs, nullptr, &cnt);
            }
            std::copy_n(hit.data(), std::min(cnt, stride), A.indices + i * stride);
        }
        A.counts[i] = std::min(cnt, stride);
        localMax = std::max(localMax, cnt);
    }
    return localMax;
}

std::int64_t SearchTarget() { return HWY_TARGET; }

}  // namespace HWY_NAMESPACE
}  // namespace mn::sph
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace mn::sph {

HWY_EXPORT(FluidChunk);
HWY_EXPORT(BoundaryChunk);
HWY_EXPORT(SearchTarget);

std::int64_t searchTarget() { return HWY_DYNAMIC_DISPATCH(SearchTarget)(); }

std::uint32_t fluidChunk(const FluidChunkArgs& a, IndexRange r) { return HWY_DYNAMIC_DISPATCH(FluidChunk)(a, r); }

std::uint32_t boundaryChunk(const BoundaryChunkArgs& a, IndexRange r) {
    return HWY_DYNAMIC_DISPATCH(BoundaryChunk)(a, r);
}

}  // namespace mn::sph
#endif
