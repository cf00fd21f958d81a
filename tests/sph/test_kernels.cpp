#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "minnaert/sph/Kernels.h"

using namespace mn;
using namespace mn::sph;

namespace {
// Midpoint quadrature over the support cube with n cells per h.
template <class K, class F>
double integrate(const K&, float h, int n, F&& f) {
    const double d = 2.0 * h / n;
    double sum = 0;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const Vec3f x{float(-h + (i + 0.5) * d), float(-h + (j + 0.5) * d), float(-h + (k + 0.5) * d)};
                sum += f(x) * d * d * d;
            }
    return sum;
}

template <class K>
void checkKernel(const K& k, float h) {
    // Integral of W is 1.
    const double I = integrate(k, h, 80, [&](Vec3f x) { return double(k.W(lengthSquared(x))); });
    CHECK(I == doctest::Approx(1.0).epsilon(0.005));
    // Non-negative, zero outside the support, symmetric.
    for (float r = 0; r < 1.5f * h; r += 0.01f * h) {
        CHECK(k.W(r * r) >= 0);
        if (r >= h) CHECK(k.W(r * r) == 0);
        CHECK(k.viscosityLaplacian(r) >= 0);
    }
    // Gradient antisymmetric, pointing inward; integral of x . grad W = -3 (normalised kernel).
    const Vec3f a{0.3f * h, -0.2f * h, 0.1f * h};
    const Vec3f ga = k.gradW(a, length(a)), gb = k.gradW(-a, length(a));
    CHECK(ga.x == doctest::Approx(-gb.x));
    CHECK(dot(ga, a) < 0);
    const double J = integrate(k, h, 80, [&](Vec3f x) { return double(dot(x, k.gradW(x, length(x)))); });
    CHECK(J == doctest::Approx(-3.0).epsilon(0.02));
    // Gradients sum to zero over a symmetric lattice.
    Vec3f sum{};
    const float s = h / 2;
    for (int z = -2; z <= 2; ++z)
        for (int y = -2; y <= 2; ++y)
            for (int x = -2; x <= 2; ++x) {
                const Vec3f d{x * s, y * s, z * s};
                sum += k.gradW(d, length(d));
            }
    CHECK(length(sum) < 1e-3f * length(ga));
}
}  // namespace

TEST_CASE("kernels: integral 1, gradients sum to zero, symmetry (Mueller and cubic spline)") {
    for (float h : {0.04f, 0.1f}) {
        checkKernel(MuellerKernel(h), h);
        checkKernel(CubicSplineKernel(h), h);
    }
}

TEST_CASE("cubic spline gradient is the derivative of W") {
    const float h = 0.1f;
    CubicSplineKernel k(h);
    for (float r = 0.05f * h; r < 0.95f * h; r += 0.1f * h) {
        const float e = 1e-4f * h;
        const float dWdr = (k.W((r + e) * (r + e)) - k.W((r - e) * (r - e))) / (2 * e);
        const Vec3f g = k.gradW({r, 0, 0}, r);
        CHECK(g.x == doctest::Approx(dWdr).epsilon(0.01));
    }
}

TEST_CASE("cubic spline: the branch-free W and gradient equal the piecewise Monaghan 1992 form, bit for bit") {
    // The kernel selects between its two pieces without branches (so list loops vectorise);
    // here the plain piecewise form, as written in the paper, at r = 0, the joint q = 1/2,
    // the support edge, outside it, and a fine sweep.
    const float h = 0.05128f;
    const CubicSplineKernel k(h);
    const float pi = std::numbers::pi_v<float>;
    const float kk = 8.0f / (pi * h * h * h), l = 48.0f / (pi * h * h * h), invH = 1.0f / h;
    auto W = [&](float r2) {
        if (r2 >= h * h) return 0.0f;
        const float q = std::sqrt(r2) * invH;
        if (q <= 0.5f) return kk * (6.0f * q * q * q - 6.0f * q * q + 1.0f);
        const float d = 1.0f - q;
        return kk * 2.0f * d * d * d;
    };
    auto G = [&](float r) {
        if (r >= h || r <= 1e-12f) return 0.0f;
        const float q = r * invH;
        const float f = q <= 0.5f ? q * (3.0f * q - 2.0f) : -(1.0f - q) * (1.0f - q);
        return l * f * invH / r;
    };
    std::vector<float> rs = {0.0f, 1e-13f, 0.5f * h, std::nextafter(0.5f * h, h), h, std::nextafter(h, 0.0f), 1.5f * h};
    for (int i = 0; i <= 4000; ++i) rs.push_back(1.2f * h * float(i) / 4000.0f);
    int mismatches = 0;
    for (const float r : rs) {
        const float w = k.W(r * r), g = k.gradFactor(r);
        if (!(std::isfinite(w) && std::isfinite(g)) || w != W(r * r) || g != G(r)) ++mismatches;
    }
    CHECK(mismatches == 0);
    CHECK(k.gradFactor(0.0f) == 0.0f);
    CHECK(k.W(h * h) == 0.0f);
}

TEST_CASE("kernel names") {
    CHECK(kernelFromName("cubic") == KernelKind::CubicSpline);
    CHECK_THROWS_WITH_AS(kernelFromName("gauss"), doctest::Contains("mueller, cubic"), std::invalid_argument);
}
