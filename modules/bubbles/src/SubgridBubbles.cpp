#include "minnaert/bubbles/SubgridBubbles.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "UnionFind.h"

namespace mn::bubbles {

namespace {
constexpr std::uint32_t kSubgridIdBit = 0x80000000u;

const SubgridConfig& checked(const SubgridConfig& c) {
    auto bad = [](const char* f, const char* w) {
        throw std::invalid_argument(std::string("SubgridConfig.") + f + ": " + w);
    };
    if (!(c.liquidParticleVolume > 0)) bad("liquidParticleVolume", "must be > 0");
    if (c.maxDropParticles < 1) bad("maxDropParticles", "must be >= 1");
    if (!(c.regularRadius > 0)) bad("regularRadius", "must be > 0");
    if (!(c.regularSpread >= 0)) bad("regularSpread", "must be >= 0");
    if (!(c.irregularMeanCount >= 0)) bad("irregularMeanCount", "must be >= 0");
    if (!(c.splashSpeed >= 0)) bad("splashSpeed", "must be >= 0");
    if (!(c.splashRate >= 0)) bad("splashRate", "must be >= 0");
    if (!(c.minRadius > 0 && c.minRadius < c.hinzeRadius && c.hinzeRadius < c.maxRadius))
        bad("minRadius/hinzeRadius/maxRadius", "need 0 < minRadius < hinzeRadius < maxRadius");
    if (c.maxBubbles < 0) bad("maxBubbles", "must be >= 0");
    if (!(c.maxLifetime > 0)) bad("maxLifetime", "must be > 0");
    if (c.upAxis < 0 || c.upAxis > 2) bad("upAxis", "must be 0, 1 or 2");
    return c;
}
}  // namespace

SubgridBubbles::SubgridBubbles(const SubgridConfig& config)
    : config_(checked(config)),
      spectrum_(config.minRadius, config.hinzeRadius, config.maxRadius, config.smallSlope, config.largeSlope),
      regular_(config.regularRadius, config.regularSpread),
      rng_(config.seed) {}

void SubgridBubbles::reset() {
    rng_.seed(config_.seed);
    nextId_ = 1;
    dropped_ = 0;
    id_.clear();
    position_.clear();
    radius_.clear();
    age_.clear();
    depth_.clear();
    drops_.clear();
    prevDrops_.clear();
    marks_.clear();
    stamp_ = 0;
    impacts_.clear();
}

void SubgridBubbles::spawnOne(double time, Vec3f p, float radius, float depth, std::vector<BubbleEvent>& events) {
    if (id_.size() >= std::size_t(config_.maxBubbles)) {
        ++dropped_;
        return;
    }
    const std::uint32_t id = kSubgridIdBit | (nextId_++ & ~kSubgridIdBit);
    id_.push_back(id);
    position_.push_back(p);
    radius_.push_back(radius);
    age_.push_back(0.0f);
    depth_.push_back(depth);
    BubbleEvent e;
    e.time = time;
    e.kind = BubbleEventKind::Created;
    e.flags = kSubgrid;
    e.bubbleId = id;
    e.radius = radius;
    e.depth = depth;
    e.position = p;
    events.push_back(e);
}

void SubgridBubbles::adopt(double time, Vec3f point, float radius, bool born, std::vector<BubbleEvent>& events,
                           float depth) {
    if (born) {
        spawnOne(time, point, radius, depth, events);
        return;
    }
    std::vector<BubbleEvent> none;
    spawnOne(time, point, radius, depth, none);
}

void SubgridBubbles::spawnForImpact(double time, Vec3f point, double speed, double dropDiameter,
                                    std::vector<BubbleEvent>& events, float depth) {
    const acoustics::Medium& m = config_.medium;
    Impact imp;
    imp.time = time;
    imp.position = point;
    imp.speed = speed;
    imp.diameter = dropDiameter;
    imp.numbers = impactNumbers(speed, dropDiameter, m.gravity, m.liquidDensity, m.surfaceTension);
    imp.regime = classifyImpact(imp.numbers);  // Prosperetti & Oguz 1993
    const std::size_t before = events.size();
    if (imp.regime == ImpactRegime::Regular) {
        spawnOne(time, point, float(regular_(rng_)), depth, events);
    } else if (imp.regime == ImpactRegime::Irregular && config_.irregularMeanCount > 0) {
        const int n = std::poisson_distribution<int>(config_.irregularMeanCount)(rng_);
        spawnSplash(time, point, std::size_t(n), float(0.5 * dropDiameter), events, depth);
    }
    imp.spawned = std::uint32_t(events.size() - before);
    impacts_.push_back(imp);
}

void SubgridBubbles::spawnSplash(double time, Vec3f point, std::size_t count, float spread,
                                 std::vector<BubbleEvent>& events, float depth) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (std::size_t k = 0; k < count; ++k) {
        const float r = float(spectrum_(rng_));  // Deane & Stokes 2002 spectrum
        Vec3f p = point;
        for (int a = 0; a < 3; ++a)
            if (a != config_.upAxis) p[a] += spread * u(rng_);
        spawnOne(time, p, r, depth, events);
    }
}

bool SubgridBubbles::wasInDrop(Entity e) const {
    if (!config_.drops || stamp_ < 2 || e.index >= marks_.size()) return false;
    const Mark& m = marks_[e.index];
    return m.stamp == stamp_ - 1 && m.generation == e.generation;
}

void SubgridBubbles::detectDrops(JobSystem& jobs, double time, double dt, const BubbleClusterer& c,
                                 std::span<const Vec3f> positions, std::span<const Entity> ids,
                                 std::vector<BubbleEvent>& events) {
    const CellGrid& grid = c.grid();
    const auto phases = c.phases();
    const auto velocities = c.velocities();
    const int up = config_.upAxis;
    // Liquid cells and their components.
    liquidCells_.clear();
    for (std::uint32_t cell : grid.occupiedCells())
        if (c.cellHasLiquid(cell)) liquidCells_.push_back(cell);
    slot_.assign(grid.cellCount(), ~0u);
    for (std::size_t k = 0; k < liquidCells_.size(); ++k) slot_[liquidCells_[k]] = std::uint32_t(k);
    const std::uint32_t comps =
        detail::labelCells(jobs, "bubbles.subgrid.liquid", grid, liquidCells_, slot_, parent_, component_);
    compCount_.assign(comps, 0);
    for (std::size_t k = 0; k < liquidCells_.size(); ++k)
        for (std::uint32_t i : grid.cellPoints(liquidCells_[k])) compCount_[component_[k]] += phases[i] == 0;
    const std::uint32_t maxDrop = std::uint32_t(config_.maxDropParticles);
    // Drops of this frame, numbered in component order (compCount_ becomes the drop index).
    std::vector<std::uint32_t> dropOf(comps, ~0u);
    drops_.clear();
    for (std::uint32_t k = 0; k < comps; ++k)
        if (compCount_[k] <= maxDrop) {
            dropOf[k] = std::uint32_t(drops_.size());
            drops_.push_back({});
        }
    std::vector<double> sums(drops_.size() * 6, 0.0);
    const std::uint32_t prevStamp = stamp_;
    const std::uint32_t stamp = ++stamp_;
    // Impacts: previous drops whose particles are now mostly in the body.
    if (!prevDrops_.empty()) {
        std::vector<std::uint32_t> inBody(prevDrops_.size(), 0);
        std::vector<double> at(prevDrops_.size() * 3, 0.0);
        for (std::size_t i = 0; i < positions.size(); ++i) {
            if (phases[i] != 0) continue;
            const Entity e = ids[i];
            if (e.index >= marks_.size()) continue;
            const Mark& m = marks_[e.index];
            if (m.stamp != prevStamp || m.generation != e.generation) continue;
            const std::uint32_t comp = component_[slot_[grid.pointCells()[i]]];
            if (dropOf[comp] != ~0u) continue;  // still (in) a drop
            ++inBody[m.drop];
            for (int a = 0; a < 3; ++a) at[3 * m.drop + a] += positions[i][a];
        }
        for (std::size_t d = 0; d < prevDrops_.size(); ++d) {
            const Drop& drop = prevDrops_[d];
            if (2 * inBody[d] <= drop.count) continue;
            const double speed = -double(drop.velocity[up]);
            if (!(speed > 0)) continue;
            const double volume = double(drop.count) * config_.liquidParticleVolume;
            const double diameter = 2.0 * std::cbrt(3.0 * volume / (4.0 * std::numbers::pi));
            Vec3f p{float(at[3 * d] / inBody[d]), float(at[3 * d + 1] / inBody[d]), float(at[3 * d + 2] / inBody[d])};
            // The bubble pinches off at the crater bottom, about a drop diameter below the surface.
            const float surface = c.surfaceHeightAbove(p);
            const float depth = float(diameter);
            // Contact: when the drop's lowest particle (a frame ago, falling at `speed`)
            // reaches the body's top particle under it. The components join when the drop is
            // within a cell of the surface, so that can lie up to a frame ahead: the voice
            // is scheduled then (the audio side places future events exactly).
            // Particles touch one spacing apart; the drop falls freely: gap = V t + g t^2 / 2.
            const double spacing = std::cbrt(double(config_.liquidParticleVolume)), g = config_.medium.gravity;
            const double gap = std::max(0.0, double(drop.bottom) - double(drop.bodyTop) - spacing);
            const double fall = g > 0 ? (std::sqrt(speed * speed + 2.0 * g * gap) - speed) / g : gap / speed;
            const double contact = time - dt + std::clamp(fall, 0.0, 2.0 * dt);
            p[up] = surface - depth;
            spawnForImpact(contact, p, speed, diameter, events, depth);
        }
    }
    // This frame's drops: stats and marks.
    for (std::size_t k = 0; k < liquidCells_.size(); ++k) {
        const std::uint32_t d = dropOf[component_[k]];
        if (d == ~0u) continue;
        for (std::uint32_t i : grid.cellPoints(liquidCells_[k])) {
            if (phases[i] != 0) continue;
            ++drops_[d].count;
            drops_[d].bottom = std::min(drops_[d].bottom, positions[i][up]);
            for (int a = 0; a < 3; ++a) {
                sums[6 * d + a] += positions[i][a];
                if (!velocities.empty()) sums[6 * d + 3 + a] += velocities[i][a];
            }
            const Entity e = ids[i];
            if (e.index >= marks_.size()) marks_.resize(std::size_t(e.index) + 1 + marks_.size() / 2);
            marks_[e.index] = {e.generation, d, stamp};
        }
    }
    for (std::size_t d = 0; d < drops_.size(); ++d) {
        Drop& drop = drops_[d];
        const double inv = drop.count ? 1.0 / drop.count : 0.0;
        for (int a = 0; a < 3; ++a) {
            drop.centre[a] = float(sums[6 * d + a] * inv);
            drop.velocity[a] = float(sums[6 * d + 3 + a] * inv);
        }
        // The body's surface under the drop: down its centre's column from its lowest
        // particle to the first liquid cell that is not a drop.
        Vec3f q = drop.centre;
        q[up] = drop.bottom;
        Cell3 cc = grid.cellOf(q);
        drop.bodyTop = -3.4e38f;
        for (; grid.inside(cc); --cc[up]) {
            const std::uint32_t cell = grid.cellIndex(cc);
            if (slot_[cell] == ~0u || dropOf[component_[slot_[cell]]] != ~0u) continue;
            drop.bodyTop = c.cellLiquidTop(cell);
            break;
        }
    }
    prevDrops_.swap(drops_);
}

void SubgridBubbles::detectSplashes(double time, double dt, const BubbleClusterer& c,
                                    std::span<const Vec3f> positions, std::span<const Entity> ids,
                                    std::vector<BubbleEvent>& events) {
    (void)positions;
    const CellGrid& grid = c.grid();
    const auto phases = c.phases();
    const auto velocities = c.velocities();
    if (velocities.empty()) return;
    const int up = config_.upAxis;
    const Cell3 dims = grid.dims();
    const std::int64_t strideUp = up == 0 ? 1 : (up == 1 ? dims.x : std::int64_t(dims.x) * dims.y);
    const float h = grid.cellSize();
    const std::uint32_t maxDrop = std::uint32_t(config_.maxDropParticles);
    auto downSpeed = [&](std::uint32_t cell, bool skipDrops, std::uint32_t* n) {
        double s = 0;
        std::uint32_t k = 0;
        for (std::uint32_t i : grid.cellPoints(cell)) {
            if (phases[i] != 0 || (skipDrops && wasInDrop(ids[i]))) continue;
            s -= velocities[i][up];
            ++k;
        }
        *n = k;
        return k ? s / k : 0.0;
    };
    for (std::size_t k = 0; k < liquidCells_.size(); ++k) {
        if (config_.drops && compCount_[component_[k]] <= maxDrop) continue;  // a drop, not the body
        const std::uint32_t cell = liquidCells_[k];
        const Cell3 cc = grid.cellCoord(cell);
        if (grid.cellSizeOf(std::uint32_t(std::int64_t(cell) + strideUp)) != 0) continue;  // not at the surface
        std::uint32_t nTop = 0, nBelow = 0;
        const double vTop = downSpeed(cell, true, &nTop);
        if (nTop == 0) continue;
        double vBelow = 0;
        if (cc[up] >= 3) {
            const std::uint32_t below = std::uint32_t(std::int64_t(cell) - 2 * strideUp);
            if (c.cellHasLiquid(below)) vBelow = downSpeed(below, false, &nBelow);
        }
        const double excess = (vTop - vBelow) - config_.splashSpeed;
        if (!(excess > 0)) continue;
        const double mean = config_.splashRate * double(h) * h * excess * dt;
        const int n = std::poisson_distribution<int>(mean)(rng_);
        if (n == 0) continue;
        Vec3f p = grid.origin();
        for (int a = 0; a < 3; ++a) p[a] += (float(cc[a]) + 0.5f) * h;
        p[up] = c.cellLiquidTop(cell) - 0.5f * h;
        // Entrainment is a Poisson process over the frame: given the count, its bubbles are
        // born at independent uniform times in (time - dt, time].
        for (int k = 0; k < n; ++k)
            spawnSplash(time - dt * std::uniform_real_distribution<double>(0.0, 1.0)(rng_), p, 1, 0.5f * h, events,
                        0.5f * h);
    }
}

void SubgridBubbles::advance(double time, double dt, const BubbleClusterer& c, std::vector<BubbleEvent>& events) {
    const acoustics::Medium& m = config_.medium;
    const int up = config_.upAxis;
    std::size_t w = 0;
    for (std::size_t i = 0; i < id_.size(); ++i) {
        Vec3f p = position_[i];
        std::uint32_t n = 0;
        Vec3f v = c.liquidVelocityNear(p, &n);  // ride the liquid
        v[up] += float(terminalRiseSpeed(radius_[i], m.gravity, m.liquidDensity, m.liquidViscosity));
        p += v * float(dt);
        const float age = age_[i] + float(dt);
        const float depth = c.depthBelowSurface(p);
        const bool atSurface = n == 0 || !c.inLiquid(p) || depth <= radius_[i];
        if (atSurface || age > config_.maxLifetime) {
            BubbleEvent e;
            // It reached the surface inside the frame: where its depth, linear in time from
            // the last frame's, met its radius.
            e.time = time;
            if (atSurface && depth_[i] > depth) {
                const double f = (double(depth_[i]) - radius_[i]) / (double(depth_[i]) - depth);
                e.time = time - dt + dt * std::clamp(f, 0.0, 1.0);
            }
            e.kind = BubbleEventKind::Popped;
            e.flags = std::uint8_t(kSubgrid | (atSurface ? kAtSurface : 0));
            e.bubbleId = id_[i];
            e.radius = radius_[i];
            e.depth = depth;
            e.position = p;
            events.push_back(e);
            continue;
        }
        id_[w] = id_[i];
        position_[w] = p;
        radius_[w] = radius_[i];
        age_[w] = age;
        depth_[w] = depth;
        ++w;
    }
    id_.resize(w);
    position_.resize(w);
    radius_.resize(w);
    age_.resize(w);
    depth_.resize(w);
}

void SubgridBubbles::update(JobSystem& jobs, double time, double dt, const BubbleClusterer& clusterer,
                            std::span<const Vec3f> positions, std::span<const Entity> ids,
                            std::vector<BubbleEvent>& events) {
    impacts_.clear();
    if (!config_.enabled) return;
    if (positions.size() != clusterer.phases().size() || ids.size() != positions.size())
        throw std::invalid_argument("SubgridBubbles::update: positions/ids do not match the clustered particles");
    advance(time, dt, clusterer, events);  // existing bubbles first: new ones start where they are born
    if (config_.drops || config_.splashes) {
        if (config_.drops) {
            detectDrops(jobs, time, dt, clusterer, positions, ids, events);
        } else {
            // components are still needed to tell the body from drops: label without drop tracking
            const CellGrid& grid = clusterer.grid();
            liquidCells_.clear();
            for (std::uint32_t cell : grid.occupiedCells())
                if (clusterer.cellHasLiquid(cell)) liquidCells_.push_back(cell);
            compCount_.clear();
        }
        if (config_.splashes) detectSplashes(time, dt, clusterer, positions, ids, events);
    }
}

}  // namespace mn::bubbles
