#include "minnaert/surface/MeshSmoothing.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mn::surface {

void MeshSmoother::smooth(JobSystem& jobs, Mesh& mesh, std::span<const float> weights, const SmoothingSettings& s) {
    const std::size_t n = mesh.positions.size();
    if (!weights.empty() && weights.size() != n)
        throw std::invalid_argument("surface smoothing: " + std::to_string(weights.size()) + " weights for " +
                                    std::to_string(n) + " vertices");
    if (s.iterations <= 0 || n == 0) return;

    // Edge neighbours: both ends of every triangle edge, sorted and unique per vertex.
    const std::vector<std::uint32_t>& idx = mesh.indices;
    begin_.assign(n + 1, 0);
    for (std::size_t t = 0; t + 2 < idx.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            begin_[idx[t + k] + 1] += 1;
            begin_[idx[t + (k + 1) % 3] + 1] += 1;
        }
    for (std::size_t v = 0; v < n; ++v) begin_[v + 1] += begin_[v];
    adjacency_.resize(begin_[n]);
    fill_.assign(begin_.begin(), begin_.end() - 1);
    for (std::size_t t = 0; t + 2 < idx.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = idx[t + k], b = idx[t + (k + 1) % 3];
            adjacency_[fill_[a]++] = b;
            adjacency_[fill_[b]++] = a;
        }
    // Compact each vertex's list in place after sorting; fill_[v] becomes its end.
    jobs.parallelFor("surface.smooth.adjacency", n, 2048, [&](IndexRange r, unsigned) {
        for (std::size_t v = r.begin; v < r.end; ++v) {
            auto* first = adjacency_.data() + begin_[v];
            auto* last = adjacency_.data() + begin_[v + 1];
            std::sort(first, last);
            fill_[v] = std::uint32_t(std::unique(first, last) - adjacency_.data());
        }
    });

    // lambda then mu, each a Jacobi update from the last positions into the other buffer:
    // x_i += w_i f (mean_j x_j - x_i).
    auto pass = [&](const std::vector<Vec3f>& from, std::vector<Vec3f>& to, float f) {
        jobs.parallelFor("surface.smooth", n, 1024, [&](IndexRange r, unsigned) {
            for (std::size_t v = r.begin; v < r.end; ++v) {
                const Vec3f x = from[v];
                const std::uint32_t b = begin_[v], e = fill_[v];
                const float w = weights.empty() ? 1.0f : weights[v];
                if (e == b || w <= 0) {
                    to[v] = x;
                    continue;
                }
                Vec3f sum{};
                for (std::uint32_t k = b; k < e; ++k) sum += from[adjacency_[k]];
                const Vec3f mean = sum * (1.0f / float(e - b));
                to[v] = x + (mean - x) * (w * f);
            }
        });
    };
    scratch_.resize(n);
    for (int it = 0; it < s.iterations; ++it) {
        pass(mesh.positions, scratch_, s.lambda);
        pass(scratch_, mesh.positions, s.mu);
    }

    // Normals: area-weighted triangle normals (the cross product's length is twice the area),
    // summed per vertex in triangle order.
    std::vector<Vec3f>& N = mesh.normals;
    std::vector<Vec3f>& old = incoming_;
    old.assign(N.begin(), N.end());
    N.assign(n, Vec3f{});
    for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
        const Vec3f a = mesh.positions[idx[t]], b = mesh.positions[idx[t + 1]], c = mesh.positions[idx[t + 2]];
        const Vec3f c2 = cross(b - a, c - a);
        N[idx[t]] += c2;
        N[idx[t + 1]] += c2;
        N[idx[t + 2]] += c2;
    }
    // Where the weight is below 1 the incoming (field-gradient) normal is blended back in:
    // an unsmoothed drop keeps the field's smooth shading, not its facets.
    for (std::size_t v = 0; v < n; ++v) {
        const float l = length(N[v]);
        const Vec3f mesh = l > 0 ? N[v] * (1.0f / l) : Vec3f{};
        const float w = weights.empty() ? 1.0f : weights[v];
        const Vec3f blend = v < old.size() ? mesh * w + old[v] * (1.0f - w) : mesh;
        const float lb = length(blend);
        N[v] = lb > 0 ? blend * (1.0f / lb) : (v < old.size() ? old[v] : Vec3f{0, 1, 0});
    }
    // Then the normals themselves, as splashsurf does: each the normalised mean of itself and
    // its neighbours, weighted like the positions, normalIterations times.
    scratch_.resize(n);
    for (int it = 0; it < s.normalIterations; ++it) {
        const std::vector<Vec3f>& from = N;
        std::vector<Vec3f>& to = scratch_;
        jobs.parallelFor("surface.smooth.normals", n, 1024, [&](IndexRange r, unsigned) {
            for (std::size_t v = r.begin; v < r.end; ++v) {
                const float w = weights.empty() ? 1.0f : weights[v];
                to[v] = from[v];
                if (w <= 0) continue;
                Vec3f sum{};
                for (std::uint32_t k = begin_[v]; k < fill_[v]; ++k) sum += from[adjacency_[k]];
                const Vec3f m = from[v] * float(fill_[v] - begin_[v]) * (1.0f - w) + (from[v] + sum) * w;
                const float l = length(m);
                if (l > 0) to[v] = m * (1.0f / l);
            }
        });
        N.swap(scratch_);
    }
}

}  // namespace mn::surface
