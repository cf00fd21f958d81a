#pragma once
// Where air particles come from and where they go (no scene fills the container
// with air: air exists only where the liquid holds it). Every creation and removal is
// counted (diagnostics), so mass and count per phase are conserved up to those counts.
//
// Seeding: liquid particles inside an air block become air (the same lattice, so
// nothing overlaps); with `fill`, empty lattice points of the block inside the
// container get new air particles (a bubble placed in the pool at the start).
//
// Every entrainment.every steps the void grid (AirVoids.h) is built on the liquid:
//  - Entrainment: a void the liquid has closed around (a drop's crater closing, a
//    sheet folding over, a wave breaking) with no air particle in it and a volume V of
//    at least minVolume particle volumes becomes N = round(V / V0) air particles (at
//    least 1) in its emptiest cells, moving with the liquid there, each carrying V / N
//    of air (column "air.volume"): the bubble's volume is the void's, measured, not a
//    multiple of the particle volume. A resting pool encloses no void, so it makes no
//    air; the pool's noise cannot make any either.
//  - Escape: an air particle whose void has opened to the sky (its bubble reached the
//    free surface and broke) is removed.
//  - Hand-over: an air particle whose cell the liquid covers (its bubble no longer
//    resolved: below about two spacings across) for handover.after searches in a row is
//    removed and appended to the table "air.handovers" (position, velocity, volume, time),
//    from which the bubbles module continues it as a sub-grid bubble.
// Air particles in a closed void are trapped (column twophase.trapped = 1).
#include <cstdint>
#include <string>
#include <vector>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/sph/twophase/AirCoupling.h"
#include "minnaert/sph/twophase/AirConfig.h"
#include "minnaert/sph/twophase/AirVoids.h"
#include "minnaert/sph/twophase/TwoPhaseDiagnostics.h"

namespace mn::sph {
class Simulation;
}

namespace mn::sph::twophase {

// The hand-over table's name and columns.
inline constexpr const char* kHandoverTable = "air.handovers";
struct HandoverColumns {
    Column<Vec3f> position, velocity;  // [m], [m/s]
    Column<float> volume;              // air volume [m^3]
    Column<double> time;               // [s]
    Column<std::uint8_t> born;         // 1: a void entrained below the resolved size (a new bubble); 0: a
                                       // resolved bubble's air that the particles no longer resolve
};
HandoverColumns registerHandoverColumns(Table& table);

class AirLifecycle {
public:
    explicit AirLifecycle(const AirConfig& config) : config_(config) {}

    // After Simulation::initialize: the scene's air blocks. Returns the number of
    // air particles made.
    std::size_t seed(JobSystem& jobs, Simulation& sim, const TwoPhaseColumns& columns);

    // After the coupling of a step: trapped flags, escape (removal), entrainment
    // (creation). Structural: call between steps only.
    void update(JobSystem& jobs, Simulation& sim, const TwoPhaseColumns& columns, float dt,
                TwoPhaseDiagnostics& diagnostics);

private:
    const AirConfig& config_;
    AirVoids voids_;
    std::uint64_t calls_ = 0;
    std::vector<std::int32_t> component_;
    std::vector<std::uint8_t> hasAir_;
};

}  // namespace mn::sph::twophase
