#pragma once
// The "air" section of a scene file (owned by the two-phase code; see
// docs/TWOPHASE.md for every key, unit and range). SI units; defaults are air
// and water at 20 C (thesis tables 5.2 and 5.3 converted to SI):
//
//   "air": {
//     "enabled": true,
//     "restDensity": 1.204,        // rho0_air [kg/m^3]
//     "viscosity": 1.81e-5,        // mu_air [Pa s]
//     "stiffness": 0,              // k_air of 3.20 [m^2/s^2]; 0 = matched: k_air rho0_air = k_liq rho0_liq
//     "particleMass": 0,           // [kg]; 0 = restDensity * spacing^3
//     "surfaceTension": 0.0728,    // sigma of 3.18 [N/m] (water-air)
//     "surfaceThreshold": 0.1,     // |n| h below which 3.18 is not applied (noise)
//     "buoyancy": 0.0,             // b of 3.21 (extra buoyancy on top of the pressure term)
//     "blocks": [ {"shape": "box", "min": [..], "max": [..]}, {"shape": "sphere", "center": [..], "radius": r},
//                 {"shape": "cylinder", "center": [..] (base), "radius": r, "height": H} ],
//     "entrainment": {"enabled": true, "minImpactSpeed": 0.6, "surfaceColour": 0.8,
//                     "volumeFraction": 0.064, "maxPerStep": 8, "cooldown": 0.05,
//                     "maxAirParticles": 4000},
//     "escape": {"enabled": true, "colour": 0.3},
//     "coupling": {"model": "drag", "dragCoefficient": 2.667, "addedMass": 0.5,
//                  "maxAcceleration": 200, "maxDisplacement": 0.25, "twoWay": true,
//                  "airPressure": true}
//   }
#include <cstdint>
#include <string>
#include <vector>

#include "minnaert/engine/Config.h"
#include "minnaert/engine/Math.h"

namespace mn::sph::twophase {

enum class AirShape { Box, Sphere, Cylinder };

// A region where air particles are seeded at initialisation: the liquid
// particles inside it become air (same lattice, so nothing overlaps), and lattice
// points of the region left empty are filled with new air particles when
// `fill` is set.
struct AirBlock {
    AirShape shape = AirShape::Box;
    Vec3f min{}, max{};   // box corners [m]
    Vec3f center{};       // sphere centre / cylinder base centre (axis y) [m]
    float radius = 0;     // [m]
    float height = 0;     // cylinder [m]
    bool fill = false;    // also create air where there is no liquid
    bool contains(Vec3f p) const;
};

// Creation of air where the liquid entrains it (AirLifecycle.h): a liquid
// particle at the free surface (colour, walls counted as liquid, below
// surfaceColour) that hits the liquid it meets at a relative normal speed V is
// an impactor of diameter d = (6 V_p / pi)^(1/3) (V_p its volume). It entrains
// air only when its Weber number reaches the lower edge of the entrainment band
// of Oguz & Prosperetti 1990 / Prosperetti & Oguz 1993,
//     We >= 41.3 Fr^0.179,  Fr = V^2 / (g d),  We = rho V^2 d / sigma  (d the DIAMETER),
// and V >= minImpactSpeed (a floor above the solver's surface noise). Each
// impactor (once per cooldown) adds volumeFraction * V_p to the entrained-air
// volume; an air particle is made whenever that volume reaches one air
// particle's volume.
struct EntrainmentConfig {
    bool enabled = false;
    float minImpactSpeed = 0.6f;   // [m/s] floor on the relative normal speed of the impact
    float surfaceColour = 0.8f;    // colour (0..1) below which a liquid particle is at the surface
    float volumeFraction = 0.064f; // entrained air volume / impactor volume ((0.2 mm / 0.5 mm)^3, see AirLifecycle.h)
    int maxPerStep = 8;            // new air particles per step at most
    float cooldown = 0.05f;        // [s] one liquid particle counts as an impactor at most once per cooldown
    int maxAirParticles = 4000;    // no creation above this air count
};

// Removal of air that has been trapped (submerged) and reaches the free surface:
// its colour field falls below `colour` (it has left the liquid). Counted.
struct EscapeConfig {
    bool enabled = true;
    float colour = 0.3f;           // colour (0..1) below which trapped air has escaped
};

enum class CouplingModel {
    Drag,    // air velocity relaxes to the local mixture velocity (Ihmsen et al. 2011),
             // with Froude-Krylov pressure force, added mass and quadratic drag
    Thesis,  // the thesis's explicit a = f / rho (3.11) for air, with an acceleration clamp only
};

struct CouplingConfig {
    CouplingModel model = CouplingModel::Drag;
    float dragCoefficient = 8.0f / 3.0f;  // C_d of the quadratic drag (spherical-cap bubbles)
    float addedMass = 0.5f;               // C_m (sphere)
    float maxAcceleration = 200.0f;       // [m/s^2] clamp on an air particle's acceleration
    float maxDisplacement = 0.25f;        // time-step limit: air moves <= this * h per step
    bool twoWay = true;                   // drag reaction on the liquid
    bool airPressure = true;              // gas pressure between the air particles of a bubble
};

struct AirConfig {
    bool enabled = false;
    float restDensity = 1.204f;       // air at 20 C, 1 atm [kg/m^3]
    float viscosity = 1.81e-5f;       // [Pa s] (thesis 1.8e-4 P)
    float stiffness = 0.0f;           // 0 = matched to the liquid (pressure continuity)
    float particleMass = 0.0f;        // 0 = restDensity * spacing^3
    float surfaceTension = 0.0728f;   // water-air [N/m] (thesis table 5.2)
    float surfaceThreshold = 0.1f;    // |grad c| h below this: no surface force
    float buoyancy = 0.0f;            // b (3.21)
    std::vector<AirBlock> blocks;
    EntrainmentConfig entrainment{};
    EscapeConfig escape{};
    CouplingConfig coupling{};
};

// Reads the "air" key of the scene root (absent: disabled). Child readers are
// finish()ed here; bad values throw mn::ConfigError naming file and field.
AirConfig readAirConfig(ConfigReader& scene);

const char* couplingModelName(CouplingModel m);

}  // namespace mn::sph::twophase
