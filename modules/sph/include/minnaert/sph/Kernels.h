#pragma once
// SPH smoothing kernels with compact support radius h (data, not a static).
//
// MuellerKernel: Mueller, Charypar, Gross 2003 as in the thesis (3.1.2):
//   density     poly6      W(r)      = 315/(64 pi h^9) (h^2 - r^2)^3
//   pressure    spiky      grad W(r) = -45/(pi h^6) (h - r)^2 r/|r|
//   viscosity   visc. lap  lap W(r)  = 45/(pi h^6) (h - r)
// CubicSplineKernel: Monaghan 1992 cubic spline, support h (as in SPlisHSPlasH),
//   used for density and gradient; viscosity still uses the Mueller viscosity
//   Laplacian (always positive, so 3.13 only damps).
//
// Hot loops are templated on the kernel type; Kernels::dispatch picks it once.
#include <cmath>
#include <numbers>
#include <string>

#include "minnaert/engine/Math.h"

namespace mn::sph {

enum class KernelKind { Mueller, CubicSpline };

struct MuellerKernel {
    float h = 0, h2 = 0, poly6 = 0, spiky = 0, visc = 0;
    explicit MuellerKernel(float radius = 1.0f) {
        const float pi = std::numbers::pi_v<float>;
        h = radius;
        h2 = h * h;
        poly6 = 315.0f / (64.0f * pi * std::pow(h, 9.0f));
        spiky = -45.0f / (pi * std::pow(h, 6.0f));
        visc = 45.0f / (pi * std::pow(h, 6.0f));
    }
    // W from squared distance (poly6).
    float W(float r2) const {
        const float d = h2 - r2;
        return r2 < h2 ? poly6 * d * d * d : 0.0f;
    }
    float W0() const { return poly6 * h2 * h2 * h2; }
    // Scalar g so that grad W = g * rij (rij = xi - xj, r = |rij| > 0); spiky.
    float gradFactor(float r) const {
        if (r >= h || r <= 1e-12f) return 0.0f;
        const float d = h - r;
        return spiky * d * d / r;
    }
    Vec3f gradW(Vec3f rij, float r) const { return rij * gradFactor(r); }
    float viscosityLaplacian(float r) const { return r < h ? visc * (h - r) : 0.0f; }
};

struct CubicSplineKernel {
    float h = 0, h2 = 0, invH = 0, k = 0, l = 0, visc = 0;
    explicit CubicSplineKernel(float radius = 1.0f) {
        const float pi = std::numbers::pi_v<float>;
        h = radius;
        h2 = h * h;
        invH = 1.0f / h;
        k = 8.0f / (pi * h * h * h);
        l = 48.0f / (pi * h * h * h);
        visc = 45.0f / (pi * std::pow(h, 6.0f));
    }
    // W and gradFactor evaluate both pieces and select (no branches), so the per-pair
    // loops over a list vectorise; the same values as the piecewise form, bit for bit.
    float W(float r2) const {
        const float q = std::sqrt(r2) * invH;
        const float d = 1.0f - q;
        const float inner = k * (6.0f * q * q * q - 6.0f * q * q + 1.0f), outer = k * 2.0f * d * d * d;
        const float w = q <= 0.5f ? inner : outer;
        return r2 < h2 ? w : 0.0f;
    }
    float W0() const { return k; }
    float gradFactor(float r) const {
        const float q = r * invH;
        // grad W = l * f(q) * rij / (r h)
        const float f = q <= 0.5f ? q * (3.0f * q - 2.0f) : -(1.0f - q) * (1.0f - q);
        const float g = l * f * invH / r;  // r = 0: NaN, selected away below
        return r < h && r > 1e-12f ? g : 0.0f;
    }
    Vec3f gradW(Vec3f rij, float r) const { return rij * gradFactor(r); }
    float viscosityLaplacian(float r) const { return r < h ? visc * (h - r) : 0.0f; }
};

struct Kernels {
    KernelKind kind = KernelKind::Mueller;
    float supportRadius = 0;  // h [m]
    MuellerKernel mueller;
    CubicSplineKernel cubic;

    Kernels() = default;
    Kernels(KernelKind k, float h) : kind(k), supportRadius(h), mueller(h), cubic(h) {}

    // f(kernel) with the concrete kernel type, chosen once per loop.
    template <class F>
    decltype(auto) dispatch(F&& f) const {
        if (kind == KernelKind::CubicSpline) return f(cubic);
        return f(mueller);
    }
};

const char* kernelName(KernelKind k);
KernelKind kernelFromName(const std::string& name);  // "mueller" | "cubic"

}  // namespace mn::sph
