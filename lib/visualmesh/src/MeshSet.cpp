// SPDX-License-Identifier: MIT
#include "kestrel/visualmesh/MeshSet.hpp"

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace kestrel::visualmesh {

    MeshSet::MeshSet(const MeshSetParams& params) : params_(params) {
        if (!(params_.min_height > 0.0) || !(params_.max_height >= params_.min_height)) {
            throw std::invalid_argument("MeshSet: need 0 < min_height <= max_height, got " +
                                        std::to_string(params_.min_height) + " .. " +
                                        std::to_string(params_.max_height));
        }
        if (!(params_.max_error > 0.0)) {
            throw std::invalid_argument("MeshSet: max_error must be positive, got " +
                                        std::to_string(params_.max_error));
        }
        // the heights first (cheap), so a set that would hold too many meshes is refused before any is built
        std::set<double> heights{params_.min_height, params_.max_height};
        bisect(params_.min_height, params_.max_height, heights);
        for (const double h : heights) {
            meshes_.try_emplace(h, MeshParams{params_.shape, h, params_.k, params_.max_distance, params_.model});
        }
    }

    void MeshSet::bisect(double a, double b, std::set<double>& heights) const {
        // a midpoint mesh is needed when either end mesh, used at the midpoint, is off by more than max_error
        const double h   = 0.5 * (a + b);
        const double k   = params_.k;
        const double e_a = std::abs(k - k * params_.shape.k_ratio(a, h));
        const double e_b = std::abs(k - k * params_.shape.k_ratio(b, h));
        if (e_a > params_.max_error || e_b > params_.max_error) {
            if (heights.size() >= MAX_MESHES || !(h > a && h < b)) {
                throw std::invalid_argument("MeshSet: max_error " + std::to_string(params_.max_error) + " over " +
                                            std::to_string(params_.min_height) + " .. " +
                                            std::to_string(params_.max_height) + " m needs more than " +
                                            std::to_string(MAX_MESHES) + " meshes; raise max_error");
            }
            heights.insert(h);
            bisect(a, h, heights);
            bisect(h, b, heights);
        }
    }

    const Mesh& MeshSet::select(double h) const {
        // nearest stored height; lower_bound gives the first at or above h
        auto upper = meshes_.lower_bound(h);
        if (upper == meshes_.end()) {
            return std::prev(upper)->second;
        }
        if (upper == meshes_.begin()) {
            return upper->second;
        }
        auto lower = std::prev(upper);
        return (h - lower->first) <= (upper->first - h) ? lower->second : upper->second;
    }

    std::vector<double> MeshSet::heights() const {
        std::vector<double> out;
        out.reserve(meshes_.size());
        for (const auto& [h, mesh] : meshes_) {
            out.push_back(h);
        }
        return out;
    }

}  // namespace kestrel::visualmesh
