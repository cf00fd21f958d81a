#include "minnaert/surface/SurfaceExtractor.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "minnaert/engine/Trace.h"

#include "BlockMesher.h"

namespace mn::surface {
namespace {

constexpr int kKeyBias = 1 << 20;

// Block key, ascending in (z, y, x) lexicographic order.
std::uint64_t blockKey(int bx, int by, int bz) {
    return (static_cast<std::uint64_t>(bz + kKeyBias) << 42) |
           (static_cast<std::uint64_t>(by + kKeyBias) << 21) | static_cast<std::uint64_t>(bx + kKeyBias);
}
detail::BlockCoord blockOf(std::uint64_t key) {
    constexpr std::uint64_t mask = (1u << 21) - 1;
    return {static_cast<int>(key & mask) - kKeyBias, static_cast<int>((key >> 21) & mask) - kKeyBias,
            static_cast<int>((key >> 42) & mask) - kKeyBias};
}

int floorDiv(float x, float step) { return static_cast<int>(std::floor(x / step)); }

// floor and ceil to int for |x| < 2^31 without a libm call (baseline x86-64
// has no rounding instruction); exact, as truncation is.
inline int floorToInt(float x) {
    const int i = static_cast<int>(x);
    return i - (static_cast<float>(i) > x);
}
inline int ceilToInt(float x) {
    const int i = static_cast<int>(x);
    return i + (static_cast<float>(i) < x);
}

// Sub-cell of x in block b (edge blockWidth / K; invSub = K / blockWidth), as
// (z K + y) K + x, clamped into the block.
inline std::uint32_t subCellOf(Vec3f x, detail::BlockCoord b, float blockWidth, float invSub, int K) {
    const float o[3] = {static_cast<float>(b.x) * blockWidth, static_cast<float>(b.y) * blockWidth,
                        static_cast<float>(b.z) * blockWidth};
    int q[3];
    for (int k = 0; k < 3; ++k) q[k] = std::clamp(floorToInt((x[k] - o[k]) * invSub), 0, K - 1);
    return static_cast<std::uint32_t>((q[2] * K + q[1]) * K + q[0]);
}

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Cells per block edge: at least blockCells, and the block wider than the
// support radius (with a margin against rounding) so that a lattice point's
// contributors always lie in the 27 blocks around it.
int blockCellsFor(const Settings& s) {
    const int needed = static_cast<int>(std::ceil(s.supportRadius * 1.001f / s.cellSize));
    return std::max(s.blockCells, needed);
}

// Vertex smoothing weight: 0 where the fullness two support radii inside the surface is at
// most kBulkLow, 1 from kBulkHigh on (bulk liquid reads 1 there).
constexpr float kBulkLow = 0.5f, kBulkHigh = 0.9f;

// poly6 normalisation (Mueller et al. 2003): W(r) = 315 / (64 pi R^3) (1 - r^2/R^2)^3.
float poly6Factor(float R) { return 315.0f / (64.0f * std::numbers::pi_v<float> * R * R * R); }

}  // namespace

float SurfaceExtractor::fullnessAt(Vec3f x, float blockWidth) const {
    // Trilinear in the sub-cells' fullness (particle count times V / S^3, 1 for bulk liquid
    // on the lattice), sampled at the sub-cell centres around x.
    const int K = subCells_;
    const float sub = blockWidth / static_cast<float>(K);
    const std::size_t cellsPerBlock = static_cast<std::size_t>(K) * K * K;
    const float s = settings_.particleSpacing, perParticle = s * s * s / (sub * sub * sub);
    auto fdiv = [K](int a) { return a >= 0 ? a / K : -((-a + K - 1) / K); };
    int g0[3];
    float f[3];
    for (int k = 0; k < 3; ++k) {
        const float u = x[k] / sub - 0.5f;
        g0[k] = floorToInt(u);
        f[k] = u - static_cast<float>(g0[k]);
    }
    std::uint64_t lastKey = ~std::uint64_t(0);
    std::size_t lastBlock = 0;
    bool lastFound = false;
    float value = 0;
    for (int c = 0; c < 8; ++c) {
        const int gx = g0[0] + (c & 1), gy = g0[1] + ((c >> 1) & 1), gz = g0[2] + ((c >> 2) & 1);
        const float w = ((c & 1) ? f[0] : 1 - f[0]) * (((c >> 1) & 1) ? f[1] : 1 - f[1]) * (((c >> 2) & 1) ? f[2] : 1 - f[2]);
        const int bx = fdiv(gx), by = fdiv(gy), bz = fdiv(gz);
        const std::uint64_t key = blockKey(bx, by, bz);
        if (key != lastKey) {
            const auto it = std::lower_bound(blockKeys_.begin(), blockKeys_.end(), key);
            lastKey = key;
            lastFound = it != blockKeys_.end() && *it == key;
            lastBlock = static_cast<std::size_t>(it - blockKeys_.begin());
        }
        if (!lastFound) continue;
        const std::size_t cell =
            lastBlock * cellsPerBlock + (static_cast<std::size_t>(gz - bz * K) * K + (gy - by * K)) * K + (gx - bx * K);
        value += w * perParticle * static_cast<float>(subBegin_[cell + 1] - subBegin_[cell]);
    }
    return value;
}

SurfaceExtractor::SurfaceExtractor(const Settings& settings)
    : settings_(settings), mesher_(std::make_unique<detail::BlockMesher>()) {
    settings_.validate();
}

SurfaceExtractor::~SurfaceExtractor() = default;

float SurfaceExtractor::fieldAt(const Particles& particles, Vec3f x, Vec3f* gradient) const {
    const float R = settings_.supportRadius, invR2 = 1.0f / (R * R);
    const float volume = settings_.particleSpacing * settings_.particleSpacing * settings_.particleSpacing;
    const float factor = poly6Factor(R) * volume;
    double value = 0;
    Vec3f grad{};
    for (std::size_t j = 0; j < particles.positions.size(); ++j) {
        float w = particles.weights.empty() ? 1.0f : particles.weights[j];
        if (!particles.liquid.empty() && particles.liquid[j] == 0) w = 0;
        if (w <= 0) continue;
        const Vec3f d = x - particles.positions[j];
        const float q = 1.0f - lengthSquared(d) * invR2;
        if (q <= 0) continue;
        value += w * factor * q * q * q;                      // phi, thesis 3.3 / rho0
        grad += d * (-6.0f * w * factor * q * q * invR2);     // grad phi (3.22)
    }
    if (gradient) *gradient = grad;
    return static_cast<float>(value);
}

void SurfaceExtractor::extract(JobSystem& jobs, const Particles& particles, Mesh& mesh) {
    MN_TRACE_ZONE(jobs.trace(), "surface.extract");
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t n = particles.positions.size();
    if (!particles.weights.empty() && particles.weights.size() != n)
        throw std::invalid_argument("surface: weights has " + std::to_string(particles.weights.size()) +
                                    " entries for " + std::to_string(n) + " positions");
    if (!particles.liquid.empty() && particles.liquid.size() != n)
        throw std::invalid_argument("surface: liquid mask has " + std::to_string(particles.liquid.size()) +
                                    " entries for " + std::to_string(n) + " positions");

    const float c = settings_.cellSize, R = settings_.supportRadius;
    const int B = blockCellsFor(settings_);
    const float blockWidth = static_cast<float>(B) * c;
    const float volume = settings_.particleSpacing * settings_.particleSpacing * settings_.particleSpacing;
    const float factor = poly6Factor(R) * volume;
    // sampled blocks reach one block beyond the particles' blocks
    const float limit = (static_cast<float>(detail::kLatticeLimit) - 4.0f * static_cast<float>(B)) * c;

    // 1. bin liquid particles into blocks and their sub-cells, ascending by block key, then
    // sub-cell, then index (a stable counting sort over fixed chunks of the particles: the
    // same order for any thread count). With a current grid (Particles::grid) the particles
    // are instead read in the grid's order (its sorted positions, the current positions
    // gathered there), and only the sub-cells' counts are kept (the smoothing weights):
    // the field then reads the grid's cells (3.).
    constexpr std::uint64_t kNone = ~std::uint64_t(0);
    const PointGridView* grid = particles.grid;
    const bool viaGrid = grid != nullptr && grid->current() && grid->sortedRows.size() == n &&
                         grid->builtPositions.size() == n && grid->cellCount() > 0;
    keys_.resize(n);
    const std::size_t chunk = 4096, chunks = (n + chunk - 1) / chunk;
    std::vector<std::size_t>& firstBad = firstBad_;
    firstBad.assign(chunks, n);
    if (viaGrid) {
        sortedPositions_.resize(n);
        sortedWeights_.resize(n);
        chunkMotion_.assign(chunks, 0.0f);
    }
    // Slot k of the binning order: particle k, or the grid's sorted position k.
    const std::uint32_t* order = viaGrid ? grid->sortedRows.data() : nullptr;
    jobs.parallelFor("surface.bin.keys", chunks, 1, [&](IndexRange r, unsigned) {
        for (std::size_t q = r.begin; q < r.end; ++q) {
            float motion2 = 0;
            for (std::size_t k = q * chunk; k < std::min(n, (q + 1) * chunk); ++k) {
                const std::size_t j = order ? order[k] : k;
                float w = particles.weights.empty() ? 1.0f : particles.weights[j];
                if (!particles.liquid.empty() && particles.liquid[j] == 0) w = 0;
                keys_[k] = kNone;
                const Vec3f p = particles.positions[j];
                if (order) {
                    sortedPositions_[k] = p;
                    sortedWeights_[k] = 0;
                }
                if (!(w > 0)) continue;
                if (!(std::abs(p.x) < limit && std::abs(p.y) < limit && std::abs(p.z) < limit)) {
                    firstBad[q] = std::min(firstBad[q], j);
                    continue;
                }
                keys_[k] = blockKey(floorDiv(p.x, blockWidth), floorDiv(p.y, blockWidth), floorDiv(p.z, blockWidth));
                if (order) {
                    sortedWeights_[k] = w * factor;
                    motion2 = std::max(motion2, lengthSquared(p - grid->builtPositions[k]));
                }
            }
            if (order) chunkMotion_[q] = motion2;
        }
    });
    {
        std::size_t bad = n;
        for (const std::size_t j : firstBad) bad = std::min(bad, j);
        if (bad < n)
            throw std::invalid_argument("surface: particle " + std::to_string(bad) +
                                        " is not finite or too far from the origin for cellSize " +
                                        std::to_string(c) + " m");
    }
    float motion = 0;
    for (const float m2 : chunkMotion_) motion = std::max(motion, m2);
    motion = viaGrid ? std::sqrt(motion) : 0.0f;
    const Vec3f* binned = viaGrid ? sortedPositions_.data() : particles.positions.data();
    // Occupied blocks: the keys where the key changes along the particles (neighbours in
    // memory are mostly neighbours in space), sorted and made unique.
    blockKeys_.clear();
    for (std::size_t j = 0; j < n; ++j)
        if (keys_[j] != kNone && (blockKeys_.empty() || blockKeys_.back() != keys_[j])) blockKeys_.push_back(keys_[j]);
    std::sort(blockKeys_.begin(), blockKeys_.end());
    blockKeys_.erase(std::unique(blockKeys_.begin(), blockKeys_.end()), blockKeys_.end());
    const std::size_t nb = blockKeys_.size();
    // Buckets: each block's K^3 sub-cells (edge blockWidth / K, about two spacings), so
    // that a block's particles come sub-cell by sub-cell (the splat reads only the
    // sub-cells near a block; the smoothing weights count them). Per chunk, each particle's
    // bucket and the chunk's count per bucket; then offsets in (bucket, chunk) order and
    // the scatter. (Fewer, longer chunks when there are many buckets, so that the table of
    // counts stays within about 4M entries.)
    const int K = std::max(1, static_cast<int>(std::floor(blockWidth / (2.0f * settings_.particleSpacing))));
    subCells_ = K;
    const std::size_t cellsPerBlock = static_cast<std::size_t>(K) * K * K, buckets = nb * cellsPerBlock;
    const float invSub = static_cast<float>(K) / blockWidth;
    const std::size_t sortChunks = std::max<std::size_t>(1, std::min(chunks, (std::size_t(1) << 22) / std::max<std::size_t>(buckets, 1)));
    const std::size_t sortChunk = n > 0 ? (n + sortChunks - 1) / sortChunks : 1;
    bucketOf_.resize(n);
    chunkCounts_.assign(sortChunks * buckets, 0);
    jobs.parallelFor("surface.bin.count", sortChunks, 1, [&](IndexRange r, unsigned) {
        for (std::size_t q = r.begin; q < r.end; ++q) {
            std::uint32_t* count = chunkCounts_.data() + q * buckets;
            std::uint64_t lastKey = kNone;
            std::size_t blk = 0;
            for (std::size_t j = q * sortChunk; j < std::min(n, (q + 1) * sortChunk); ++j) {
                if (keys_[j] == kNone) continue;
                if (keys_[j] != lastKey) {
                    lastKey = keys_[j];
                    blk = static_cast<std::size_t>(std::lower_bound(blockKeys_.begin(), blockKeys_.end(), lastKey) -
                                                   blockKeys_.begin());
                }
                const std::uint32_t sub = subCellOf(binned[j], blockOf(keys_[j]), blockWidth, invSub, K);
                const std::uint32_t bucket = static_cast<std::uint32_t>(blk * cellsPerBlock + sub);
                bucketOf_[j] = bucket;
                ++count[bucket];
            }
        }
    });
    subBegin_.assign(buckets + 1, 0);
    std::uint32_t total = 0;
    for (std::size_t bucket = 0; bucket < buckets; ++bucket) {
        subBegin_[bucket] = total;
        for (std::size_t q = 0; q < sortChunks; ++q) {
            std::uint32_t& cnt = chunkCounts_[q * buckets + bucket];
            const std::uint32_t here = cnt;
            cnt = total;  // now the chunk's first slot in the bucket
            total += here;
        }
    }
    subBegin_[buckets] = total;
    blockBegin_.resize(nb + 1);
    for (std::size_t blk = 0; blk <= nb; ++blk) blockBegin_[blk] = subBegin_[blk * cellsPerBlock];
    const std::size_t liquidCount = total;
    blockLower_.resize(nb);
    blockUpper_.resize(nb);
    if (!viaGrid) {
        sortedPositions_.resize(liquidCount);
        sortedWeights_.resize(liquidCount);
        jobs.parallelFor("surface.bin.scatter", sortChunks, 1, [&](IndexRange r, unsigned) {
            for (std::size_t q = r.begin; q < r.end; ++q) {
                std::uint32_t* slot = chunkCounts_.data() + q * buckets;
                for (std::size_t j = q * sortChunk; j < std::min(n, (q + 1) * sortChunk); ++j) {
                    if (keys_[j] == kNone) continue;
                    const std::uint32_t s2 = slot[bucketOf_[j]]++;
                    sortedPositions_[s2] = particles.positions[j];
                    sortedWeights_[s2] = (particles.weights.empty() ? 1.0f : particles.weights[j]) * factor;
                }
            }
        });
        // Particle bounds per occupied block.
        for (std::size_t b = 0; b < nb; ++b) {
            Vec3f lo = sortedPositions_[blockBegin_[b]], hi = lo;
            for (std::uint32_t s = blockBegin_[b]; s < blockBegin_[b + 1]; ++s)
                for (int k = 0; k < 3; ++k) {
                    lo[k] = std::min(lo[k], sortedPositions_[s][k]);
                    hi[k] = std::max(hi[k], sortedPositions_[s][k]);
                }
            blockLower_[b] = lo;
            blockUpper_[b] = hi;
        }
    } else {
        // The same bounds from the particles in the grid's order.
        constexpr float kBig = std::numeric_limits<float>::max();
        std::fill(blockLower_.begin(), blockLower_.end(), Vec3f{kBig, kBig, kBig});
        std::fill(blockUpper_.begin(), blockUpper_.end(), Vec3f{-kBig, -kBig, -kBig});
        for (std::size_t k = 0; k < n; ++k) {
            if (keys_[k] == kNone) continue;
            const std::size_t b = bucketOf_[k] / cellsPerBlock;
            const Vec3f p = sortedPositions_[k];
            for (int a = 0; a < 3; ++a) {
                blockLower_[b][a] = std::min(blockLower_[b][a], p[a]);
                blockUpper_[b][a] = std::max(blockUpper_[b][a], p[a]);
            }
        }
    }

    // 2. sampled blocks: closed block boxes within R of an occupied block's particle bounds
    candidateKeys_.clear();
    const float reach = R + 1e-3f * c;
    for (std::size_t b = 0; b < nb; ++b) {
        const Vec3f lo = blockLower_[b], hi = blockUpper_[b];
        int first[3], last[3];
        for (int k = 0; k < 3; ++k) {
            // block box [b w, (b + 1) w] meets [lo - reach, hi + reach]
            first[k] = static_cast<int>(std::ceil((lo[k] - reach) / blockWidth)) - 1;
            last[k] = floorDiv(hi[k] + reach, blockWidth);
        }
        for (int z = first[2]; z <= last[2]; ++z)
            for (int y = first[1]; y <= last[1]; ++y)
                for (int x = first[0]; x <= last[0]; ++x) candidateKeys_.push_back(blockKey(x, y, z));
    }
    std::sort(candidateKeys_.begin(), candidateKeys_.end());
    candidateKeys_.erase(std::unique(candidateKeys_.begin(), candidateKeys_.end()), candidateKeys_.end());
    std::vector<detail::BlockCoord>& blocks = sampledBlocks_;
    blocks.resize(candidateKeys_.size());
    for (std::size_t i = 0; i < blocks.size(); ++i) blocks[i] = blockOf(candidateKeys_[i]);
    stats_.binMs = msSince(t0);

    // 3. field by splatting, then Marching Cubes, per block
    const int P = B + 1;
    const float R2 = R * R, invR2 = 1.0f / R2, invC = 1.0f / c;
    if (P > 65) throw std::invalid_argument("surface: more than 64 cells per block (cellSize too small)");
    auto sample = [&](detail::BlockCoord b, const detail::BlockSamples& out) {
        const std::size_t points = static_cast<std::size_t>(P) * P * P;
        std::fill(out.value, out.value + points, 0.0f);
        std::fill(out.gradX, out.gradX + points, 0.0f);
        std::fill(out.gradY, out.gradY + points, 0.0f);
        std::fill(out.gradZ, out.gradZ + points, 0.0f);
        const int g0[3] = {b.x * B, b.y * B, b.z * B};
        // lattice coordinates of the block's points; the same expression in
        // every block, so a shared point gets bit-identical distances
        float coord[3][65];
        for (int k = 0; k < 3; ++k)
            for (int i = 0; i < P; ++i) coord[k][i] = static_cast<float>(g0[k] + i) * c;
        const Vec3f boxLo{coord[0][0] - R, coord[1][0] - R, coord[2][0] - R};
        const Vec3f boxHi{coord[0][B] + R, coord[1][B] + R, coord[2][B] + R};
        // Adds particle s (sortedPositions_, sortedWeights_) to the block's lattice points
        // within R of it.
        auto splat = [&](std::uint32_t s) {
            const Vec3f p = sortedPositions_[s];
            if (p.x < boxLo.x || p.y < boxLo.y || p.z < boxLo.z || p.x > boxHi.x || p.y > boxHi.y || p.z > boxHi.z)
                return;
            const float w = sortedWeights_[s];
            const float wg = -6.0f * w * invR2;
            // lattice range of the support, from global coordinates only (so every
            // block picks the same points), clamped to this block
            int lo[3], hi[3];
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::max(0, ceilToInt((p[k] - R) * invC) - g0[k]);
                hi[k] = std::min(B, floorToInt((p[k] + R) * invC) - g0[k]);
            }
            for (int k = lo[2]; k <= hi[2]; ++k) {
                const float ddz = coord[2][k] - p.z;
                for (int j = lo[1]; j <= hi[1]; ++j) {
                    const float ddy = coord[1][j] - p.y;
                    const float ryz = ddy * ddy + ddz * ddz;
                    if (ryz >= R2) continue;
                    // the row's chord through the support sphere
                    const float halfChord = std::sqrt(R2 - ryz);
                    const int iLo = std::max(lo[0], ceilToInt((p.x - halfChord) * invC) - g0[0]);
                    const int iHi = std::min(hi[0], floorToInt((p.x + halfChord) * invC) - g0[0]);
                    const std::size_t row = static_cast<std::size_t>(P) * (j + static_cast<std::size_t>(P) * k);
                    float* __restrict value = out.value + row;
                    float* __restrict gx = out.gradX + row;
                    float* __restrict gy = out.gradY + row;
                    float* __restrict gz = out.gradZ + row;
                    for (int i = iLo; i <= iHi; ++i) {
                        const float ddx = coord[0][i] - p.x;
                        // phi += w V W_poly6 (thesis 3.3 over rho0; Mueller et al. 2003),
                        // q = 1 - r^2/R^2 clamped at the support's edge (adds zero outside)
                        const float q = std::max(0.0f, 1.0f - (ddx * ddx + ryz) * invR2);
                        const float q2 = q * q;
                        value[i] += w * q2 * q;
                        // grad phi (thesis 3.22): -6 w q^2 / R^2 (x - x_j)
                        const float t = wg * q2;
                        gx[i] += t * ddx;
                        gy[i] += t * ddy;
                        gz[i] += t * ddz;
                    }
                }
            }
        };
        if (viaGrid) {
            // The grid's cells that held, at its build, a particle now in the box: the box
            // widened by the motion since (and a hundredth of a cell against rounding). Rows
            // of cells along x are one range of sorted positions, visited in ascending order
            // (z, y, then x), so a lattice point on a shared face sums its contributors in
            // the same order from both blocks.
            const float gc = grid->cellSize, invG = 1.0f / gc, margin = motion + 0.01f * gc;
            int cLo[3], cHi[3];
            for (int k = 0; k < 3; ++k) {
                cLo[k] = std::max(0, floorToInt((boxLo[k] - margin - grid->origin[k]) * invG));
                cHi[k] = std::min(grid->dims[k] - 1, floorToInt((boxHi[k] + margin - grid->origin[k]) * invG));
                if (cLo[k] > cHi[k]) return;
            }
            // A row's range is sorted by the x the particles had at the build (NeighbourGrid
            // sorts each cell by x), so its part within the widened box along x is found
            // by bisection.
            const std::uint32_t* cellBegin = grid->cellBegin.data();
            const Vec3f* built = grid->builtPositions.data();
            const float xLo = boxLo.x - margin, xHi = boxHi.x + margin;
            for (int z = cLo[2]; z <= cHi[2]; ++z)
                for (int y = cLo[1]; y <= cHi[1]; ++y) {
                    std::uint32_t first = cellBegin[grid->cellIndex(cLo[0], y, z)];
                    std::uint32_t last = cellBegin[grid->cellIndex(cHi[0], y, z) + 1];
                    first = static_cast<std::uint32_t>(
                        std::partition_point(built + first, built + last, [&](const Vec3f& q) { return q.x < xLo; }) - built);
                    last = static_cast<std::uint32_t>(
                        std::partition_point(built + first, built + last, [&](const Vec3f& q) { return q.x <= xHi; }) - built);
                    for (std::uint32_t s = first; s < last; ++s)
                        if (sortedWeights_[s] > 0) splat(s);  // liquid only
                }
            return;
        }
        // neighbour blocks in ascending key order: a lattice point on a shared
        // face sums its contributors in the same order in both blocks
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const std::uint64_t key = blockKey(b.x + dx, b.y + dy, b.z + dz);
                    const auto it = std::lower_bound(blockKeys_.begin(), blockKeys_.end(), key);
                    if (it == blockKeys_.end() || *it != key) continue;
                    const std::size_t ob = static_cast<std::size_t>(it - blockKeys_.begin());
                    const Vec3f nlo = blockLower_[ob], nhi = blockUpper_[ob];
                    if (nhi.x < boxLo.x || nhi.y < boxLo.y || nhi.z < boxLo.z || nlo.x > boxHi.x ||
                        nlo.y > boxHi.y || nlo.z > boxHi.z)
                        continue;  // no particle of that block reaches this one
                    // The neighbour's sub-cells that meet the box (the same clamped floors
                    // that binned the particles, so none inside the box is missed), in
                    // ascending order: a shared point still sums its contributors in the
                    // same order from both blocks.
                    const detail::BlockCoord nbc = blockOf(key);
                    const float no[3] = {static_cast<float>(nbc.x) * blockWidth, static_cast<float>(nbc.y) * blockWidth,
                                         static_cast<float>(nbc.z) * blockWidth};
                    int sLo[3], sHi[3];
                    for (int k = 0; k < 3; ++k) {
                        sLo[k] = std::clamp(floorToInt((boxLo[k] - no[k]) * invSub), 0, K - 1);
                        sHi[k] = std::clamp(floorToInt((boxHi[k] - no[k]) * invSub), 0, K - 1);
                    }
                    const std::uint32_t* sub0 = subBegin_.data() + ob * cellsPerBlock;
                    for (int qz = sLo[2]; qz <= sHi[2]; ++qz)
                        for (int qy = sLo[1]; qy <= sHi[1]; ++qy) {
                            const std::size_t rowCell = (static_cast<std::size_t>(qz) * K + qy) * K;
                            // Sub-cells sLo.x .. sHi.x of this row are consecutive in memory.
                            for (std::uint32_t s = sub0[rowCell + sLo[0]]; s < sub0[rowCell + sHi[0] + 1]; ++s) splat(s);
                        }
                }
    };
    detail::MesherStats ms;
    mesher_->run(jobs, blocks, B, c, settings_.iso, sample, mesh, ms);

    // 4. smoothing (MeshSmoothing.h), weighted by how much liquid lies behind each vertex:
    // the particles' fullness two support radii inside (particle count per volume, in
    // sub-cells two spacings wide, trilinear; 1 under bulk liquid). Sheets, filaments and
    // drops thinner than about four support radii read less there and are smoothed less,
    // those thinner than about two not at all (Taubin smoothing would shrink them).
    const auto t4 = std::chrono::steady_clock::now();
    vertexWeights_.clear();
    if (settings_.smoothing > 0 && !mesh.empty()) {
        const std::size_t nv = mesh.positions.size();
        vertexWeights_.resize(nv);
        const float depth = 2.0f * R;
        jobs.parallelFor("surface.smooth.weights", nv, 512, [&](IndexRange r, unsigned) {
            for (std::size_t v = r.begin; v < r.end; ++v) {
                const float inside = fullnessAt(mesh.positions[v] - mesh.normals[v] * depth, blockWidth);
                float w = std::clamp((inside - kBulkLow) / (kBulkHigh - kBulkLow), 0.0f, 1.0f);
                if (w > 0 && particles.smoothingScale) w *= std::clamp(particles.smoothingScale(mesh.positions[v], mesh.normals[v]), 0.0f, 1.0f);
                vertexWeights_[v] = w;
            }
        });
        smoother_.smooth(jobs, mesh, vertexWeights_,
                         {.iterations = settings_.smoothing, .normalIterations = settings_.smoothing / 2});
    }
    stats_.smoothMs = msSince(t4);

    stats_.liquidParticles = liquidCount;
    stats_.occupiedBlocks = blockKeys_.size();
    stats_.sampledBlocks = ms.sampledBlocks;
    stats_.surfaceBlocks = ms.surfaceBlocks;
    stats_.surfaceCells = ms.surfaceCells;
    stats_.sampledPoints = ms.sampledBlocks * static_cast<std::size_t>(P) * P * P;
    stats_.fieldMeshMs = ms.sampleMeshMs;
    stats_.mergeMs = ms.mergeMs;
    stats_.usedGrid = viaGrid;
    stats_.gridMotion = motion;
    stats_.totalMs = msSince(t0);
}

}  // namespace mn::surface
