#pragma once
// Private to the SPH module: the pieces of the fluid neighbour-list build that
// NeighbourLists.cpp (SSE2 or scalar) and NeighbourListsAvx512.cpp (16 lanes,
// included there under an AVX-512 target pragma) share. Everything here has
// internal linkage on purpose: each of the two translation units gets its own
// copy, compiled for its own instruction set, and none can stand in for the other
// at link time. The per-cell loop (fluidChunk) is one template over the
// candidate test, so both builds walk cells, rows and windows the same way and
// store the same lists, bit for bit (tested).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "Simd.h"
#include "minnaert/engine/JobSystem.h"
#include "minnaert/sph/NeighbourGrid.h"
#include "minnaert/sph/NeighbourLists.h"
#include "minnaert/sph/Particles.h"

namespace mn::sph {

// What one chunk of occupied cells needs from buildFluidNeighbours.
struct FluidChunkArgs {
    const NeighbourGrid* grid;
    const float *X, *Y, *Z;    // sorted coordinates (padded)
    const std::uint32_t* S;    // sorted position -> point index
    const std::uint32_t* occupied;
    float r2, r2Wide, slack, w;  // radius^2, widened radius^2, pruning slack, x-window half-width
    bool useMask;                // apply the phase table
    const std::uint8_t* phase;
    const PhaseTable* phases;
    std::uint32_t stride;
    std::uint32_t* indices;      // out: [i * stride, ...)
    float* distances2;
    std::uint32_t* counts;
};

namespace {

// One x-row of the 3x3x3 stencil: three consecutive cells along x, i.e. one
// contiguous range of sorted positions, sorted by x (NeighbourGrid orders each
// cell by x). lo/hi are the [y, z] bounds of the row's cells [m].
struct Row {
    std::uint32_t begin, end;
    float ylo, yhi, zlo, zhi;
};

// The (non-empty) rows of the stencil around cell c.
inline int stencilRows(const NeighbourGrid& g, CellCoord c, Row (&rows)[9]) {
    const CellCoord d = g.dims();
    const int x0 = std::max(c.x - 1, 0), x1 = std::min(c.x + 1, d.x - 1);
    int count = 0;
    if (x0 > x1) return 0;
    const float cs = g.cellSize();
    const Vec3f o = g.origin();
    for (int dz = -1; dz <= 1; ++dz) {
        const int z = c.z + dz;
        if (z < 0 || z >= d.z) continue;
        for (int dy = -1; dy <= 1; ++dy) {
            const int y = c.y + dy;
            if (y < 0 || y >= d.y) continue;
            const std::uint32_t a = g.cellIndex({x0, y, z}), b = g.cellIndex({x1, y, z});
            const std::uint32_t rb = g.cellBegin(a), re = g.cellEnd(b);
            if (rb < re) rows[count++] = {rb, re, o.y + float(y) * cs, o.y + float(y + 1) * cs,
                                          o.z + float(z) * cs, o.z + float(z + 1) * cs};
        }
    }
    return count;
}

// Widening [m] of the geometric pruning below, so that it never drops a pair the
// exact test (float |d|^2 < r^2, as a brute-force search computes it) keeps: cell
// bounds are origin + c h in float while points are binned by floor((x - o) / h).
inline float pruneSlack(const NeighbourGrid& g) {
    const Vec3f o = g.origin();
    const CellCoord d = g.dims();
    const float cs = g.cellSize();
    const float extent = float(std::max({d.x, d.y, d.z})) * cs;
    const float mag = std::max({std::abs(o.x), std::abs(o.y), std::abs(o.z)}) + extent;
    return 1e-4f * cs + 1e-5f * mag;
}

// Squared distance [m^2] from p to the [y, z] slab of a row (a lower bound for
// every candidate of the row, made smaller by `slack`).
inline float rowGap2(const Row& row, Vec3f p, float slack) {
    const float gy = std::max(std::max(row.ylo - slack - p.y, p.y - row.yhi - slack), 0.0f);
    const float gz = std::max(std::max(row.zlo - slack - p.z, p.z - row.zhi - slack), 0.0f);
    return gy * gy + gz * gz;
}

// First position k in [a, end) of a row sorted by x with X[k] > x (kStrict: >= x)
// when X[a-1] <= x: walks forward 4 at a time, without data-dependent branches in
// the usual case of a short step (branch mispredictions cost more than the tests).
template <bool kStrict>
inline std::uint32_t advanceTo(const float* X, std::uint32_t a, std::uint32_t end, float x) {
#if MN_SPH_SSE2
    const __m128 v = _mm_set1_ps(x);
    for (;;) {
        const __m128 q0 = _mm_loadu_ps(X + a), q1 = _mm_loadu_ps(X + a + 4);
        const unsigned m = unsigned(_mm_movemask_ps(kStrict ? _mm_cmplt_ps(q0, v) : _mm_cmple_ps(q0, v))) |
                           unsigned(_mm_movemask_ps(kStrict ? _mm_cmplt_ps(q1, v) : _mm_cmple_ps(q1, v))) << 4;
        const unsigned step = unsigned(std::countr_zero(~m));  // lanes still before x (a prefix: sorted)
        a += step;
        if (step < 8 || a >= end) return a < end ? a : end;
    }
#else
    while (a < end && (kStrict ? X[a] < x : X[a] <= x)) ++a;
    return a;
#endif
}

// Appends to `out` the point index S[k] of every sorted position k in [lo, hi),
// k != self, with |x_k - p|^2 < r2, ascending k, and (if out2) that squared
// distance to out2. 4 candidates at a time: the arrays are padded so loads past
// hi stay in bounds; lanes past hi are masked off; the store is branchless (each
// lane written, the count advanced by its bit).
template <bool kDist, bool kSelf>
inline std::uint32_t testRange(const float* X, const float* Y, const float* Z, const std::uint32_t* S,
                               std::uint32_t lo, std::uint32_t hi, std::uint32_t self, Vec3f p, float r2,
                               std::uint32_t* out, float* out2, std::uint32_t cnt) {
#if MN_SPH_SSE2
    const __m128 px = _mm_set1_ps(p.x), py = _mm_set1_ps(p.y), pz = _mm_set1_ps(p.z), rr = _mm_set1_ps(r2);
    auto group = [&](std::uint32_t k, unsigned keep) {
        const __m128 dx = _mm_sub_ps(_mm_loadu_ps(X + k), px);
        const __m128 dy = _mm_sub_ps(_mm_loadu_ps(Y + k), py);
        const __m128 dz = _mm_sub_ps(_mm_loadu_ps(Z + k), pz);
        // Same operation order as lengthSquared: (dx dx + dy dy) + dz dz.
        const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
        unsigned bits = unsigned(_mm_movemask_ps(_mm_cmplt_ps(d2, rr))) & keep;
        if constexpr (kSelf)
            if (self - k < 4) bits &= ~(1u << (self - k));
        alignas(16) float e[4];
        if constexpr (kDist) _mm_store_ps(e, d2);
        for (unsigned lane = 0; lane < 4; ++lane) {
            out[cnt] = S[k + lane];
            if constexpr (kDist) out2[cnt] = e[lane];
            cnt += (bits >> lane) & 1u;
        }
    };
    std::uint32_t k = lo;
    for (; k + 4 <= hi; k += 4) group(k, 0xFu);
    if (k < hi) group(k, (1u << (hi - k)) - 1u);  // lanes past hi masked off
#else
    for (std::uint32_t k = lo; k < hi; ++k) {
        const float dx = X[k] - p.x, dy = Y[k] - p.y, dz = Z[k] - p.z;
        const float d2 = dx * dx + dy * dy + dz * dz;
        if (d2 < r2 && (!kSelf || k != self)) {
            if constexpr (kDist) out2[cnt] = d2;
            out[cnt++] = S[k];
        }
    }
#endif
    return cnt;
}

// testRange for a block of Q queries of one cell against the same candidates:
// each group of 4 candidates is loaded once and tested against every query of
// the block (the x-window is the union of theirs; the exact test decides).
template <int Q, bool kSelf>
inline void testRangeBlock(const float* X, const float* Y, const float* Z, const std::uint32_t* S, std::uint32_t lo,
                           std::uint32_t hi, std::uint32_t self0, const Vec3f* p, float r2, std::uint32_t* const* out,
                           float* const* out2, std::uint32_t* cnt) {
#if MN_SPH_SSE2
    const __m128 rr = _mm_set1_ps(r2);
    __m128 px[Q], py[Q], pz[Q];
    for (int q = 0; q < Q; ++q) {
        px[q] = _mm_set1_ps(p[q].x);
        py[q] = _mm_set1_ps(p[q].y);
        pz[q] = _mm_set1_ps(p[q].z);
    }
    auto group = [&](std::uint32_t k, unsigned keep) {
        const __m128 x = _mm_loadu_ps(X + k), y = _mm_loadu_ps(Y + k), z = _mm_loadu_ps(Z + k);
        for (int q = 0; q < Q; ++q) {
            const __m128 dx = _mm_sub_ps(x, px[q]), dy = _mm_sub_ps(y, py[q]), dz = _mm_sub_ps(z, pz[q]);
            // Same operation order as lengthSquared: (dx dx + dy dy) + dz dz.
            const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
            unsigned bits = unsigned(_mm_movemask_ps(_mm_cmplt_ps(d2, rr))) & keep;
            if constexpr (kSelf) {
                const std::uint32_t self = self0 + std::uint32_t(q);
                if (self - k < 4) bits &= ~(1u << (self - k));
            }
            if (bits == 0) continue;
            alignas(16) float e[4];
            _mm_store_ps(e, d2);
            std::uint32_t c = cnt[q];
            for (unsigned lane = 0; lane < 4; ++lane) {
                out[q][c] = S[k + lane];
                out2[q][c] = e[lane];
                c += (bits >> lane) & 1u;
            }
            cnt[q] = c;
        }
    };
    std::uint32_t k = lo;
    for (; k + 4 <= hi; k += 4) group(k, 0xFu);
    if (k < hi) group(k, (1u << (hi - k)) - 1u);  // lanes past hi masked off
#else
    for (int q = 0; q < Q; ++q)
        cnt[q] = testRange<true, kSelf>(X, Y, Z, S, lo, hi, self0 + std::uint32_t(q), p[q], r2, out[q], out2[q], cnt[q]);
#endif
}


// Candidate tests of the baseline build (SSE2, or scalar with MN_SCALAR).
struct BaselineTests {
    static constexpr std::uint32_t kSpare = 4;  // entries a query's hit buffer needs past its count
    template <int Q, bool kSelf>
    static void block(const float* X, const float* Y, const float* Z, const std::uint32_t* S, std::uint32_t lo,
                      std::uint32_t hi, std::uint32_t self0, const Vec3f* p, float r2, std::uint32_t* const* out,
                      float* const* out2, std::uint32_t* cnt) {
        if constexpr (Q == 4) {
            testRangeBlock<4, kSelf>(X, Y, Z, S, lo, hi, self0, p, r2, out, out2, cnt);
        } else {
            for (int q = 0; q < Q; ++q)
                cnt[q] = testRange<true, kSelf>(X, Y, Z, S, lo, hi, self0 + std::uint32_t(q), p[q], r2, out[q], out2[q],
                                                cnt[q]);
        }
    }
};

constexpr int kBlock = 4;  // points of a cell tested together against each candidate group

// The fluid lists of occupied cells [r.begin, r.end): returns the largest count
// found (stores at most `stride`). Tests::block<Q, kSelf> appends, for Q query
// points, the candidates of [lo, hi) within r2 (indices and |d|^2, ascending).
template <class Tests>
inline std::uint32_t fluidChunk(const FluidChunkArgs& A, IndexRange r) {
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
        const std::size_t per = total + Tests::kSpare;  // hit buffer per query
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
                const std::uint32_t a = advanceTo<false>(X, lo[row], R.end, xmin);
                const std::uint32_t b = advanceTo<true>(X, hi[row] > a ? hi[row] : a, R.end, xmax);
                lo[row] = a;
                hi[row] = b;
                const bool self = row == selfRow;
                switch (nq) {
                    case 4:
                        if (self) Tests::template block<4, true>(X, Y, Z, S, a, b, k0, p, r2, hitQ, hitD2Q, cnt);
                        else Tests::template block<4, false>(X, Y, Z, S, a, b, k0, p, r2, hitQ, hitD2Q, cnt);
                        break;
                    case 3:
                        if (self) Tests::template block<3, true>(X, Y, Z, S, a, b, k0, p, r2, hitQ, hitD2Q, cnt);
                        else Tests::template block<3, false>(X, Y, Z, S, a, b, k0, p, r2, hitQ, hitD2Q, cnt);
                        break;
                    case 2:
                        if (self) Tests::template block<2, true>(X, Y, Z, S, a, b, k0, p, r2, hitQ, hitD2Q, cnt);
                        else Tests::template block<2, false>(X, Y, Z, S, a, b, k0, p, r2, hitQ, hitD2Q, cnt);
                        break;
                    default:
                        if (self) Tests::template block<1, true>(X, Y, Z, S, a, b, k0, p, r2, hitQ, hitD2Q, cnt);
                        else Tests::template block<1, false>(X, Y, Z, S, a, b, k0, p, r2, hitQ, hitD2Q, cnt);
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

}  // namespace
}  // namespace mn::sph
