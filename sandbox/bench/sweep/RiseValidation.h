#pragma once
// Validation case "rise" (bench_sweep --only validation --scenes rise): a resolved
// bubble rising through still water (scenes/validation/rising_bubble.json) against
// the terminal speed of a spherical-cap bubble of its equivalent diameter.
//   reference  U_inf = 0.711 sqrt(g d_e) (Davies & Taylor 1950; Clift, Grace & Weber
//              1978, eq. 8-10), for Eotvos numbers rho g d_e^2 / sigma above about 40,
//              where neither viscosity nor surface tension enters; in a tube of
//              diameter D, U / U_inf = 1.13 exp(-d_e / D) for 0.125 <= d_e / D <= 0.6
//              and 1 below (Collins 1967, J. Fluid Mech. 28, 97), D here the tank's
//              hydraulic diameter 4 A / P (its side for a square tank)
//   measured   the air's volume-weighted centroid after every step; the speed is the
//              least-squares slope of its height against time while the centroid is
//              between 2 d_e above its start (the wake has formed) and 1.5 d_e below
//              the liquid's surface (the surface does not yet slow it)
//   error      |U / U_ref - 1|, U_ref = U_inf x the wall factor
#include <cstddef>
#include <vector>

#include "CaseRunner.h"

namespace mn::bench {

// 0.711 sqrt(g d_e) [m/s] (Davies & Taylor 1950; Clift, Grace & Weber 1978 eq. 8-10).
double capBubbleSpeed(double equivalentDiameter, double gravity = 9.81);
// U / U_inf of a bubble of diameter d_e in a tube of diameter D (Collins 1967):
// 1 for d_e / D < 0.125, 1.13 exp(-d_e / D) up to 0.6; NaN above (slug flow, another regime).
double collinsWallFactor(double equivalentDiameter, double tubeDiameter);

struct RiseSample {
    double time = 0;       // [s]
    double height = 0;     // centroid above the floor [m]
    double speed = 0;      // volume-weighted mean vertical air velocity [m/s]
    double volume = 0;     // air volume [m^3]
    double aspect = 0;     // vertical / horizontal rms extent of the air (1: a sphere)
};

struct RiseMeasurement {
    CaseResult run;
    std::size_t airParticles = 0;       // at the start
    double equivalentDiameter = NAN;    // from the air's volume at the start [m]
    double tankDiameter = NAN;          // hydraulic diameter of the container [m]
    double surface = NAN;               // liquid surface above the floor at the start [m]
    double speedInfinite = NAN;         // U_inf [m/s]
    double wallFactor = NAN;            // Collins
    double speedReference = NAN;        // U_inf x wall factor [m/s]
    double speed = NAN;                 // measured terminal speed [m/s] (NaN: window not crossed)
    double windowLow = NAN, windowHigh = NAN;  // centroid heights of the fit [m]
    int windowSamples = 0;              // steps in the fit
    double volumeKept = NAN;            // air volume at the window's top / at the start
    double aspect = NAN;                // mean vertical / horizontal rms extent in the window
    std::vector<RiseSample> track;      // every step
    double ratio() const { return speed / speedReference; }
};

// Runs the case (spec.sceneFile names the scene; its air block is the bubble).
RiseMeasurement measureRise(const CaseSpec& spec);

}  // namespace mn::bench
