#pragma once
// Two-phase diagnostics of the last step (always on; one pass over the air).
#include <array>
#include <cstddef>
#include <cstdint>

namespace mn::sph::twophase {

struct TwoPhaseDiagnostics {
    std::uint64_t step = 0;
    std::size_t liquidCount = 0;
    std::size_t airCount = 0;
    std::size_t airTrapped = 0;      // air particles inside the liquid (colour >= trapColour, or in a bubble)
    std::size_t airFree = 0;         // air particles outside it (airCount - airTrapped)
    double liquidMass = 0;           // [kg]
    double airMass = 0;              // [kg]
    std::size_t airSeeded = 0;       // made by the scene's blocks at initialisation
    std::size_t airCreated = 0;      // made by entrainment so far
    std::size_t airEscaped = 0;      // removed at the surface so far
    std::size_t airHandedOver = 0;   // air particles handed to the bubbles module as sub-grid bubbles so far
    std::size_t entrainedSubgrid = 0;  // voids below the resolved size handed over at once so far
    std::size_t voids = 0;           // closed voids at the last search (bubbles the particles resolve)
    double airMassCreated = 0;       // [kg] so far (seeded excluded)
    double airMassEscaped = 0;       // [kg] so far
    std::size_t createdThisStep = 0;
    std::size_t escapedThisStep = 0;
    std::size_t handedOverThisStep = 0;
    float maxAirDisplacement = 0;    // largest air displacement of the last step / h
    float maxAirSpeed = 0;           // [m/s]
    float maxAirAcceleration = 0;    // [m/s^2] before the clamp
    std::size_t clampedAir = 0;      // air particles whose acceleration was clamped this step
    float meanAirRiseSpeed = 0;      // mean vertical (against gravity) speed of trapped air [m/s]
    float meanAirSlip = 0;           // mean |v_air - v_liquid around| of trapped air [m/s]
};

}  // namespace mn::sph::twophase
