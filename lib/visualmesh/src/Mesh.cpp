// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/Mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace kestrel::visualmesh {

    namespace {

        using Vec3 = std::array<double, 3>;

        // margin added to every cone half-angle so that rounding in acos never makes a cone miss one of its rays
        constexpr double CONE_MARGIN = 1e-6;  // rad
        // at most this many consecutive ring nodes share a lookup-tree leaf
        constexpr int32_t LEAF_SIZE = 16;

        Vec3 to_double(const std::array<float, 3>& r) {
            return {r[0], r[1], r[2]};
        }

        double dot(const Vec3& a, const Vec3& b) {
            return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        }

        double angle_between(const Vec3& a, const Vec3& b) {
            return std::acos(std::clamp(dot(a, b), -1.0, 1.0));
        }

        Vec3 normalised_or_down(const Vec3& v) {
            const double norm = std::sqrt(dot(v, v));
            if (!(norm > 1e-12)) {
                return {0.0, 0.0, -1.0};
            }
            return {v[0] / norm, v[1] / norm, v[2] / norm};
        }

        // builds the cone tree over the leaves listed in ids[lo, hi); returns the node index
        struct TreeBuilder {
            const std::vector<std::array<float, 3>>& rays;
            std::vector<std::array<int32_t, 2>>& leaves;
            std::vector<ConeNode>& nodes;
            std::vector<Vec3> leaf_sum;  // sum of rays of each leaf

            int32_t build(std::vector<int32_t>& ids, std::size_t lo, std::size_t hi) {
                const int32_t index = static_cast<int32_t>(nodes.size());
                nodes.emplace_back();
                // the axis is the mean ray of the whole subtree
                Vec3 sum{0.0, 0.0, 0.0};
                for (std::size_t i = lo; i < hi; ++i) {
                    for (int d = 0; d < 3; ++d) {
                        sum[d] += leaf_sum[ids[i]][d];
                    }
                }
                const Vec3 axis = normalised_or_down(sum);
                // the half-angle bounds every ray of the subtree about that axis (tighter than bounding the children)
                double half_angle = 0.0;
                for (std::size_t i = lo; i < hi; ++i) {
                    const auto [begin, end] = leaves[ids[i]];
                    for (int32_t r = begin; r < end; ++r) {
                        half_angle = std::max(half_angle, angle_between(axis, to_double(rays[r])));
                    }
                }
                nodes[index].axis       = axis;
                nodes[index].half_angle = half_angle + CONE_MARGIN;
                if (hi - lo == 1) {
                    nodes[index].leaf = ids[lo];
                    return index;
                }
                // split at the median of the leaf axes along the coordinate with the largest spread
                Vec3 lower{1e9, 1e9, 1e9};
                Vec3 upper{-1e9, -1e9, -1e9};
                for (std::size_t i = lo; i < hi; ++i) {
                    const Vec3 a = normalised_or_down(leaf_sum[ids[i]]);
                    for (int d = 0; d < 3; ++d) {
                        lower[d] = std::min(lower[d], a[d]);
                        upper[d] = std::max(upper[d], a[d]);
                    }
                }
                int dim = 0;
                for (int d = 1; d < 3; ++d) {
                    if (upper[d] - lower[d] > upper[dim] - lower[dim]) {
                        dim = d;
                    }
                }
                const std::size_t mid = lo + (hi - lo) / 2;
                std::nth_element(ids.begin() + static_cast<std::ptrdiff_t>(lo),
                                 ids.begin() + static_cast<std::ptrdiff_t>(mid),
                                 ids.begin() + static_cast<std::ptrdiff_t>(hi),
                                 [&](int32_t a, int32_t b) {
                                     const double va = normalised_or_down(leaf_sum[a])[dim];
                                     const double vb = normalised_or_down(leaf_sum[b])[dim];
                                     return va < vb || (va == vb && a < b);
                                 });
                const int32_t left       = build(ids, lo, mid);
                const int32_t right      = build(ids, mid, hi);
                nodes[index].children[0] = left;
                nodes[index].children[1] = right;
                return index;
            }
        };

        void check_params(const MeshParams& p) {
            if (std::string error = p.shape.validate(p.height); !error.empty()) {
                throw std::invalid_argument("Mesh: " + error);
            }
            if (!(p.k > 0.0) || !std::isfinite(p.k)) {
                throw std::invalid_argument("Mesh: k (samples per object) must be positive, got " +
                                            std::to_string(p.k));
            }
            if (!(p.max_distance > 0.0) || !std::isfinite(p.max_distance)) {
                throw std::invalid_argument("Mesh: max_distance must be positive, got " +
                                            std::to_string(p.max_distance));
            }
        }

    }  // namespace

    Mesh::Mesh(const MeshParams& params) : params_(params) {
        check_params(params_);
        const Shape& shape = params_.shape;
        const double h     = params_.height;
        const double k     = params_.k;

        // rings: the origin, then one ring per 1/k object jumps while the ground range h tan(phi) is below D
        rings_.push_back(Ring{0, 1, 0.0, 0.0});
        int32_t total = 1;
        for (int i = 1;; ++i) {
            const double n   = i / k;
            const double phi = shape.phi(n, h);
            if (!(h * std::tan(phi) < params_.max_distance)) {
                break;
            }
            const double s      = k * 2.0 * std::numbers::pi / shape.delta_theta(n, h);
            const int32_t count = static_cast<int32_t>(std::ceil(s));
            rings_.push_back(Ring{total, count, n, phi});
            total += count;
            if (total > 50'000'000) {
                throw std::invalid_argument("Mesh: more than 50 million nodes; lower k or max_distance");
            }
        }

        // rays, computed in double and stored in float
        rays_.reserve(static_cast<std::size_t>(total));
        rays_.push_back({0.0F, 0.0F, -1.0F});
        for (std::size_t r = 1; r < rings_.size(); ++r) {
            const Ring& ring = rings_[r];
            const double sp  = std::sin(ring.phi);
            const double cp  = std::cos(ring.phi);
            for (int32_t j = 0; j < ring.size; ++j) {
                const double theta = 2.0 * std::numbers::pi * j / ring.size;
                rays_.push_back({static_cast<float>(std::cos(theta) * sp),
                                 static_cast<float>(std::sin(theta) * sp),
                                 static_cast<float>(-cp)});
            }
        }

        // neighbours in named slots, with integer arithmetic so floor(j q / c) is exact
        const int slots_per_node = slots();
        const bool ring6         = params_.model == MeshModel::RING6;
        neighbours_.assign(static_cast<std::size_t>(total) * slots_per_node, total);
        if (rings_.size() > 1) {
            const Ring& first = rings_[1];
            for (int s = 0; s < slots_per_node; ++s) {
                neighbours_[s] = first.begin + static_cast<int32_t>((int64_t{s} * first.size) / slots_per_node);
            }
        }
        for (std::size_t r = 1; r < rings_.size(); ++r) {
            const Ring& ring = rings_[r];
            const Ring& prev = rings_[r - 1];
            const Ring* next = r + 1 < rings_.size() ? &rings_[r + 1] : nullptr;
            const int64_t c  = ring.size;
            for (int32_t j = 0; j < ring.size; ++j) {
                int32_t* nb         = &neighbours_[static_cast<std::size_t>(ring.begin + j) * slots_per_node];
                const int32_t left  = ring.begin + static_cast<int32_t>((j + c - 1) % c);
                const int32_t right = ring.begin + static_cast<int32_t>((j + 1) % c);
                if (ring6) {
                    nb[LEFT]  = left;
                    nb[RIGHT] = right;
                    if (next != nullptr) {
                        const int64_t q  = next->size;
                        const int64_t fq = (j * q) / c;
                        nb[FAR_LEFT]     = next->begin + static_cast<int32_t>(fq % q);
                        nb[FAR_RIGHT]    = next->begin + static_cast<int32_t>((fq + 1) % q);
                    }
                    const int64_t p  = prev.size;
                    const int64_t fp = (j * p) / c;
                    nb[NEAR_LEFT]    = prev.begin + static_cast<int32_t>(fp % p);
                    nb[NEAR_RIGHT]   = prev.begin + static_cast<int32_t>((fp + 1) % p);
                } else {
                    nb[LEFT4]  = left;
                    nb[RIGHT4] = right;
                    if (next != nullptr) {
                        const int64_t q = next->size;
                        nb[FAR4]        = next->begin + static_cast<int32_t>(((2 * int64_t{j} * q + c) / (2 * c)) % q);
                    }
                    const int64_t p = prev.size;
                    nb[NEAR4]       = prev.begin + static_cast<int32_t>(((2 * int64_t{j} * p + c) / (2 * c)) % p);
                }
            }
        }

        // lookup tree: leaves are arcs of at most LEAF_SIZE consecutive nodes of one ring
        for (const Ring& ring : rings_) {
            const int32_t chunks = (ring.size + LEAF_SIZE - 1) / LEAF_SIZE;
            for (int32_t ch = 0; ch < chunks; ++ch) {
                const int32_t begin = ring.begin + static_cast<int32_t>((int64_t{ring.size} * ch) / chunks);
                const int32_t end   = ring.begin + static_cast<int32_t>((int64_t{ring.size} * (ch + 1)) / chunks);
                tree_.leaves.push_back({begin, end});
            }
        }
        TreeBuilder builder{rays_, tree_.leaves, tree_.nodes, {}};
        builder.leaf_sum.resize(tree_.leaves.size(), Vec3{0.0, 0.0, 0.0});
        for (std::size_t l = 0; l < tree_.leaves.size(); ++l) {
            for (int32_t r = tree_.leaves[l][0]; r < tree_.leaves[l][1]; ++r) {
                for (int d = 0; d < 3; ++d) {
                    builder.leaf_sum[l][d] += rays_[r][d];
                }
            }
        }
        std::vector<int32_t> ids(tree_.leaves.size());
        std::iota(ids.begin(), ids.end(), 0);
        tree_.nodes.reserve(2 * ids.size());
        builder.build(ids, 0, ids.size());
    }

}  // namespace kestrel::visualmesh
