// SPDX-License-Identifier: MIT
#pragma once

// Test and benchmark helper: the robot as an Orocos KDL tree, built from urdfdom's independent URDF parse
// (kdl_parser is not packaged for non-ROS use on Debian 12). Not part of the product.

#include <map>
#include <string>

#include <kdl/chain.hpp>
#include <kdl/tree.hpp>

namespace kestrel::kinematics::peers {

    struct KdlModel {
        KDL::Tree tree;
        /// joint name -> q index in KDL's tree numbering
        std::map<std::string, unsigned int> joint_q;
        /// root link name
        std::string root;
    };

    /// Parse a URDF file with urdfdom and build the KDL tree (revolute, continuous, prismatic and fixed joints).
    /// Throws std::runtime_error on failure.
    KdlModel load_kdl_model(const std::string& urdf_path);

    /// Chain from `root` to `tip` of the tree; throws when absent.
    KDL::Chain kdl_chain(const KdlModel& model, const std::string& root, const std::string& tip);

}  // namespace kestrel::kinematics::peers
