#pragma once
// The SPH module's SIMD layer (Google Highway, libhwy-dev): the neighbour-list candidate
// tests are one source compiled once per SIMD target (src/NeighbourSearchSimd.cpp), and
// each call runs the best target this CPU supports, chosen at run time. Every target
// gives the same results bit for bit; these functions name the targets and narrow the
// choice, so tests and benchmarks can compare them.
#include <string>
#include <vector>

namespace mn::sph {

// The targets compiled into the module that this CPU runs, best first, by Highway's
// names (on x86-64: "AVX3" (AVX-512), "AVX2", "SSE4", "SSSE3", "EMU128" (portable, 4
// lanes); an MN_SCALAR build compiles "EMU128" alone).
std::vector<std::string> simdTargets();

// The target calls run on now.
std::string simdTarget();

// Run every later call on `name` (one of simdTargets()), or on the best target again
// for "". Throws std::invalid_argument naming the target and the choices when `name`
// is not one of them. Process-wide: call it while no other thread runs the module.
void setSimdTarget(const std::string& name);

}  // namespace mn::sph
