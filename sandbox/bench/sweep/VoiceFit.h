#pragma once
// Frequency, glide and decay of a ringing tone measured from its samples (the
// validation case "voices", VoiceValidation.cpp): in windows of 4 periods, the
// frequency by lag-k linear prediction (Prony's method on
// x[n+k] = 2 r^k cos(k w) x[n] - r^2k x[n-k], exact for a sampled damped sinusoid;
// k about a quarter period keeps it well conditioned at low pitch) and the
// amplitude at the window's centre by least squares; then least-squares lines
// f(t) = f_start (1 + rise t) and ln A(t) = c - decay t over the windows.
#include <cstddef>
#include <vector>

namespace mn::bench {

struct VoiceFit {
    double fStart = 0;   // f(t) extrapolated to sample 0 [Hz] (NaN: fewer than 3 windows)
    double rise = 0;     // (df/dt) / f_start [1/s]
    double decay = 0;    // -d ln A / dt [1/s]
    int windows = 0;     // windows fitted
    double until = 0;    // centre of the last window [s]
};

// x: one channel at sampleRate [Hz], time 0 at x[0]; fGuess [Hz] sets the lag and the
// window length only. Windows from sample `begin`, hopping by a quarter window, until the
// amplitude falls below `floor` or the window's centre passes tMax [s].
VoiceFit measureVoice(const std::vector<double>& x, double sampleRate, double fGuess, std::size_t begin,
                      double floor, double tMax);

}  // namespace mn::bench
