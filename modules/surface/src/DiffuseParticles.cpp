#include "minnaert/surface/DiffuseParticles.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mn::surface {

namespace {

constexpr float kTwoPi = 6.28318530718f;

std::uint64_t splitmix(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}
// Uniform in [0, 1) from (step, particle, draw): the same on any thread count.
float uniform(std::uint64_t step, std::uint64_t particle, std::uint64_t draw) {
    const std::uint64_t h = splitmix(splitmix(step * 0x100000001B3ull ^ particle) ^ (draw * 0x9E3779B97F4A7C15ull));
    return float(h >> 40) * (1.0f / 16777216.0f);
}

// Ihmsen 2012 eq. 1: potential I clamped to [min, max] and mapped to [0, 1].
float clampPotential(float I, float lo, float hi) {
    return (std::min(I, hi) - std::min(I, lo)) / (hi - lo);
}

}  // namespace

SprayConfig readSprayConfig(ConfigReader& surfaceSection) {
    ConfigReader s = surfaceSection.object("spray");
    SprayConfig c;
    c.enabled = s.boolean("enabled", c.enabled);
    c.maxParticles = s.integer("maxParticles", c.maxParticles, {.min = 0, .max = 10000000});
    c.radius = s.number("radius", c.radius, {.min = 1e-5, .max = 0.1});
    c.lifetime = s.number("lifetime", c.lifetime, {.min = 0.0, .max = 1e3, .exclusiveMin = true});
    c.drag = s.number("drag", c.drag, {.min = 0.0, .max = 1e3});
    c.trappedAirRate = s.number("trappedAirRate", c.trappedAirRate, {.min = 0.0, .max = 1e7});
    c.waveCrestRate = s.number("waveCrestRate", c.waveCrestRate, {.min = 0.0, .max = 1e7});
    c.speedMin = s.number("speedMin", c.speedMin, {.min = 0.0, .max = 1e3});
    c.speedMax = s.number("speedMax", c.speedMax, {.min = 0.0, .max = 1e3});
    if (!(c.speedMax > c.speedMin)) s.fail("speedMax", "must be greater than speedMin");
    s.finish();
    return c;
}

void DiffuseSettings::validate() const {
    auto bad = [](const char* field, const std::string& why) {
        throw std::invalid_argument(std::string("spray settings: ") + field + " " + why);
    };
    auto positive = [&](const char* f, float v) {
        if (!(v > 0) || !std::isfinite(v)) bad(f, "must be > 0");
    };
    auto ordered = [&](const char* f, float lo, float hi) {
        if (!(hi > lo) || !std::isfinite(hi) || !(lo >= 0)) bad(f, "must be above its minimum (and the minimum >= 0)");
    };
    positive("spacing", spacing);
    positive("lifetime", lifetime);
    positive("maxSubstep", maxSubstep);
    if (!(drag >= 0) || !std::isfinite(drag)) bad("drag", "must be >= 0");
    if (!(buoyancy >= 0) || !(bubbleDrag >= 0 && bubbleDrag <= 1)) bad("bubbleDrag", "must be in [0, 1] (buoyancy >= 0)");
    if (!(trappedAirRate >= 0) || !(waveCrestRate >= 0)) bad("trappedAirRate", "and waveCrestRate must be >= 0");
    ordered("trappedAirMax", trappedAirMin, trappedAirMax);
    ordered("waveCrestMax", waveCrestMin, waveCrestMax);
    ordered("speedMax", speedMin, speedMax);
    if (!(sprayBelow >= 0 && bubbleAbove >= sprayBelow)) bad("bubbleAbove", "must be >= sprayBelow >= 0");
    if (!std::isfinite(gravity.x) || !std::isfinite(gravity.y) || !std::isfinite(gravity.z)) bad("gravity", "must be finite");
}

DiffuseSettings makeDiffuseSettings(const SprayConfig& config, float spacing, Vec3f gravity) {
    DiffuseSettings s;
    s.spacing = spacing;
    s.gravity = gravity;
    s.maxParticles = std::size_t(std::max(0, config.maxParticles));
    s.lifetime = float(config.lifetime);
    s.drag = float(config.drag);
    s.trappedAirRate = float(config.trappedAirRate);
    s.waveCrestRate = float(config.waveCrestRate);
    s.speedMin = float(config.speedMin);
    s.speedMax = float(config.speedMax);
    s.validate();
    return s;
}

DiffuseParticles::DiffuseParticles(const DiffuseSettings& settings) : settings_(settings) { settings_.validate(); }

void DiffuseParticles::clear() {
    position_.clear();
    velocity_.clear();
    kind_.clear();
    life_.clear();
    lifetime0_.clear();
    stats_ = {};
}

bool DiffuseParticles::add(Vec3f position, Vec3f velocity, DiffuseKind kind, float lifetime) {
    if (position_.size() >= settings_.maxParticles) return false;
    if (!(lifetime > 0)) throw std::invalid_argument("DiffuseParticles::add: lifetime must be > 0");
    position_.push_back(position);
    velocity_.push_back(velocity);
    kind_.push_back(kind);
    life_.push_back(lifetime);
    lifetime0_.push_back(lifetime);
    return true;
}

void DiffuseParticles::step(JobSystem& jobs, const DiffuseInput& in, float dt) {
    const auto t0 = std::chrono::steady_clock::now();
    if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("DiffuseParticles::step: dt must be > 0");
    if (in.velocities.size() != in.positions.size() || (!in.liquid.empty() && in.liquid.size() != in.positions.size()))
        throw std::invalid_argument("DiffuseParticles::step: positions, velocities (and liquid) differ in size");
    const DiffuseSettings& S = settings_;
    const float h = 2.0f * S.spacing, h2 = h * h;
    ++stepIndex_;
    stats_.spawned = stats_.removed = 0;

    // --- grid of the liquid particles: dense cells over their bounds (edge >= h, widened
    // if the bounds would need more than kMaxCells), counting-sorted in input order ---
    liquidIndex_.clear();
    Vec3f lo{0, 0, 0}, hi{0, 0, 0};
    for (std::size_t i = 0; i < in.positions.size(); ++i) {
        if (!in.liquid.empty() && !in.liquid[i]) continue;
        const Vec3f x = in.positions[i];
        if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
            throw std::invalid_argument("DiffuseParticles::step: liquid particle " + std::to_string(i) +
                                        " has a non-finite position");
        if (liquidIndex_.empty()) lo = hi = x;
        lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
        hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
        liquidIndex_.push_back(std::uint32_t(i));
    }
    const std::size_t n = liquidIndex_.size();
    constexpr double kMaxCells = 1 << 22;
    float cell = h;
    auto dims = [&](float c, int axis) {
        const float e = axis == 0 ? hi.x - lo.x : axis == 1 ? hi.y - lo.y : hi.z - lo.z;
        return int(std::min(1e6f, std::floor(e / c))) + 1;
    };
    while (double(dims(cell, 0)) * dims(cell, 1) * dims(cell, 2) > kMaxCells) cell *= 2;
    const int gx = dims(cell, 0), gy = dims(cell, 1), gz = dims(cell, 2);
    const float invCell = 1.0f / cell;
    const std::size_t cellCount = std::size_t(gx) * gy * gz;
    auto cellCoord = [&](Vec3f x, int& cx, int& cy, int& cz) {
        cx = int(std::floor((x.x - lo.x) * invCell));
        cy = int(std::floor((x.y - lo.y) * invCell));
        cz = int(std::floor((x.z - lo.z) * invCell));
    };
    auto cellIndex = [&](int cx, int cy, int cz) { return (std::size_t(cz) * gy + std::size_t(cy)) * gx + std::size_t(cx); };
    cellBegin_.assign(cellCount + 1, 0);
    slotCell_.resize(n);  // first: each liquid particle's cell, in input order
    for (std::size_t k = 0; k < n; ++k) {
        int cx, cy, cz;
        cellCoord(in.positions[liquidIndex_[k]], cx, cy, cz);
        cx = std::clamp(cx, 0, gx - 1), cy = std::clamp(cy, 0, gy - 1), cz = std::clamp(cz, 0, gz - 1);
        slotCell_[k] = std::uint32_t(cellIndex(cx, cy, cz));
        ++cellBegin_[slotCell_[k] + 1];
    }
    for (std::size_t c = 0; c < cellCount; ++c) cellBegin_[c + 1] += cellBegin_[c];
    sortedX_.resize(n);
    sortedV_.resize(n);
    sorted_.resize(n);
    {
        std::vector<std::uint32_t>& fill = cellFill_;
        fill.assign(cellBegin_.begin(), cellBegin_.end() - 1);
        for (std::size_t k = 0; k < n; ++k) {
            const std::uint32_t slot = fill[slotCell_[k]]++;
            sorted_[slot] = std::uint32_t(k);
        }
        std::vector<std::uint32_t> cellOfSlot(n);
        for (std::size_t slot = 0; slot < n; ++slot) {
            const std::uint32_t k = sorted_[slot];
            sortedX_[slot] = in.positions[liquidIndex_[k]];
            sortedV_[slot] = in.velocities[liquidIndex_[k]];
            cellOfSlot[slot] = slotCell_[k];
        }
        slotCell_.swap(cellOfSlot);  // now: each slot's cell
    }
    // f(slot, x - x_slot, distance) for every liquid particle within h of x, in a fixed order.
    auto forNeighbours = [&](Vec3f x, auto&& f) {
        int cx, cy, cz;
        cellCoord(x, cx, cy, cz);
        const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, gx - 1);
        const int y0 = std::max(cy - 1, 0), y1 = std::min(cy + 1, gy - 1);
        const int z0 = std::max(cz - 1, 0), z1 = std::min(cz + 1, gz - 1);
        for (int z = z0; z <= z1; ++z)
            for (int y = y0; y <= y1; ++y) {
                // The row's cells x0..x1 hold consecutive slots.
                const std::uint32_t b = cellBegin_[cellIndex(x0, y, z)], e = cellBegin_[cellIndex(x1, y, z) + 1];
                for (std::uint32_t s = b; s < e; ++s) {
                    const Vec3f d = x - sortedX_[s];
                    const float r2 = dot(d, d);
                    if (r2 < h2) f(s, d, std::sqrt(r2));
                }
            }
    };
    const std::size_t grain = 256;

    // --- 1. move the diffuse particles, class by neighbour count ---
    const std::size_t m = position_.size();
    keep_.assign(m, 1);
    const int substeps = std::max(1, int(std::ceil(dt / S.maxSubstep)));
    const float sdt = dt / float(substeps);
    const Vec3f g = S.gravity;
    const float dragDecay = std::exp(-S.drag * sdt);
    auto classify = [&](Vec3f x, Vec3f& vf) {
        int count = 0;
        float wsum = 0;
        Vec3f vsum{0, 0, 0};
        forNeighbours(x, [&](std::uint32_t s, Vec3f, float r) {
            const float w = 1.0f - r / h;  // Ihmsen eq. 3's radial weight
            ++count;
            wsum += w;
            vsum = vsum + sortedV_[s] * w;
        });
        vf = wsum > 0 ? vsum * (1.0f / wsum) : Vec3f{0, 0, 0};
        return count < S.sprayBelow ? DiffuseKind::Spray : count > S.bubbleAbove ? DiffuseKind::Bubble : DiffuseKind::Foam;
    };
    jobs.parallelFor("spray.advect", m, grain, [&](IndexRange r, unsigned) {
        for (std::size_t i = r.begin; i < r.end; ++i) {
            Vec3f x = position_[i], v = velocity_[i];
            DiffuseKind kind = kind_[i];
            float life = life_[i];
            for (int k = 0; k < substeps; ++k) {
                Vec3f vf;
                kind = classify(x, vf);
                if (kind == DiffuseKind::Spray) {
                    if (S.drag > 0) {
                        // dv/dt = g - drag v, exact: v -> g/drag + (v - g/drag) e^(-drag t).
                        const Vec3f vInf = g * (1.0f / S.drag);
                        x = x + vInf * sdt + (v - vInf) * ((1.0f - dragDecay) / S.drag);
                        v = vInf + (v - vInf) * dragDecay;
                    } else {
                        x = x + v * sdt + g * (0.5f * sdt * sdt);
                        v = v + g * sdt;
                    }
                } else if (kind == DiffuseKind::Foam) {
                    v = vf;  // Ihmsen eq. 9
                    x = x + v * sdt;
                    life -= sdt;  // only foam ages (sec. 4.3)
                } else {
                    v = v + g * (-S.buoyancy * sdt) + (vf - v) * S.bubbleDrag;  // eq. 10
                    x = x + v * sdt;
                }
            }
            position_[i] = x;
            velocity_[i] = v;
            kind_[i] = kind;
            life_[i] = life;
            const bool finite = std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z);
            keep_[i] = finite && life > 0 && (!in.inside || in.inside(x)) ? 1 : 0;
        }
    });
    std::size_t w = 0;
    for (std::size_t i = 0; i < m; ++i) {
        if (!keep_[i]) continue;
        position_[w] = position_[i];
        velocity_[w] = velocity_[i];
        kind_[w] = kind_[i];
        life_[w] = life_[i];
        lifetime0_[w] = lifetime0_[i];
        ++w;
    }
    stats_.removed = m - w;
    position_.resize(w);
    velocity_.resize(w);
    kind_.resize(w);
    life_.resize(w);
    lifetime0_.resize(w);

    // --- 2. spawn: potentials of the fast liquid particles (Ihmsen sec. 4.1) ---
    const float vMin2 = S.speedMin * S.speedMin;
    // Only particles faster than speedMin spawn (I_k = 0 below it): normals are needed in
    // the cells next to theirs only.
    nearFast_.assign(cellCount, 0);
    bool anyFast = false;
    for (std::size_t s = 0; s < n; ++s) {
        if (!(dot(sortedV_[s], sortedV_[s]) > vMin2)) continue;
        anyFast = true;
        const std::size_t c = slotCell_[s];
        const int cx = int(c % std::size_t(gx)), cy = int((c / std::size_t(gx)) % std::size_t(gy)),
                  cz = int(c / (std::size_t(gx) * gy));
        for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, gz - 1); ++z)
            for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, gy - 1); ++y)
                for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, gx - 1); ++x) nearFast_[cellIndex(x, y, z)] = 1;
    }
    if (anyFast && w < S.maxParticles && (S.trappedAirRate > 0 || S.waveCrestRate > 0)) {
        // Surface normals n_i = sum (x_i - x_j) W / |.|, kept where the neighbours are lopsided
        // (|sum (x_i - x_j) W| / sum |x_i - x_j| W > 0.25), else 0: the bulk has none.
        normal_.resize(n);
        jobs.parallelFor("spray.normals", n, grain, [&](IndexRange r, unsigned) {
            for (std::size_t s = r.begin; s < r.end; ++s) {
                if (!nearFast_[slotCell_[s]]) {
                    normal_[s] = {0, 0, 0};
                    continue;
                }
                Vec3f sum{0, 0, 0};
                float abs = 0;
                forNeighbours(sortedX_[s], [&](std::uint32_t, Vec3f d, float dist) {
                    const float wgt = 1.0f - dist / h;
                    sum = sum + d * wgt;
                    abs += dist * wgt;
                });
                const float len = length(sum);
                normal_[s] = abs > 0 && len > 0.25f * abs ? sum * (1.0f / len) : Vec3f{0, 0, 0};
            }
        });
        spawnCount_.resize(n);
        jobs.parallelFor("spray.potentials", n, grain, [&](IndexRange r, unsigned) {
            for (std::size_t s = r.begin; s < r.end; ++s) {
                const Vec3f xi = sortedX_[s], vi = sortedV_[s], ni = normal_[s];
                const float v2 = dot(vi, vi);
                if (v2 <= vMin2) {
                    spawnCount_[s] = 0;
                    continue;
                }
                // I_k: kinetic energy per unit mass v^2/2 (eq. 7), thresholds as speeds.
                const float Ik = clampPotential(0.5f * v2, 0.5f * vMin2, 0.5f * S.speedMax * S.speedMax);
                const float speed = std::sqrt(v2);
                const Vec3f vHat = vi * (1.0f / speed);
                float vdiff = 0, kappa = 0;
                const bool surface = dot(ni, ni) > 0;
                forNeighbours(xi, [&](std::uint32_t j, Vec3f d, float dist) {
                    if (j == s || dist <= 0) return;
                    const float wgt = 1.0f - dist / h;
                    const Vec3f dHat = d * (1.0f / dist);  // x_ij / |x_ij|
                    const Vec3f vij = vi - sortedV_[j];
                    const float vl = length(vij);
                    if (vl > 0) vdiff += vl * (1.0f - dot(vij * (1.0f / vl), dHat)) * wgt;  // eq. 2
                    const Vec3f nj = normal_[j];
                    if (surface && dot(nj, nj) > 0 && dot(dHat, ni) > 0)  // x_ji . n_i < 0: convex (eq. 5)
                        kappa += (1.0f - dot(ni, nj)) * wgt;              // eq. 4
                });
                const float Ita = clampPotential(vdiff, S.trappedAirMin, S.trappedAirMax);
                const float crest = surface && dot(vHat, ni) >= 0.6f ? kappa : 0.0f;  // eq. 6
                const float Iwc = clampPotential(crest, S.waveCrestMin, S.waveCrestMax);
                spawnCount_[s] = Ik * (S.trappedAirRate * Ita + S.waveCrestRate * Iwc) * dt;  // eq. 8
            }
        });
        const float rV = 0.5f * S.spacing;
        for (std::size_t s = 0; s < n && position_.size() < S.maxParticles; ++s) {
            if (!(spawnCount_[s] > 0)) continue;
            const int count = int(std::floor(spawnCount_[s] + uniform(stepIndex_, s, 0)));
            const Vec3f xi = sortedX_[s], vi = sortedV_[s];
            const float speed = length(vi);
            const Vec3f vHat = vi * (1.0f / speed);
            // e1, e2: orthonormal, perpendicular to the velocity.
            const Vec3f a = std::abs(vHat.x) < 0.9f ? Vec3f{1, 0, 0} : Vec3f{0, 1, 0};
            const Vec3f e1 = normalized(cross(vHat, a)), e2 = cross(vHat, e1);
            for (int k = 0; k < count && position_.size() < S.maxParticles; ++k) {
                const float rr = rV * std::sqrt(uniform(stepIndex_, s, 4 * k + 1));
                const float th = kTwoPi * uniform(stepIndex_, s, 4 * k + 2);
                const float along = uniform(stepIndex_, s, 4 * k + 3);
                const Vec3f x = xi + e1 * (rr * std::cos(th)) + e2 * (rr * std::sin(th)) + vi * (along * dt);
                if (in.inside && !in.inside(x)) continue;
                const float life = S.lifetime * (0.5f + uniform(stepIndex_, s, 4 * k + 4));
                add(x, vi, DiffuseKind::Spray, life);
                ++stats_.spawned;
            }
        }
        // The new ones' classes.
        const std::size_t first = w;
        jobs.parallelFor("spray.classify", position_.size() - first, grain, [&](IndexRange r, unsigned) {
            for (std::size_t i = first + r.begin; i < first + r.end; ++i) {
                Vec3f vf;
                kind_[i] = classify(position_[i], vf);
            }
        });
    }
    stats_.spray = stats_.foam = stats_.bubble = 0;
    for (DiffuseKind k : kind_)
        ++(k == DiffuseKind::Spray ? stats_.spray : k == DiffuseKind::Foam ? stats_.foam : stats_.bubble);
    stats_.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace mn::surface
