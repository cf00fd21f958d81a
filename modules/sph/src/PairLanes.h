// Pair loops in groups of 4 list entries (lanes 0..3), shared by the DFSPH passes and the
// viscosity forces, on Highway's 4-lane vectors (hn::FixedTag<float, 4>) on every SIMD
// target: each lane sums its entries in list order and the lanes are added as
// (l0 + l1) + (l2 + l3), so every target (SSE4, AVX2, AVX-512, the portable EMU128)
// gives the same bits, as does any thread count. A last partial group repeats its last
// index in the unused lanes, whose terms are masked to +0.
// Per-target header: include it after hwy/highway.h in a file compiled by
// hwy/foreach_target.h (it is re-included for each target; no include guard on purpose).
#if defined(MN_SPH_PAIR_LANES_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef MN_SPH_PAIR_LANES_H_
#undef MN_SPH_PAIR_LANES_H_
#else
#define MN_SPH_PAIR_LANES_H_
#endif

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>

#include "hwy/highway.h"
#include "minnaert/engine/Math.h"

HWY_BEFORE_NAMESPACE();
namespace mn::sph {
namespace HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;
using D4 = hn::FixedTag<float, 4>;
using V4 = hn::Vec<D4>;

// v in lanes [0, k), +0 above (k in 1..4).
HWY_INLINE V4 keepLanes(V4 v, std::size_t k) { return hn::IfThenElseZero(hn::FirstN(D4(), k), v); }

// (a, b, c, d) in lanes 0..3.
HWY_INLINE V4 set4(float a, float b, float c, float d) {
    const D4 d4;
    const hn::FixedTag<float, 2> d2;
    const V4 ab = hn::InterleaveLower(d4, hn::ZeroExtendVector(d4, hn::Set(d2, a)), hn::ZeroExtendVector(d4, hn::Set(d2, b)));
    const V4 cd = hn::InterleaveLower(d4, hn::ZeroExtendVector(d4, hn::Set(d2, c)), hn::ZeroExtendVector(d4, hn::Set(d2, d)));
    return hn::ConcatLowerLower(d4, cd, ab);
}

// The x, y, z of v[j[0..3]] in lanes 0..3 (loads 8 bytes at a time, inside each Vec3f).
HWY_INLINE void gather3(const Vec3f* v, const std::uint32_t* j, V4& X, V4& Y, V4& Z) {
    const D4 d4;
    const hn::FixedTag<float, 2> d2;
    auto pair = [&](const float* p) { return hn::ZeroExtendVector(d4, hn::LoadU(d2, p)); };
    const V4 t0 = hn::InterleaveLower(d4, pair(&v[j[0]].x), pair(&v[j[1]].x));  // x0 x1 y0 y1
    const V4 t1 = hn::InterleaveLower(d4, pair(&v[j[2]].x), pair(&v[j[3]].x));  // x2 x3 y2 y3
    const V4 u0 = hn::InterleaveLower(d4, pair(&v[j[0]].y), pair(&v[j[1]].y));  // y0 y1 z0 z1
    const V4 u1 = hn::InterleaveLower(d4, pair(&v[j[2]].y), pair(&v[j[3]].y));  // y2 y3 z2 z3
    X = hn::ConcatLowerLower(d4, t1, t0);
    Y = hn::ConcatUpperUpper(d4, t1, t0);
    Z = hn::ConcatUpperUpper(d4, u1, u0);
}

// (l0 + l1) + (l2 + l3).
HWY_INLINE float sumLanes(V4 v) {
    const V4 p = hn::Add(v, hn::Shuffle2301(v));  // l0 + l1 in lane 0, l2 + l3 in lane 2
    return hn::GetLane(hn::Add(p, hn::Shuffle1032(p)));
}

// Indices of entries t.. of a list in a last group of 4, the last one repeated.
HWY_INLINE void tailFill(std::span<const std::uint32_t> list, std::size_t t, std::uint32_t* j) {
    for (std::size_t l = 0; l < 4; ++l) j[l] = list[std::min(t + l, list.size() - 1)];
}

// group(t, j, lanes) for the list's entries t..t+3 (indices j, `lanes` of them real): full
// groups in order, then the last, partial one with its last index repeated (tailFill).
template <class Group>
HWY_INLINE void forEachGroup(std::span<const std::uint32_t> list, Group&& group) {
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
}  // namespace HWY_NAMESPACE
}  // namespace mn::sph
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
