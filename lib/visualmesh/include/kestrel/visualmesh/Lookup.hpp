// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// On-screen lookup (reference visualmesh.md §4): for a camera pose Hoc and a lens, the mesh nodes whose rays land
/// in the field of view and on the image, their pixel coordinates and a compact neighbourhood.
///
/// Hoc maps camera coordinates {c} into the observation-plane frame {o}; only its rotation is used (its z
/// translation is the camera height, used to pick a mesh from a MeshSet). A node is on screen exactly when
/// in_fov(lens, uNCc) and on_image(lens, project(lens, uNCc)) with uNCc = Rco uNOo computed in double from the
/// float ray; the brute-force and the tree lookup apply this same test and return identical results.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "kestrel/visualmesh/Lens.hpp"
#include "kestrel/visualmesh/Mesh.hpp"

namespace kestrel::visualmesh {

    /// The on-screen part of a mesh for one frame. n = size() real points; index n is the null node.
    struct OnScreen {
        int slots = 6;                             ///< neighbour slots per point (the mesh's)
        std::vector<int32_t> indices;              ///< (n) mesh node indices, ascending
        std::vector<std::array<float, 2>> pixels;  ///< (n) continuous pixel coordinates (Lens.hpp convention)
        /// ((n + 1) x slots) local neighbour indices in the mesh's slot order. A neighbour that is off the mesh or
        /// off screen is n, the null node; the null node's own row is all n.
        std::vector<int32_t> neighbours;

        [[nodiscard]] int32_t size() const { return static_cast<int32_t>(indices.size()); }
    };

    /// Counters of the last tree lookup, for tests and benchmarks.
    struct LookupStats {
        int32_t nodes_visited   = 0;  ///< tree nodes tested
        int32_t leaves_selected = 0;  ///< leaves whose rays were projected
        int32_t rays_projected  = 0;  ///< rays projected and tested exactly
    };

    /// Reusable lookup scratch. Not thread-safe; one per thread. After the first frames it no longer allocates.
    class Lookup {
    public:
        /// Projects every node of the mesh: the obviously right reference.
        void brute_force(const Mesh& mesh, const Eigen::Matrix4d& Hoc, const Lens& lens, OnScreen& out);
        /// Culls off-screen leaves with the mesh's bounding-cone tree, then applies the same exact per-ray test.
        void lookup(const Mesh& mesh, const Eigen::Matrix4d& Hoc, const Lens& lens, OnScreen& out);

        [[nodiscard]] const LookupStats& stats() const { return stats_; }
        /// Leaf flags of the last tree lookup (1 = projected), indexed like mesh.tree().leaves.
        [[nodiscard]] const std::vector<uint8_t>& selected_leaves() const { return leaf_selected_; }

    private:
        void finish(const Mesh& mesh, OnScreen& out);

        std::vector<int32_t> global_to_local_;
        std::vector<uint8_t> leaf_selected_;
        std::vector<int32_t> stack_;
        LookupStats stats_;
    };

}  // namespace kestrel::visualmesh
