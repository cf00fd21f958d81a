#pragma once
// Particle layout of the SPH module: one mn::Table named "particles" with dense
// columns (structure of arrays), and a small phase table indexed by the
// per-particle phase column.
//
// Columns (name -> type, unit):
//   "position"      Vec3f  [m]        world position
//   "velocity"      Vec3f  [m/s]
//   "acceleration"  Vec3f  [m/s^2]    non-pressure acceleration of the current step
//                                     (forces add into it; WCSPH adds pressure too)
//   "density"       float  [kg/m^3]   SPH density (thesis 3.3, or number density)
//   "pressure"      float  [Pa]
//   "phase"         uint8  0 liquid, 1 air (index into PhaseTable)
//   "sph.kappa"     float  [Pa m^6]   DFSPH density-solve multiplier p/delta^2 (warm start)
//   "sph.kappaV"    float  [Pa m^6]   DFSPH divergence-solve multiplier (warm start)
// Other modules may add their own columns to the same table; every column is
// permuted together when the SPH module reorders particles by grid cell, so
// row indices change then (use Table entities for identity across steps).
//
// Per-particle mass, viscosity, rest density and stiffness come from the phase
// table: m_i = phases[phase[i]].particleMass (thesis 3.12, 3.13, 3.19, 3.20).
#include <array>
#include <cstddef>
#include <cstdint>

#include "minnaert/engine/Math.h"
#include "minnaert/engine/Storage.h"

namespace mn::sph {

inline constexpr const char* kParticleTable = "particles";

// Phase index stored in the "phase" column.
enum : std::uint8_t { kLiquid = 0, kAir = 1 };
inline constexpr std::size_t kPhaseCount = 2;

struct PhaseParams {
    float restDensity = 1000.0f;  // rho0 [kg/m^3]
    float particleMass = 0.0f;    // m [kg]; 0 = derived as restDensity * spacing^3
    float viscosity = 1.0e-3f;    // dynamic viscosity mu [Pa s] (thesis 3.13)
    float stiffness = 0.0f;       // k of p = k (rho - rho0) [Pa m^3/kg = m^2/s^2] (3.10, 3.19, 3.20);
                                  // 0 = derived from the speed of sound (WCSPH only)
    float colour = 1.0f;          // colour-field value a (3.14): 1 liquid, 0 air
    float inertia = 0.0f;         // [kg] inertia of a particle in the DFSPH projection and the
                                  // forces (m a = f); 0 = particleMass (air: + added mass, TWOPHASE.md)
};

// Which pairs of phases interact in density, pressure and viscosity
// (thesis 3.2.2, table 3.1): liquid-liquid yes, liquid-air yes, air-air NO.
// The neighbour lists only hold interacting pairs, so every loop over them
// follows the table.
struct PhaseTable {
    std::array<PhaseParams, kPhaseCount> phase{};
    std::array<std::array<bool, kPhaseCount>, kPhaseCount> interacts{{{true, true}, {true, false}}};

    PhaseTable() {
        phase[kAir].restDensity = 1.204f;    // air at 20 C
        phase[kAir].viscosity = 1.8e-5f;
        phase[kAir].colour = 0.0f;
    }
    const PhaseParams& operator[](std::uint8_t p) const { return phase[p]; }
    PhaseParams& operator[](std::uint8_t p) { return phase[p]; }
};

// m / inertia of a phase: the share of a force's m a that a particle of this phase turns
// into acceleration (1 unless the phase carries an added mass; forces of physical origin
// multiply by it: gravity, viscosity, surface tension, buoyancy).
inline float inertiaScale(const PhaseParams& p) {
    return p.inertia > 0 && p.particleMass > 0 ? p.particleMass / p.inertia : 1.0f;
}

// Typed handles to the particle columns (resolved once).
struct ParticleColumns {
    Column<Vec3f> position, velocity, acceleration;
    Column<float> density, pressure, kappa, kappaV;
    Column<std::uint8_t> phase;
};

// Registers (or finds) the SPH columns on `table`.
ParticleColumns registerParticleColumns(Table& table);

// Raw pointers for hot loops; valid until the table's next structural change.
struct ParticleView {
    std::size_t count = 0;
    Vec3f* position = nullptr;
    Vec3f* velocity = nullptr;
    Vec3f* acceleration = nullptr;
    float* density = nullptr;
    float* pressure = nullptr;
    std::uint8_t* phase = nullptr;
};
ParticleView viewOf(const ParticleColumns& c);

// True if every particle has the same phase (then *phase is it; true for none):
// hot loops then take per-pair masses and viscosities out of the phase table once.
bool singlePhase(const ParticleView& v, std::uint8_t* phase);

}  // namespace mn::sph
