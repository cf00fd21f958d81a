#include "minnaert/bubbles/BubbleClusterer.h"

#include "UnionFind.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mn::bubbles {

namespace {
constexpr float kNoLiquid = -std::numeric_limits<float>::infinity();
constexpr std::uint32_t kNone = ~0u;

// 13 directions (half of the 26 of a 3x3x3 stencil) for the extreme-point diameter.
constexpr float kDirs[13][3] = {{1, 0, 0},  {0, 1, 0},  {0, 0, 1},  {1, 1, 0},  {1, -1, 0},
                                {1, 0, 1},  {1, 0, -1}, {0, 1, 1},  {0, 1, -1}, {1, 1, 1},
                                {1, 1, -1}, {1, -1, 1}, {-1, 1, 1}};
}  // namespace

BubbleClusterer::BubbleClusterer(const ClusterConfig& c) : config_(c) {
    auto bad = [](const char* f, const char* w) {
        throw std::invalid_argument(std::string("ClusterConfig.") + f + ": " + w);
    };
    if (!(c.cellSize > 0)) bad("cellSize", "must be > 0");
    if (!(c.airParticleVolume > 0)) bad("airParticleVolume", "must be > 0");
    if (!(c.minCoverage >= 0 && c.minCoverage <= 1)) bad("minCoverage", "must be in [0, 1]");
    if (!(c.minEnclosure >= 0 && c.minEnclosure <= 1)) bad("minEnclosure", "must be in [0, 1]");
    if (!(c.keepCoverage >= 0 && c.keepCoverage <= c.minCoverage)) bad("keepCoverage", "must be in [0, minCoverage]");
    if (!(c.keepEnclosure >= 0 && c.keepEnclosure <= c.minEnclosure))
        bad("keepEnclosure", "must be in [0, minEnclosure]");
    if (c.minParticles < 1) bad("minParticles", "must be >= 1");
    if (c.upAxis < 0 || c.upAxis > 2) bad("upAxis", "must be 0, 1 or 2");
    if (c.exactDiameterLimit < 2) bad("exactDiameterLimit", "must be >= 2");
}

const BubbleSet& BubbleClusterer::cluster(JobSystem& jobs, const ClusterInput& in) {
    const std::size_t n = in.positions.size();
    if (in.phases.size() != n) throw std::invalid_argument("BubbleClusterer: phases and positions differ in size");
    if (!in.velocities.empty() && in.velocities.size() != n)
        throw std::invalid_argument("BubbleClusterer: velocities and positions differ in size");
    if (config_.criterion == TrappedCriterion::Pressure && in.pressures.size() != n)
        throw std::invalid_argument("BubbleClusterer: the pressure criterion needs one pressure per particle");
    if (!in.wasTrapped.empty() && in.wasTrapped.size() != n)
        throw std::invalid_argument("BubbleClusterer: wasTrapped and positions differ in size");
    velocities_ = in.velocities;
    phases_ = in.phases;
    grid_.build(jobs, in.positions, config_.cellSize);
    classifyCells(jobs, in);
    uniteCells(jobs);
    measure(jobs, in);
    return set_;
}

void BubbleClusterer::classifyCells(JobSystem& jobs, const ClusterInput& in) {
    const auto occupied = grid_.occupiedCells();
    const std::size_t nOcc = occupied.size();
    occAir_.resize(nOcc);
    occLiquid_.resize(nOcc);
    occSolid_.resize(nOcc);
    occPressure_.resize(nOcc);
    occTop_.resize(nOcc);
    const int up = config_.upAxis;
    const bool usePressure = config_.criterion == TrappedCriterion::Pressure;
    jobs.parallelFor("bubbles.cluster.cells", nOcc, 512, [&](IndexRange r, unsigned) {
        for (std::size_t k = r.begin; k < r.end; ++k) {
            std::uint32_t air = 0, liquid = 0, solid = 0;
            float pmax = -std::numeric_limits<float>::infinity(), top = kNoLiquid;
            for (std::uint32_t i : grid_.cellPoints(occupied[k])) {
                const std::uint8_t ph = in.phases[i];
                if (ph == 1) {
                    ++air;
                    if (usePressure) pmax = std::max(pmax, in.pressures[i]);
                } else if (ph == 0) {
                    ++liquid;
                    top = std::max(top, in.positions[i][up]);
                } else {
                    ++solid;
                }
            }
            occAir_[k] = air;
            occLiquid_[k] = liquid;
            occSolid_[k] = solid;
            occPressure_[k] = pmax;
            occTop_[k] = top;
        }
    });
    const std::size_t cells = grid_.cellCount();
    kind_.assign(cells, kEmpty);
    airSlot_.assign(cells, kNone);
    liquidTop_.assign(cells, kNoLiquid);
    airCells_.clear();
    airCount_.clear();
    for (std::size_t k = 0; k < nOcc; ++k) {
        const std::uint32_t c = occupied[k];
        liquidTop_[c] = occTop_[k];
        const bool candidate = occAir_[k] > 0 && (!usePressure || occPressure_[k] >= config_.pressureThreshold);
        if (candidate) {
            kind_[c] = kAirCell;
            airSlot_[c] = std::uint32_t(airCells_.size());
            airCells_.push_back(c);
            airCount_.push_back(occAir_[k]);
        } else if (occLiquid_[k] + occSolid_[k] > 0 || occAir_[k] > 0) {
            kind_[c] = kClosed;  // liquid/solid (or, with the pressure rule, untrapped air) only
        }
    }
}

void BubbleClusterer::uniteCells(JobSystem& jobs) {
    const std::uint32_t comps =
        detail::labelCells(jobs, "bubbles.cluster.unite", grid_, airCells_, airSlot_, parent_, component_);
    compBubble_.assign(comps, kNone);
}

float BubbleClusterer::diameter(std::span<const std::uint32_t> idx, std::span<const Vec3f> pos, Vec3f* mid) const {
    const std::size_t n = idx.size();
    if (n == 0) return 0;
    std::uint32_t bi = idx[0], bj = idx[0];
    float best = 0;
    auto pairs = [&](auto&& list, std::size_t m) {
        for (std::size_t a = 0; a < m; ++a)
            for (std::size_t b = a + 1; b < m; ++b) {
                const float d2 = lengthSquared(pos[list[a]] - pos[list[b]]);
                if (d2 > best) {
                    best = d2;
                    bi = list[a];
                    bj = list[b];
                }
            }
    };
    if (n <= std::size_t(config_.exactDiameterLimit)) {
        pairs(idx, n);
    } else {
        // Extreme particles along 13 directions, then the exact farthest pair among them.
        std::uint32_t cand[26];
        float lo[13], hi[13];
        for (int d = 0; d < 13; ++d) {
            lo[d] = std::numeric_limits<float>::infinity();
            hi[d] = -lo[d];
        }
        for (std::uint32_t i : idx) {
            for (int d = 0; d < 13; ++d) {
                const float t = pos[i].x * kDirs[d][0] + pos[i].y * kDirs[d][1] + pos[i].z * kDirs[d][2];
                if (t < lo[d]) { lo[d] = t; cand[2 * d] = i; }
                if (t > hi[d]) { hi[d] = t; cand[2 * d + 1] = i; }
            }
        }
        pairs(cand, 26);
    }
    *mid = (pos[bi] + pos[bj]) * 0.5f;
    return std::sqrt(best);
}

void BubbleClusterer::measure(JobSystem& jobs, const ClusterInput& in) {
    const std::size_t na = airCells_.size();
    const std::size_t comps = compBubble_.size();
    const Cell3 dims = grid_.dims();
    const int up = config_.upAxis;
    const std::int64_t stride[3] = {1, dims.x, std::int64_t(dims.x) * dims.y};
    // Per component: particles, cells, boundary faces, closed faces, column tops, covered tops.
    struct CompStats {
        std::uint32_t particles = 0, cells = 0, faces = 0, closed = 0, tops = 0, covered = 0, held = 0;
    };
    std::vector<CompStats> cs(comps);
    for (std::size_t s = 0; s < na; ++s) {
        CompStats& st = cs[component_[s]];
        const std::uint32_t c = airCells_[s];
        st.particles += airCount_[s];
        ++st.cells;
        if (!in.wasTrapped.empty())
            for (std::uint32_t i : grid_.cellPoints(c)) st.held += in.phases[i] == 1 && in.wasTrapped[i];
        for (int a = 0; a < 3; ++a)
            for (int sign = -1; sign <= 1; sign += 2) {
                const std::uint32_t nb = std::uint32_t(std::int64_t(c) + sign * stride[a]);
                if (kind_[nb] == kAirCell) continue;  // same component (face neighbours are connected)
                ++st.faces;
                const bool closed = kind_[nb] == kClosed;
                st.closed += closed;
                if (a == up && sign > 0) {
                    ++st.tops;
                    st.covered += closed && liquidTop_[nb] != kNoLiquid;
                }
            }
    }
    set_.bubbles.clear();
    for (std::size_t k = 0; k < comps; ++k) {
        const CompStats& st = cs[k];
        const float coverage = st.tops ? float(st.covered) / float(st.tops) : 0.0f;
        const float enclosure = st.faces ? float(st.closed) / float(st.faces) : 1.0f;
        bool trapped = st.particles >= std::uint32_t(config_.minParticles);
        if (config_.criterion == TrappedCriterion::Enclosed)
        {
            const bool held = st.held > 0;  // was a bubble last frame: the lower thresholds (hysteresis)
            trapped = trapped && coverage >= (held ? config_.keepCoverage : config_.minCoverage) &&
                      enclosure >= (held ? config_.keepEnclosure : config_.minEnclosure);
        }
        if (!trapped) continue;
        compBubble_[k] = std::uint32_t(set_.bubbles.size());
        Bubble b;
        b.particleCount = st.particles;
        b.cellCount = st.cells;
        b.coverage = coverage;
        b.enclosure = enclosure;
        set_.bubbles.push_back(b);
    }
    const std::size_t nb = set_.bubbles.size();
    // Particle lists (CSR) in air-cell order, and the per-particle bubble index.
    set_.begin.assign(nb + 1, 0);
    for (std::size_t b = 0; b < nb; ++b) set_.begin[b + 1] = set_.begin[b] + set_.bubbles[b].particleCount;
    set_.particles.resize(set_.begin[nb]);
    const std::size_t n = in.positions.size();
    set_.particleBubble.assign(n, kNoBubble);
    std::size_t air = 0;
    {
        std::vector<std::uint32_t> cursor(set_.begin.begin(), set_.begin.end() - 1);
        for (std::size_t s = 0; s < na; ++s) {
            const std::uint32_t b = compBubble_[component_[s]];
            for (std::uint32_t i : grid_.cellPoints(airCells_[s])) {
                if (in.phases[i] != 1) continue;
                ++air;
                if (b == kNoBubble) continue;
                set_.particleBubble[i] = b;
                set_.particles[cursor[b]++] = i;
            }
        }
    }
    // Air in cells that failed the pressure rule is air too.
    if (config_.criterion == TrappedCriterion::Pressure) {
        air = 0;
        for (std::size_t i = 0; i < n; ++i) air += in.phases[i] == 1;
    }
    set_.airParticles = air;
    set_.trappedParticles = set_.begin[nb];
    // Per-bubble measures, in parallel over bubbles (each bubble written by one chunk).
    const float volumeEach = config_.airParticleVolume;
    jobs.parallelFor("bubbles.cluster.measure", nb, 16, [&](IndexRange r, unsigned) {
        for (std::size_t b = r.begin; b < r.end; ++b) {
            Bubble& bub = set_.bubbles[b];
            const auto idx = set_.particlesOf(b);
            double c[3] = {0, 0, 0}, v[3] = {0, 0, 0};
            for (std::uint32_t i : idx) {
                for (int a = 0; a < 3; ++a) {
                    c[a] += in.positions[i][a];
                    if (!in.velocities.empty()) v[a] += in.velocities[i][a];
                }
            }
            const double inv = 1.0 / double(idx.size());
            bub.centre = Vec3f(float(c[0] * inv), float(c[1] * inv), float(c[2] * inv));
            bub.velocity = Vec3f(float(v[0] * inv), float(v[1] * inv), float(v[2] * inv));
            // Air volume: what the particles carry (the void they were made from, measured;
            // continuous), or the particle count times the air particle's volume.
            if (in.volumes.size() == in.positions.size()) {
                double vol = 0;
                for (std::uint32_t i : idx) vol += in.volumes[i] > 0 ? double(in.volumes[i]) : double(volumeEach);
                bub.volume = float(vol);
            } else {
                bub.volume = float(idx.size()) * volumeEach;
            }
            // Volume-equivalent sphere: R = (3 V / (4 pi))^(1/3).
            bub.radiusVolume = float(std::cbrt(3.0 * double(bub.volume) / (4.0 * std::numbers::pi)));
            // Thesis 4.2.2: diameter = largest distance between two air particles.
            bub.radiusFarthest = 0.5f * diameter(idx, in.positions, &bub.farthestMidpoint);
            bub.depth = depthBelowSurface(bub.centre);
        }
    });
}

float BubbleClusterer::surfaceHeightAbove(Vec3f p) const {
    const int up = config_.upAxis;
    if (grid_.cellCount() == 0) return p[up];
    Cell3 c = grid_.cellOf(p);
    float top = p[up];
    while (grid_.inside(c)) {
        const std::uint32_t cell = grid_.cellIndex(c);
        if (grid_.cellSizeOf(cell) == 0) break;  // first empty cell: above the surface
        top = std::max(top, liquidTop_[cell]);
        ++c[up];
    }
    return top;
}

float BubbleClusterer::depthBelowSurface(Vec3f p) const {
    return std::max(0.0f, surfaceHeightAbove(p) - p[config_.upAxis]);
}

bool BubbleClusterer::inLiquid(Vec3f p) const {
    if (grid_.cellCount() == 0) return false;
    const Cell3 c = grid_.cellOf(p);
    return grid_.inside(c) && liquidTop_[grid_.cellIndex(c)] != kNoLiquid;
}

Vec3f BubbleClusterer::liquidVelocityNear(Vec3f p, std::uint32_t* count) const {
    std::uint32_t n = 0;
    Vec3f sum{};
    if (grid_.cellCount() != 0 && !velocities_.empty()) {
        const Cell3 c = grid_.cellOf(p);
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const Cell3 q{c.x + dx, c.y + dy, c.z + dz};
                    if (!grid_.inside(q)) continue;
                    for (std::uint32_t i : grid_.cellPoints(grid_.cellIndex(q)))
                        if (phases_[i] == 0) {
                            sum += velocities_[i];
                            ++n;
                        }
                }
    }
    if (count) *count = n;
    return n ? sum / float(n) : Vec3f{};
}

}  // namespace mn::bubbles
