#pragma once
// Clustering of air particles into bubbles (thesis 4.2.1, 4.2.2).
//
// Cells of a uniform grid (edge = SPH support radius h) holding air particles
// are grouped into connected components over their 6 face neighbours; each
// component that holds TRAPPED air is one bubble, and every air particle gets
// its cell's bubble.
//
// Trapped criterion (ClusterConfig::criterion):
//  - Enclosed (default): a component is a bubble when liquid lies directly above
//    it (coverage: fraction of its cell columns whose cell just above the
//    component holds liquid, >= minCoverage) and liquid (or solid) surrounds it
//    (enclosure: fraction of its boundary cell faces whose neighbour cell holds
//    liquid/solid, >= minEnclosure). Why: a bubble is air enclosed by liquid.
//    This works for bubbles of any size (the inner air particles of a big
//    bubble see no liquid at all, so per-particle tests fail there), needs no
//    pressure threshold that would depend on the solver's stiffness and on
//    depth, pops a bubble exactly when its top opens to the air (coverage), is
//    not fooled by container walls or floors (those only lower the enclosure a
//    little), and rejects air floating free above the surface or under a
//    falling drop (enclosure low).
//    Hysteresis: a component holding air that was in a bubble in the previous
//    frame (ClusterInput::wasTrapped) stays a bubble down to keepCoverage and
//    keepEnclosure, so that a bubble whose cover flickers around minCoverage
//    (one column's liquid coming and going) is not popped and created again
//    every frame; a real opening (coverage falling well below) still pops it.
//  - Pressure: the thesis's rule: cells holding an air particle whose pressure
//    is >= pressureThreshold; needs the pressure column.
//  - All: every air cell (tests, debugging).
//
// Radius: both the volume-equivalent sphere and the thesis's largest-distance
// rule (exact for up to exactDiameterLimit particles, otherwise the largest
// distance among the extreme particles along 13 directions, within about 3 %).
// Depth below the free surface: walk up from the centre's cell through
// non-empty cells; the surface is the highest liquid particle met.
//
// Determinism: grid and labels do not depend on thread count: the parallel
// union-find always links the larger root under the smaller (roots are the
// minimum air-cell index of their component), components are numbered in
// ascending cell order, particle lists are in cell order then index order.
//
// Thread safety: one BubbleClusterer per thread of use; cluster() runs
// parallel loops through the JobSystem itself.
#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

#include "minnaert/bubbles/Bubble.h"
#include "minnaert/bubbles/CellGrid.h"
#include "minnaert/engine/JobSystem.h"

namespace mn::bubbles {

enum class TrappedCriterion { Enclosed, Pressure, All };

struct ClusterConfig {
    float cellSize = 0.02f;           // grid cell edge [m] (the SPH support radius h)
    float airParticleVolume = 1e-6f;  // volume of one air particle [m^3] (spacing^3 or m/rho0)
    TrappedCriterion criterion = TrappedCriterion::Enclosed;
    float minCoverage = 0.9f;         // Enclosed: liquid above this fraction of its columns
    float minEnclosure = 0.5f;        // Enclosed: liquid/solid on this fraction of its faces
    float keepCoverage = 0.7f;        // Enclosed: a bubble of the last frame stays one down to this (<= minCoverage)
    float keepEnclosure = 0.4f;       // Enclosed: same for the enclosure (<= minEnclosure)
    float pressureThreshold = 0.0f;   // Pressure: [Pa]
    int minParticles = 1;             // smaller components are not bubbles
    int upAxis = 1;                   // 0 x, 1 y, 2 z (up is +axis, against gravity)
    int exactDiameterLimit = 512;     // exact O(n^2) farthest pair up to this many particles
};

// Phases: 0 liquid, 1 air, anything else a solid (boundary) particle.
struct ClusterInput {
    std::span<const Vec3f> positions;
    std::span<const std::uint8_t> phases;
    std::span<const Vec3f> velocities;  // optional (empty: zero velocity)
    std::span<const float> pressures;   // required for TrappedCriterion::Pressure
    std::span<const std::uint8_t> wasTrapped{};  // optional: 1 = in a bubble last frame (hysteresis)
    std::span<const float> volumes{};   // optional: air volume each particle carries [m^3] (0: airParticleVolume)
};

struct BubbleSet {
    std::vector<Bubble> bubbles;
    std::vector<std::uint32_t> particleBubble;  // per input particle: bubble index or kNoBubble
    std::vector<std::uint32_t> begin;           // bubble b's particles: particles[begin[b], begin[b+1])
    std::vector<std::uint32_t> particles;       // input indices, cell order then ascending
    std::size_t airParticles = 0;               // all air particles
    std::size_t trappedParticles = 0;           // air particles in a bubble
    std::span<const std::uint32_t> particlesOf(std::size_t b) const {
        return {particles.data() + begin[b], particles.data() + begin[b + 1]};
    }
};

class BubbleClusterer {
public:
    // Throws std::invalid_argument for a bad config (names the field).
    explicit BubbleClusterer(const ClusterConfig& config = {});
    const ClusterConfig& config() const { return config_; }

    // Builds the grid on input.positions and finds the bubbles. Throws
    // std::invalid_argument for mismatched spans.
    const BubbleSet& cluster(JobSystem& jobs, const ClusterInput& input);
    const BubbleSet& result() const { return set_; }
    const CellGrid& grid() const { return grid_; }

    // After cluster(): height of the free surface above point p (walk up from
    // p's cell through non-empty cells; highest liquid particle met), and the
    // depth of p below it (>= 0). Cells outside the grid: depth 0.
    float surfaceHeightAbove(Vec3f p) const;
    float depthBelowSurface(Vec3f p) const;
    // Does the cell of p hold liquid? (false outside the grid)
    bool inLiquid(Vec3f p) const;
    // Per grid cell, after cluster(): holds liquid; highest liquid particle along up [m].
    bool cellHasLiquid(std::uint32_t cell) const { return liquidTop_[cell] > -1e30f; }
    float cellLiquidTop(std::uint32_t cell) const { return liquidTop_[cell]; }
    // The phases and velocities of the last input (valid while the caller's arrays are).
    std::span<const std::uint8_t> phases() const { return phases_; }
    std::span<const Vec3f> velocities() const { return velocities_; }
    // Mean liquid velocity in the 3x3x3 cells around p, and how many liquid
    // particles it averaged (0: none, velocity zero).
    Vec3f liquidVelocityNear(Vec3f p, std::uint32_t* count = nullptr) const;

private:
    enum Kind : std::uint8_t { kEmpty = 0, kClosed = 1, kAirCell = 2 };
    void classifyCells(JobSystem& jobs, const ClusterInput& in);
    void uniteCells(JobSystem& jobs);
    void measure(JobSystem& jobs, const ClusterInput& in);
    float diameter(std::span<const std::uint32_t> idx, std::span<const Vec3f> pos, Vec3f* mid) const;

    ClusterConfig config_;
    CellGrid grid_;
    BubbleSet set_;
    // Per cell (dense over the grid):
    std::vector<std::uint8_t> kind_;      // Kind
    std::vector<std::uint32_t> airSlot_;  // index into airCells_ or ~0u
    std::vector<float> liquidTop_;        // highest liquid particle along up [m] (-inf: none)
    // Per occupied cell / air cell:
    std::vector<std::uint32_t> occAir_, occLiquid_, occSolid_;
    std::vector<float> occPressure_, occTop_;
    std::vector<std::uint32_t> airCells_;     // air cells (cell index), ascending
    std::vector<std::uint32_t> airCount_;     // air particles per air cell
    std::vector<std::uint32_t> parent_;       // union-find over air cells
    std::vector<std::uint32_t> component_;    // air cell -> component
    std::vector<std::uint32_t> compBubble_;   // component -> bubble index or kNoBubble
    std::span<const Vec3f> velocities_;       // of the last input (for liquidVelocityNear)
    std::span<const std::uint8_t> phases_;
};

}  // namespace mn::bubbles
