// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

namespace kestrel::sim {

    /// A collision box of a URDF link.
    struct UrdfBox {
        Eigen::Isometry3d Hlb;  ///< box centre and axes in the link frame {l}
        Eigen::Vector3d size;   ///< (m) full edge lengths along the box axes
    };

    /// A URDF link: mass properties and collision boxes (meshes are not used by the simulator).
    struct UrdfLink {
        std::string name;
        double mass             = 0.0;                      ///< kg
        Eigen::Vector3d rCLl    = Eigen::Vector3d::Zero();  ///< (m) centre of mass in {l}
        Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< (kg m^2) about the centre of mass, {l} axes
        std::vector<UrdfBox> boxes;
    };

    /// A URDF joint. Revolute and continuous joints become hinges; fixed joints weld the child to the parent.
    enum class UrdfJointType { REVOLUTE, CONTINUOUS, FIXED };

    struct UrdfJoint {
        std::string name;
        UrdfJointType type = UrdfJointType::FIXED;
        std::string parent;
        std::string child;
        Eigen::Isometry3d Hpc = Eigen::Isometry3d::Identity();  ///< child frame in the parent link frame
        Eigen::Vector3d axis  = Eigen::Vector3d::UnitZ();       ///< unit axis in the child frame
        bool limited          = false;                          ///< both lower and upper were given
        double lower          = 0.0;                            ///< rad
        double upper          = 0.0;                            ///< rad
    };

    /// A robot's kinematic tree as read from URDF.
    struct Urdf {
        std::string name;
        std::string source;  ///< the file (or label) it was read from, for error messages
        std::string root;    ///< the link that is no joint's child
        std::vector<UrdfLink> links;
        std::vector<UrdfJoint> joints;

        const UrdfLink* link(std::string_view name) const;
        const UrdfJoint* joint(std::string_view name) const;
        /// The joint whose child is `link`, or nullptr for the root.
        const UrdfJoint* parent_joint(std::string_view link) const;
    };

    /// Parses URDF text; `source` names it in errors. Throws sim::Error naming the source, the element and the
    /// cause (malformed XML, a joint naming an unknown link, no single root, a negative mass, ...).
    Urdf parse_urdf(std::string_view xml, const std::string& source);
    /// Reads and parses a URDF file; a missing or unreadable file is a sim::Error naming the path.
    Urdf load_urdf(const std::filesystem::path& file);

}  // namespace kestrel::sim
