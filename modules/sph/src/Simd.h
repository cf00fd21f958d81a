#pragma once
// MN_SPH_SSE2: the hot loops' SSE2 paths (x86-64 always has SSE2). The MN_SCALAR build
// option (MN_NO_SIMD) takes the portable scalar loops instead, so that CI runs them; they
// sum in the same lane order as the SSE2 ones.
#if defined(__SSE2__) && !defined(MN_NO_SIMD)
#define MN_SPH_SSE2 1
#include <emmintrin.h>
#else
#define MN_SPH_SSE2 0
#endif
