#include "minnaert/sph/twophase/AirVoids.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>

namespace mn::sph::twophase {

namespace {
// floor(v) as an int, without a libm call (|v| < 2^31).
inline int floorInt(float v) {
    const int i = int(v);
    return float(i) > v ? i - 1 : i;
}
}  // namespace

Vec3f AirVoids::centreLocal(std::uint32_t cell) const {
    const std::uint32_t x = cell % dims_[0], y = (cell / dims_[0]) % dims_[1], z = cell / (dims_[0] * dims_[1]);
    return origin_ + Vec3f{(float(x) + 0.5f) * cell_, (float(y) + 0.5f) * cell_, (float(z) + 0.5f) * cell_};
}

void AirVoids::build(JobSystem& jobs, const Container& container, std::span<const Vec3f> positions,
                     std::span<const std::uint8_t> phase, float spacing) {
    const ContainerConfig& cc = container.config();
    const bool box = cc.shape == ContainerShape::Box;
    const Vec3f lo = box ? Vec3f{-0.5f * cc.size.x, 0, -0.5f * cc.size.z} : Vec3f{-cc.radius, 0, -cc.radius};
    const Vec3f hi = box ? Vec3f{0.5f * cc.size.x, cc.size.y, 0.5f * cc.size.z} : Vec3f{cc.radius, cc.height, cc.radius};
    const std::uint32_t d[3] = {std::max(1u, std::uint32_t(std::ceil((hi.x - lo.x) / spacing))),
                                std::max(1u, std::uint32_t(std::ceil((hi.y - lo.y) / spacing))),
                                std::max(1u, std::uint32_t(std::ceil((hi.z - lo.z) / spacing)))};
    const std::size_t cells = std::size_t(d[0]) * d[1] * d[2];
    const bool rebuiltShape = container_ != &container || cell_ != spacing || dims_[0] != d[0] || dims_[1] != d[1] ||
                              dims_[2] != d[2] || kind_.size() != cells;
    container_ = &container;
    cell_ = spacing;
    origin_ = lo;
    std::copy(d, d + 3, dims_);
    // Solid cells (centre outside the interior) depend on the container alone; so do the
    // cells within kWallGap spacings of a wall, taken as covered: the liquid keeps half a
    // spacing from the walls and settles away from a box's corners, and that gap is no void.
    if (rebuiltShape || solid_.size() != cells) {
        solid_.assign(cells, 0);
        for (std::uint32_t c = 0; c < cells; ++c) {
            const Vec3f x = centreLocal(c);
            // (the top of the interior, rim or lid, is not a wall here: the sky meets it)
            const Vec3f below{x.x, std::min(x.y, 0.5f * (lo.y + hi.y)), x.z};
            solid_[c] = !container.insideLocal(x, 0.0f) ? 2 : (container.insideLocal(below, kWallGap * spacing) ? 0 : 1);
        }
    }
    kind_ = solid_;
    // Liquid: a liquid particle within one spacing of the cell centre (the 27 cells around
    // its own). Air: an air particle within kAirReach spacings, over the liquid's mark (the
    // cells of a bubble stay its own also where liquid is within a spacing of them). Set
    // unions, so the chunks' order does not matter.
    const RigidTransform& T = container.transform();
    const float inv = 1.0f / spacing;
    std::uint8_t* kind = kind_.data();
    for (const int pass : {0, 1}) {
        const std::uint8_t mark = pass == 0 ? 1 : 3;
        const float r2 = pass == 0 ? spacing * spacing : kAirReach * kAirReach * spacing * spacing;
        jobs.parallelFor("twophase.voids.mark", positions.size(), 1024, [&](IndexRange r, unsigned) {
            // Locals: the byte stores below may alias anything, so captured values would be
            // read again from memory for every cell.
            const float R2 = r2, S = spacing, I = inv;
            const std::uint32_t D0 = d[0], D1 = d[1];
            std::uint8_t* const K = kind;
            const std::uint8_t M = mark;
            for (std::size_t i = r.begin; i < r.end; ++i) {
                if ((phase[i] == 0) != (pass == 0)) continue;
                const Vec3f p = T.applyInverse(positions[i]);
                const int cx = floorInt((p.x - lo.x) * I), cy = floorInt((p.y - lo.y) * I),
                          cz = floorInt((p.z - lo.z) * I);
                // The 3 x 3 x 3 cells around: per axis the cells inside the grid and the squared
                // offset of their centres, |q - p|^2 summed in x, y, z order as lengthSquared does.
                const int c0[3] = {cx, cy, cz};
                const float pc[3] = {p.x, p.y, p.z}, lc[3] = {lo.x, lo.y, lo.z};
                int first[3], last[3];
                float sq[3][3];
                for (int a = 0; a < 3; ++a) {
                    first[a] = std::max(c0[a] - 1, 0) - (c0[a] - 1);
                    last[a] = std::min(c0[a] + 1, int(d[a]) - 1) - (c0[a] - 1);
                    for (int k = first[a]; k <= last[a]; ++k) {
                        const float e = (lc[a] + (float(c0[a] - 1 + k) + 0.5f) * S) - pc[a];
                        sq[a][k] = e * e;
                    }
                }
                for (int kz = first[2]; kz <= last[2]; ++kz)
                    for (int ky = first[1]; ky <= last[1]; ++ky) {
                        const float yz = sq[1][ky];
                        for (int kx = first[0]; kx <= last[0]; ++kx) {
                            if ((sq[0][kx] + yz) + sq[2][kz] >= R2) continue;
                            const std::uint32_t c = std::uint32_t(cx - 1 + kx) +
                                                    D0 * (std::uint32_t(cy - 1 + ky) + D1 * std::uint32_t(cz - 1 + kz));
                            std::atomic_ref<std::uint8_t> k(K[c]);
                            const std::uint8_t was = k.load(std::memory_order_relaxed);
                            if (was != 2 && was != M) k.store(M, std::memory_order_relaxed);
                        }
                    }
            }
        });
    }
    // Rows more than two above the highest liquid particle are the open air (no component
    // search there): the search runs up to that row, and a component reaching it is open.
    float liquidTop = lo.y;
    for (std::size_t i = 0; i < positions.size(); ++i)
        if (phase[i] == 0) liquidTop = std::max(liquidTop, T.applyInverse(positions[i]).y);
    const int topRow = std::min(int(d[1]) - 1, int(std::floor((liquidTop - lo.y) * inv)) + 2);
    // Components of the empty cells, in ascending cell order of their first cell (breadth first).
    label_.assign(cells, kNone);
    open_.clear();
    compCells_.assign(1, 0);
    cellList_.clear();
    auto open = [&](std::uint32_t c) { return kind_[c] == 0 || kind_[c] == 3; };
    auto row = [&](std::uint32_t c) { return int((c / d[0]) % d[1]); };
    for (std::uint32_t start = 0; start < cells; ++start) {
        if (!open(start) || label_[start] != kNone || row(start) > topRow) continue;
        const std::int32_t comp = std::int32_t(open_.size());
        bool top = false;
        queue_.assign(1, start);
        label_[start] = comp;
        for (std::size_t q = 0; q < queue_.size(); ++q) {
            const std::uint32_t c = queue_[q];
            cellList_.push_back(c);
            const int x = int(c % d[0]), y = int((c / d[0]) % d[1]), z = int(c / (d[0] * d[1]));
            // Open: within one cell of the top of the interior (the rim or the lid; the grid's
            // last row may lie past it, solid), or at the last row searched.
            if (y >= topRow || lo.y + (float(y) + 1.5f) * spacing >= hi.y) top = true;
            const int nb[6][3] = {{x - 1, y, z}, {x + 1, y, z}, {x, y - 1, z}, {x, y + 1, z}, {x, y, z - 1}, {x, y, z + 1}};
            for (const auto& n : nb) {
                if (n[0] < 0 || n[1] < 0 || n[2] < 0 || n[0] >= int(d[0]) || n[1] >= int(d[1]) || n[2] >= int(d[2])) continue;
                const std::uint32_t m = index(n[0], n[1], n[2]);
                if (!open(m) || label_[m] != kNone || n[1] > topRow) continue;
                label_[m] = comp;
                queue_.push_back(m);
            }
        }
        compCells_.push_back(std::uint32_t(cellList_.size()));
        open_.push_back(top ? 1 : 0);
    }
    // The rows above the search: one open component without a cell list.
    topRow_ = topRow;
    skyAbove_ = std::int32_t(open_.size());
    compCells_.push_back(std::uint32_t(cellList_.size()));
    open_.push_back(1);
}

std::int32_t AirVoids::componentAt(Vec3f p) const {
    if (!container_) return kNone;
    const Vec3f l = container_->transform().applyInverse(p) - origin_;
    const int x = int(std::floor(l.x / cell_)), y = int(std::floor(l.y / cell_)), z = int(std::floor(l.z / cell_));
    if (x < 0 || y < 0 || z < 0 || x >= int(dims_[0]) || y >= int(dims_[1]) || z >= int(dims_[2])) return kNone;
    if (y > topRow_) return skyAbove_;
    return label_[index(x, y, z)];
}

std::vector<Vec3f> AirVoids::cellCentres(std::int32_t c) const {
    std::vector<Vec3f> out;
    const RigidTransform& T = container_->transform();
    for (std::uint32_t k = compCells_[std::size_t(c)]; k < compCells_[std::size_t(c) + 1]; ++k)
        out.push_back(T.apply(centreLocal(cellList_[k])));
    return out;
}

AirVoids::Measure AirVoids::measure(std::int32_t c, const Kernels& kernels, const NeighbourGrid& grid,
                                    std::span<const Vec3f> positions, std::span<const Vec3f> velocities,
                                    std::span<const std::uint8_t> phase, float volume0) const {
    Measure m;
    const RigidTransform& T = container_->transform();
    const float h = kernels.supportRadius, cellVolume = cell_ * cell_ * cell_;
    // The void's cells and the liquid cells within two cells of them (the interface: the
    // liquid's volume fraction falls over the kernel's support, two spacings).
    std::vector<std::uint32_t> cells(cellList_.begin() + compCells_[std::size_t(c)],
                                     cellList_.begin() + compCells_[std::size_t(c) + 1]);
    const std::size_t own = cells.size();
    for (std::size_t k = 0; k < own; ++k) {
        const std::uint32_t cell = cells[k];
        const int x = int(cell % dims_[0]), y = int((cell / dims_[0]) % dims_[1]), z = int(cell / (dims_[0] * dims_[1]));
        for (int dz = -2; dz <= 2; ++dz)
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    const int nx = x + dx, ny = y + dy, nz = z + dz;
                    if (nx < 0 || ny < 0 || nz < 0 || nx >= int(dims_[0]) || ny >= int(dims_[1]) || nz >= int(dims_[2]))
                        continue;
                    const std::uint32_t q = index(nx, ny, nz);
                    if (kind_[q] == 1) cells.push_back(q);
                }
    }
    std::sort(cells.begin() + std::ptrdiff_t(own), cells.end());
    cells.erase(std::unique(cells.begin() + std::ptrdiff_t(own), cells.end()), cells.end());
    std::vector<std::pair<float, std::uint32_t>> phiOwn;
    double volume = 0, wSum = 0;
    Vec3f vSum{};
    kernels.dispatch([&](const auto& K) {
        for (std::size_t k = 0; k < cells.size(); ++k) {
            const Vec3f x = T.apply(centreLocal(cells[k]));
            float phi = 0;
            grid.forEachNeighbour(x, h, [&](std::uint32_t j, float) {
                if (phase[j] != 0) return;
                const float w = K.W(lengthSquared(x - positions[j]));
                phi += volume0 * w;
                if (velocities.size() == positions.size()) {
                    vSum += velocities[j] * w;
                    wSum += w;
                }
            });
            volume += double(std::max(0.0f, 1.0f - phi)) * cellVolume;
            if (k < own) phiOwn.push_back({phi, cells[k]});
        }
        return 0;
    });
    std::stable_sort(phiOwn.begin(), phiOwn.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    m.volume = float(volume);
    m.velocity = wSum > 0 ? vSum / float(wSum) : Vec3f{};
    for (const auto& [phi, cell] : phiOwn) m.emptiest.push_back(T.apply(centreLocal(cell)));
    return m;
}

}  // namespace mn::sph::twophase
