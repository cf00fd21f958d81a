// The fluid neighbour-list build with 16-lane AVX-512 candidate tests;
// buildFluidNeighbours calls it only when hasAvx512Search().
//
// Only this file's own functions are compiled for AVX-512: every header the
// shared code needs (the standard library, Eigen, the engine) is included first,
// for the baseline instruction set, and the target pragma then covers
// NeighbourSearch.h (internal linkage) and the code below. Compiling the whole
// file with -mavx512f instead would also compile the inline functions it uses
// from those headers (std::vector, Eigen) for AVX-512, and the linker may keep
// such a copy for the whole program, which would then fault on other CPUs.
// CMake compiles the file with -ffp-contract=off, so that
// |d|^2 = (dx dx + dy dy) + dz dz rounds as in the SSE2 and scalar builds (no
// fused multiply-add).
//
// Against the 4-lane SSE2 tests, a group of 16 candidates is loaded once per
// block of 4 query points and each query's hits are stored by two compress
// instructions instead of eight per-lane stores. Same lists, same order, same
// distances (tests/sph/test_grid.cpp compares the two builds).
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

#if MN_SPH_AVX512
#include <immintrin.h>
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx512f,popcnt"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx512f,popcnt")
#endif
#endif

#include "NeighbourSearch.h"

namespace mn::sph {

#if MN_SPH_AVX512
namespace {

struct Avx512Tests {
    // A compress stores all 16 lanes (the hits first): spare room past the count.
    static constexpr std::uint32_t kSpare = 16;

    // Appends, for each of Q query points p[q] (sorted position self0 + q, left out
    // when kSelf), the sorted positions' point indices S[k], k in [lo, hi), with
    // |x_k - p|^2 < r2, ascending k, with that squared distance.
    template <int Q, bool kSelf>
    static void block(const float* X, const float* Y, const float* Z, const std::uint32_t* S, std::uint32_t lo,
                      std::uint32_t hi, std::uint32_t self0, const Vec3f* p, float r2, std::uint32_t* const* out,
                      float* const* out2, std::uint32_t* cnt) {
        const __m512 rr = _mm512_set1_ps(r2);
        __m512 px[Q], py[Q], pz[Q];
        for (int q = 0; q < Q; ++q) {
            px[q] = _mm512_set1_ps(p[q].x);
            py[q] = _mm512_set1_ps(p[q].y);
            pz[q] = _mm512_set1_ps(p[q].z);
        }
        for (std::uint32_t k = lo; k < hi; k += 16) {
            // Lanes past hi are masked off (masked loads do not touch them).
            const __mmask16 keep = hi - k >= 16 ? __mmask16(0xFFFF) : __mmask16((1u << (hi - k)) - 1u);
            const __m512 x = _mm512_maskz_loadu_ps(keep, X + k);
            const __m512 y = _mm512_maskz_loadu_ps(keep, Y + k);
            const __m512 z = _mm512_maskz_loadu_ps(keep, Z + k);
            const __m512i idx = _mm512_maskz_loadu_epi32(keep, S + k);
            for (int q = 0; q < Q; ++q) {
                const __m512 dx = _mm512_sub_ps(x, px[q]), dy = _mm512_sub_ps(y, py[q]), dz = _mm512_sub_ps(z, pz[q]);
                // Same operation order as lengthSquared: (dx dx + dy dy) + dz dz.
                const __m512 d2 =
                    _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)), _mm512_mul_ps(dz, dz));
                unsigned bits = unsigned(_mm512_mask_cmp_ps_mask(keep, d2, rr, _CMP_LT_OQ));
                if constexpr (kSelf) {
                    const std::uint32_t self = self0 + std::uint32_t(q);
                    if (self - k < 16) bits &= ~(1u << (self - k));
                }
                if (bits == 0) continue;
                // Compress into a register, then one plain store (a compress straight to
                // memory is microcoded and slow on some cores).
                const std::uint32_t c = cnt[q];
                _mm512_storeu_si512(out[q] + c, _mm512_maskz_compress_epi32(__mmask16(bits), idx));
                _mm512_storeu_ps(out2[q] + c, _mm512_maskz_compress_ps(__mmask16(bits), d2));
                cnt[q] = c + std::uint32_t(std::popcount(bits));
            }
        }
    }
};

}  // namespace

std::uint32_t fluidChunkAvx512(const FluidChunkArgs& a, IndexRange r) { return fluidChunk<Avx512Tests>(a, r); }

#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif

bool avx512SearchCompiled() { return true; }

#else

std::uint32_t fluidChunkAvx512(const FluidChunkArgs& a, IndexRange r) { return fluidChunk<BaselineTests>(a, r); }
bool avx512SearchCompiled() { return false; }

#endif

}  // namespace mn::sph
