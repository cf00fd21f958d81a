#pragma once
// Pair loops in groups of 4 list entries (lanes 0..3), shared by the DFSPH passes and the
// viscosity: each lane sums its entries in list order and the lanes are added as
// (l0 + l1) + (l2 + l3), on the SSE2 path and on the scalar one (MN_SCALAR) alike, so
// both give the same bits on any thread count. A last partial group repeats its last
// index in the unused lanes, whose terms are masked to +0.
// Private to the module (internal linkage: each file compiles its own copy).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>

#include "minnaert/engine/Math.h"
#include "Simd.h"

namespace mn::sph {
namespace {

#if MN_SPH_SSE2
// All-ones in lanes [0, k), zero above (k in 1..4).
inline __m128 laneMask(std::size_t k) {
    alignas(16) static constexpr std::uint32_t bits[8] = {~0u, ~0u, ~0u, ~0u, 0u, 0u, 0u};
    return _mm_loadu_ps(reinterpret_cast<const float*>(bits + 4 - k));
}
// The x, y, z of v[j[0..3]] in lanes 0..3 (loads 12 bytes of each, no more).
inline void gather3(const Vec3f* v, const std::uint32_t* j, __m128& X, __m128& Y, __m128& Z) {
    const __m128 z = _mm_setzero_ps();
    const __m128 a0 = _mm_loadl_pi(z, reinterpret_cast<const __m64*>(&v[j[0]].x));
    const __m128 a1 = _mm_loadl_pi(z, reinterpret_cast<const __m64*>(&v[j[1]].x));
    const __m128 a2 = _mm_loadl_pi(z, reinterpret_cast<const __m64*>(&v[j[2]].x));
    const __m128 a3 = _mm_loadl_pi(z, reinterpret_cast<const __m64*>(&v[j[3]].x));
    const __m128 t0 = _mm_unpacklo_ps(a0, a1), t1 = _mm_unpacklo_ps(a2, a3);  // x0 x1 y0 y1, x2 x3 y2 y3
    X = _mm_movelh_ps(t0, t1);
    Y = _mm_movehl_ps(t1, t0);
    Z = _mm_setr_ps(v[j[0]].z, v[j[1]].z, v[j[2]].z, v[j[3]].z);
}
// (l0 + l1) + (l2 + l3).
inline float sumLanes(__m128 v) {
    const __m128 p = _mm_add_ps(v, _mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 3, 1, 1)));  // l0+l1 in 0, l2+l3 in 2
    return _mm_cvtss_f32(_mm_add_ss(p, _mm_movehl_ps(p, p)));
}
#endif

// Indices of entries t.. of a list in a last group of 4, the last one repeated.
inline void tailFill(std::span<const std::uint32_t> list, std::size_t t, std::uint32_t* j) {
    for (std::size_t l = 0; l < 4; ++l) j[l] = list[std::min(t + l, list.size() - 1)];
}

// group(t, j, lanes) for the list's entries t..t+3 (indices j, `lanes` of them real): full
// groups in order, then the last, partial one with its last index repeated (tailFill).
template <class Group>
inline void forEachGroup(std::span<const std::uint32_t> list, Group&& group) {
    const std::size_t m = list.size();
    std::size_t t = 0;
    for (; t + 4 <= m; t += 4) group(t, list.data() + t, std::size_t(4));
    if (t < m) {
        std::uint32_t j[4];
        tailFill(list, t, j);
        group(t, j, m - t);
    }
}

}  // namespace
}  // namespace mn::sph
