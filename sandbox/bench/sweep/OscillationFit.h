#pragma once
// Least-squares fit of a damped oscillation
//   y(t) = C + exp(-gamma t) (a cos(omega t) + b sin(omega t))
// to samples (t_k, y_k): for each (omega, gamma) on a grid the model is linear in
// (C, a, b) (normal equations, 3 x 3); the grid is refined twice around its best point.
// omega is searched in [omegaGuess / 2, 2 omegaGuess], gamma in [0, gammaMax].
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace mn::bench {

struct OscillationFit {
    double omega = NAN;      // [rad/s]
    double gamma = NAN;      // amplitude decay rate [1/s]
    double amplitude = NAN;  // sqrt(a^2 + b^2) at t = 0
    double offset = NAN;     // C
    double rms = NAN;        // residual RMS
};

namespace detail {
// Residual sum of squares of the best (C, a, b) for one (omega, gamma); fills c.
inline double fitLinear(const std::vector<double>& t, const std::vector<double>& y, double w, double g,
                        std::array<double, 3>& c) {
    double A[3][3] = {}, r[3] = {};
    for (std::size_t k = 0; k < t.size(); ++k) {
        const double e = std::exp(-g * t[k]);
        const double f[3] = {1.0, e * std::cos(w * t[k]), e * std::sin(w * t[k])};
        for (int i = 0; i < 3; ++i) {
            r[i] += f[i] * y[k];
            for (int j = 0; j < 3; ++j) A[i][j] += f[i] * f[j];
        }
    }
    // Cramer's rule on the symmetric 3 x 3 system.
    auto det = [](const double M[3][3]) {
        return M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
               M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
    };
    const double D = det(A);
    if (!(std::abs(D) > 0)) return std::numeric_limits<double>::infinity();
    for (int col = 0; col < 3; ++col) {
        double M[3][3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) M[i][j] = j == col ? r[i] : A[i][j];
        c[col] = det(M) / D;
    }
    double ss = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
        const double e = std::exp(-g * t[k]);
        const double m = c[0] + e * (c[1] * std::cos(w * t[k]) + c[2] * std::sin(w * t[k]));
        ss += (y[k] - m) * (y[k] - m);
    }
    return ss;
}
}  // namespace detail

// Throws std::invalid_argument for fewer than 8 samples, sizes that differ or a guess <= 0.
inline OscillationFit fitDampedOscillation(const std::vector<double>& t, const std::vector<double>& y,
                                           double omegaGuess, double gammaMax) {
    if (t.size() != y.size() || t.size() < 8)
        throw std::invalid_argument("fitDampedOscillation: needs at least 8 samples of t and y, as many of each");
    if (!(omegaGuess > 0) || !(gammaMax > 0))
        throw std::invalid_argument("fitDampedOscillation: omegaGuess and gammaMax must be positive");
    double wLo = 0.5 * omegaGuess, wHi = 2.0 * omegaGuess, gLo = 0.0, gHi = gammaMax;
    double bestW = NAN, bestG = NAN, best = std::numeric_limits<double>::infinity();
    std::array<double, 3> c{}, bestC{};
    for (int level = 0; level < 3; ++level) {
        const int nw = 120, ng = 60;
        for (int i = 0; i <= nw; ++i)
            for (int j = 0; j <= ng; ++j) {
                const double w = wLo + (wHi - wLo) * i / nw, g = gLo + (gHi - gLo) * j / ng;
                const double ss = detail::fitLinear(t, y, w, g, c);
                if (ss < best) best = ss, bestW = w, bestG = g, bestC = c;
            }
        const double dw = 2 * (wHi - wLo) / nw, dg = 2 * (gHi - gLo) / ng;
        wLo = std::max(1e-9, bestW - dw), wHi = bestW + dw;
        gLo = std::max(0.0, bestG - dg), gHi = bestG + dg;
    }
    OscillationFit f;
    f.omega = bestW;
    f.gamma = bestG;
    f.offset = bestC[0];
    f.amplitude = std::hypot(bestC[1], bestC[2]);
    f.rms = std::sqrt(best / double(t.size()));
    return f;
}

}  // namespace mn::bench
