// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// Meshes for a range of camera heights (reference visualmesh.md §2.6): meshes at the two ends plus bisection
/// midpoints until using the nearest stored mesh at any height in the range changes the samples per object by at most
/// max_error. Meshes are owned here, built once, and handed out by const reference; they are never copied.

#include <map>
#include <set>
#include <vector>

#include "kestrel/visualmesh/Mesh.hpp"

namespace kestrel::visualmesh {

    /// Parameters of a multi-height mesh set.
    struct MeshSetParams {
        Shape shape;
        double min_height   = 0.0;  ///< m
        double max_height   = 0.0;  ///< m
        double k            = 0.0;  ///< samples across one object
        double max_error    = 0.0;  ///< allowed |k - k K(h_mesh, h)| for the selected mesh
        double max_distance = 0.0;  ///< m
        MeshModel model     = MeshModel::RING6;
    };

    /// The most meshes one set holds: a tighter max_error over a wider height range is an error, not unbounded memory.
    inline constexpr std::size_t MAX_MESHES = 256;

    /// The set of meshes, ordered by height.
    class MeshSet {
    public:
        /// Builds every mesh; throws std::invalid_argument naming the bad parameter.
        explicit MeshSet(const MeshSetParams& params);

        /// The mesh whose height is nearest to h; the end meshes outside the range.
        [[nodiscard]] const Mesh& select(double h) const;
        /// Heights of the stored meshes, ascending.
        [[nodiscard]] std::vector<double> heights() const;
        [[nodiscard]] std::size_t size() const { return meshes_.size(); }
        [[nodiscard]] const MeshSetParams& params() const { return params_; }

    private:
        void bisect(double a, double b, std::set<double>& heights) const;

        MeshSetParams params_;
        std::map<double, Mesh> meshes_;
    };

}  // namespace kestrel::visualmesh
