// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// One Visual Mesh: a graph of unit rays in the observation-plane frame {o} (z up, plane z = 0, camera at height h
/// above it) that samples any target object on the plane with about k rays across its diameter, whatever its
/// distance (reference visualmesh.md §2.4). Built in double precision, stored in float.
///
/// Node 0 is the ray straight down (0, 0, -1). Rings of increasing inclination follow; within a ring nodes go
/// counter-clockwise seen from above (increasing azimuth theta about +z). Every node stores its neighbours in named
/// slots (Slot for Ring6, Slot4 for Ring4); a neighbour that does not exist is the sentinel size(), "off mesh".

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "kestrel/visualmesh/Shape.hpp"

namespace kestrel::visualmesh {

    /// How nodes are laid out and connected.
    enum class MeshModel {
        RING6,  ///< rings at n = i/k, 6 neighbours in a hexagon (the NUbots model)
        RING4,  ///< the same rings, 4 neighbours in a "+"
    };

    /// Neighbour slots of a Ring6 mesh, clockwise seen from above. "Left" is the smaller azimuth theta, "far" the
    /// next (larger inclination) ring, "near" the previous (closer) ring.
    enum Slot : int {
        LEFT       = 0,  ///< previous node on the same ring
        FAR_LEFT   = 1,  ///< next ring, at or before this node's azimuth
        FAR_RIGHT  = 2,  ///< next ring, after FAR_LEFT
        RIGHT      = 3,  ///< next node on the same ring
        NEAR_RIGHT = 4,  ///< previous ring, after NEAR_LEFT
        NEAR_LEFT  = 5,  ///< previous ring, at or before this node's azimuth
    };

    /// Neighbour slots of a Ring4 mesh.
    enum Slot4 : int {
        LEFT4  = 0,  ///< previous node on the same ring
        FAR4   = 1,  ///< nearest node (rounded) on the next ring
        RIGHT4 = 2,  ///< next node on the same ring
        NEAR4  = 3,  ///< nearest node (rounded) on the previous ring
    };

    /// Number of neighbour slots of a mesh model.
    constexpr int slot_count(MeshModel model) {
        return model == MeshModel::RING6 ? 6 : 4;
    }

    /// One ring of the mesh; ring 0 is the single origin node.
    struct Ring {
        int32_t begin = 0;  ///< index of the first node
        int32_t size  = 0;  ///< number of nodes
        double n      = 0;  ///< object jumps from the origin (i / k)
        double phi    = 0;  ///< inclination from straight down (rad)
    };

    /// A bounding cone over a set of mesh rays, a node of the lookup tree.
    struct ConeNode {
        std::array<double, 3> axis{0.0, 0.0, -1.0};  ///< unit axis in {o}
        double half_angle = 0.0;                     ///< rad, slightly inflated so containment is conservative
        int32_t children[2]{-1, -1};                 ///< child nodes; -1 for a leaf
        int32_t leaf = -1;                           ///< leaf id for a leaf, -1 otherwise
    };

    /// Bounding-cone tree over blocks of consecutive nodes (arcs of one ring): culls off-screen blocks per frame.
    struct LookupTree {
        std::vector<ConeNode> nodes;                 ///< nodes[0] is the root
        std::vector<std::array<int32_t, 2>> leaves;  ///< [begin, end) node ranges, ascending, covering the mesh
    };

    /// Parameters of one mesh.
    struct MeshParams {
        Shape shape;                ///< target object
        double height       = 0.0;  ///< camera height h (m)
        double k            = 0.0;  ///< samples across one object ("intersections")
        double max_distance = 0.0;  ///< ground range D (m) at which rings stop
        MeshModel model     = MeshModel::RING6;
    };

    /// One mesh, immutable after construction. Move-only: meshes are large and are never copied.
    class Mesh {
    public:
        /// Builds the mesh; throws std::invalid_argument naming the bad parameter.
        explicit Mesh(const MeshParams& params);
        Mesh(const Mesh&)            = delete;
        Mesh& operator=(const Mesh&) = delete;
        Mesh(Mesh&&)                 = default;
        Mesh& operator=(Mesh&&)      = default;
        ~Mesh()                      = default;

        /// Number of nodes N; also the off-mesh sentinel index.
        [[nodiscard]] int32_t size() const { return static_cast<int32_t>(rays_.size()); }
        /// Neighbour slots per node (6 or 4).
        [[nodiscard]] int slots() const { return slot_count(params_.model); }
        /// Unit rays uNOo (N), float.
        [[nodiscard]] const std::vector<std::array<float, 3>>& rays() const { return rays_; }
        /// Neighbour indices of node i, slots() entries in slot order, each in [0, N].
        [[nodiscard]] std::span<const int32_t> neighbours(int32_t i) const {
            return {neighbours_.data() + static_cast<std::size_t>(i) * slots(), static_cast<std::size_t>(slots())};
        }
        /// All neighbour indices, N x slots() row-major.
        [[nodiscard]] const std::vector<int32_t>& neighbour_table() const { return neighbours_; }
        /// Rings in order of inclination.
        [[nodiscard]] const std::vector<Ring>& rings() const { return rings_; }
        [[nodiscard]] const MeshParams& params() const { return params_; }
        [[nodiscard]] const LookupTree& tree() const { return tree_; }

    private:
        MeshParams params_;
        std::vector<std::array<float, 3>> rays_;
        std::vector<int32_t> neighbours_;
        std::vector<Ring> rings_;
        LookupTree tree_;
    };

}  // namespace kestrel::visualmesh
