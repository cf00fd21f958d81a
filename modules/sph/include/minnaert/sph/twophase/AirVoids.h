#pragma once
// Where the liquid encloses air: a grid of cells one particle spacing wide over the
// container's interior (its own frame), each cell either liquid (a liquid particle
// within one spacing of its centre), air (an air particle within kAirReach spacings,
// whatever liquid is near), solid (outside the container) or empty. The empty and air
// cells are grouped into 6-connected components; a component that reaches the top layer
// of the grid is the open air (the sky over the pool, the air around a falling drop, a
// crater still open to the sky); every other component is a void the liquid has closed
// around: trapped air (AirLifecycle.h makes it into air particles, or keeps the air
// particles already in it).
//
// A void's volume is measured from the liquid's volume fraction, not counted in cells:
//   V = sum_c (1 - phi_c) s^3,   phi_c = sum_j V0 W(x_c - x_j)   (liquid j; Ott & Schnetter
// 2003's volume V0 = 1 / delta0 of a particle at rest), over the void's cells and the
// liquid cells within two cells of it (the interface), so two voids that fill the same cells but not
// the same space have different volumes (continuous bubble radii).
//
// Why cells of one spacing and a radius of one spacing: inside the liquid every point is
// within about 0.9 s of a particle (also after the lattice has settled into disorder), so
// the bulk never shows empty cells; a cavity shows once it is about two spacings across,
// the smallest bubble the particles resolve. Smaller air is sub-grid (AirLifecycle.h).
//
// Deterministic: the marking is a set union (the same on any thread count), the
// components are labelled in ascending order of their first cell. Rows more than two
// above the highest liquid particle are not searched: they are the open air.
#include <cstdint>
#include <span>
#include <vector>

#include "minnaert/engine/JobSystem.h"
#include "minnaert/engine/Math.h"
#include "minnaert/sph/Container.h"
#include "minnaert/sph/Kernels.h"
#include "minnaert/sph/NeighbourGrid.h"

namespace mn::sph::twophase {

class AirVoids {
public:
    static constexpr std::int32_t kNone = -1;
    // Cells within this many spacings of an air particle are the air's (0.87: the half
    // diagonal of a cell, so an air particle's own cell is always its).
    static constexpr float kAirReach = 0.87f;
    // Cells whose centre is within this many spacings of a wall count as covered (the
    // liquid's gap to the walls is no void).
    static constexpr float kWallGap = 0.75f;

    // Marks the cells for the particles' current positions (world frame; `phase` 0 are
    // liquid, air particles mark nothing), labels the empty components. `spacing` is the
    // particle spacing (the cell size).
    void build(JobSystem& jobs, const Container& container, std::span<const Vec3f> positions,
               std::span<const std::uint8_t> phase, float spacing);

    // Component of the empty cell holding world point p, or kNone (liquid, solid, outside).
    std::int32_t componentAt(Vec3f p) const;
    std::size_t componentCount() const { return open_.size(); }
    bool open(std::int32_t c) const { return open_[std::size_t(c)] != 0; }
    std::size_t cellCount(std::int32_t c) const { return compCells_[std::size_t(c) + 1] - compCells_[std::size_t(c)]; }
    // World-frame centres of component c's cells (ascending cell order).
    std::vector<Vec3f> cellCentres(std::int32_t c) const;

    // Volume [m^3] of closed component c from the liquid's volume fraction (file header),
    // the liquid velocity there (phi-weighted mean of the liquid around) [m/s], and its
    // cells' centres ordered from the emptiest (lowest phi) on. `grid` is the SPH grid of
    // the step's positions, `volume0` the rest volume V0 of a particle.
    struct Measure {
        float volume = 0;
        Vec3f velocity{};
        std::vector<Vec3f> emptiest;
    };
    Measure measure(std::int32_t c, const Kernels& kernels, const NeighbourGrid& grid, std::span<const Vec3f> positions,
                    std::span<const Vec3f> velocities, std::span<const std::uint8_t> phase, float volume0) const;

    // Per cell: 0 empty, 1 liquid, 2 solid, 3 air (for tests and debugging).
    std::span<const std::uint8_t> cells() const { return kind_; }
    std::uint32_t dims(int axis) const { return dims_[axis]; }

private:
    std::uint32_t index(int x, int y, int z) const { return std::uint32_t(x) + dims_[0] * (std::uint32_t(y) + dims_[1] * std::uint32_t(z)); }
    Vec3f centreLocal(std::uint32_t cell) const;

    const Container* container_ = nullptr;
    float cell_ = 0;
    Vec3f origin_{};               // container frame: the grid's lower corner [m]
    std::uint32_t dims_[3] = {0, 0, 0};
    std::vector<std::uint8_t> kind_;     // 0 empty, 1 liquid, 2 solid, 3 air
    std::vector<std::uint8_t> solid_;    // the container's solid cells (2), kept while its shape is
    std::vector<std::int32_t> label_;    // component of an empty cell, else kNone
    std::vector<std::uint8_t> open_;     // per component: reaches the top layer
    std::vector<std::uint32_t> compCells_, cellList_;  // component c's cells at cellList_[compCells_[c], compCells_[c+1])
    std::vector<std::uint32_t> queue_;
    int topRow_ = 0;                // rows above it: the open air, not searched
    std::int32_t skyAbove_ = kNone; // its component
};

}  // namespace mn::sph::twophase
