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
//     "curvature": "laplacian",    // or "divergence" (CSF): SurfaceTension_Thesis.h
//     "wallColour": 0,             // the walls' colour a_w: contact angle cos = 2 a_w - 1 (ColourField.h)
//     "buoyancy": 0.0,             // b of 3.21 (extra buoyancy on top of the pressure term)
//     "blocks": [ {"shape": "box", "min": [..], "max": [..]}, {"shape": "sphere", "center": [..], "radius": r},
//                 {"shape": "cylinder", "center": [..] (base), "radius": r, "height": H} ],
//     "entrainment": {"enabled": true, "every": 2, "minVolume": 0.5, "maxAirParticles": 2000},
//     "escape": {"enabled": true},
//     "handover": {"enabled": true, "after": 3},
//     "coupling": {"model": "projection" | "drag" | "thesis", "addedMass": 0.5,
//                  (drag, thesis:) "dragCoefficient": 2.667, "maxAcceleration": 200,
//                  "maxDisplacement": 0.25, "twoWay": true, "airPressure": true}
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

// Creation of air where the liquid closes over air (AirLifecycle.h, AirVoids.h): every
// `every` steps the empty space the liquid encloses is found; an enclosed void of at least
// minVolume particle volumes with no air particle in it becomes round(V / V0) air
// particles (at least one), which carry its measured volume V between them. Nothing is
// made above maxAirParticles.
struct EntrainmentConfig {
    bool enabled = true;
    int every = 2;                 // steps between void searches
    float minVolume = 0.5f;        // [particle volumes V0] smallest void made into air
    int maxAirParticles = 2000;    // no creation above this air count
};

// Removal of air whose void has opened to the sky (the bubble reached the free
// surface and broke): counted as escaped.
struct EscapeConfig {
    bool enabled = true;
};

// Hand-over of air the particles do not resolve: the air particles of a bubble whose air
// volume is below minVolume particle volumes (about two spacings across: 4.2 V0) for
// `after` void searches in a row are removed and handed to the bubbles module as sub-grid
// bubbles of their volume (table "air.handovers", AirLifecycle.h); an entrained void
// below it is handed over at once.
struct HandoverConfig {
    bool enabled = true;
    float minVolume = 4.2f;        // [particle volumes V0]
    int after = 3;
};

enum class CouplingModel {
    Projection,  // air in the DFSPH projection (number densities), moved with the inertia of
                 // its mass plus the added mass of the liquid it displaces (TWOPHASE.md)
    Drag,        // WCSPH: air velocity relaxes to the local mixture velocity (Ihmsen et al.
                 // 2011), with Froude-Krylov pressure force, added mass and quadratic drag
    Thesis,      // WCSPH: the thesis's explicit a = f / rho (3.11) for air, with an acceleration clamp only
};
struct CouplingConfig {
    CouplingModel model = CouplingModel::Projection;
    bool modelGiven = false;              // the scene named a model (else: projection with DFSPH, drag otherwise)
    float dragCoefficient = 8.0f / 3.0f;  // C_d of the quadratic drag (spherical-cap bubbles)
    float addedMass = 0.5f;               // C_m (sphere; Lamb 1932): the inertia of air carries C_m rho_liquid V
    float maxAcceleration = 200.0f;       // [m/s^2] clamp on an air particle's acceleration (drag, thesis)
    float maxDisplacement = 0.25f;        // time-step limit: air moves <= this * h per step (drag, thesis)
    bool twoWay = true;                   // drag reaction on the liquid
    bool airPressure = true;              // gas pressure between the air particles of a bubble (drag)
};

struct AirConfig {
    bool enabled = false;
    float restDensity = 1.204f;       // air at 20 C, 1 atm [kg/m^3]
    float viscosity = 1.81e-5f;       // [Pa s] (thesis 1.8e-4 P)
    float stiffness = 0.0f;           // 0 = matched to the liquid (pressure continuity)
    float particleMass = 0.0f;        // 0 = restDensity * spacing^3
    float surfaceTension = 0.0728f;   // water-air [N/m] (thesis table 5.2)
    float surfaceThreshold = 0.1f;    // |grad c| h below this: no surface force
    bool curvatureDivergence = false; // "curvature": "laplacian" (thesis 3.17) or "divergence" (CSF)
    float wallColour = 0.0f;          // colour of the walls in the colour field (ColourField.h): 0 as air
    float buoyancy = 0.0f;            // b (3.21)
    std::vector<AirBlock> blocks;
    EntrainmentConfig entrainment{};
    EscapeConfig escape{};
    HandoverConfig handover{};
    CouplingConfig coupling{};
};

// Reads the "air" key of the scene root (absent: disabled). Child readers are
// finish()ed here; bad values throw mn::ConfigError naming file and field.
AirConfig readAirConfig(ConfigReader& scene);

const char* couplingModelName(CouplingModel m);

}  // namespace mn::sph::twophase
