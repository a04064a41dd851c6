// SPDX-License-Identifier: MIT
#pragma once

#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace kestrel::kinematics {

    /// Kind of joint connecting a link to its parent (URDF joint types).
    enum class JointType {
        FIXED,       ///< no degree of freedom
        REVOLUTE,    ///< rotation about the axis, with position limits
        CONTINUOUS,  ///< rotation about the axis, no position limits
        PRISMATIC,   ///< translation along the axis
        FLOATING,    ///< 6 DOF; q = (x, y, z, qw, qx, qy, qz) of the child in the joint origin frame,
                     ///< v = (linear velocity of the child origin, angular velocity), both in child axes
    };

    /// Joint limits as read from URDF `<limit>`; absent values are +-infinity.
    struct JointLimits {
        double lower    = -std::numeric_limits<double>::infinity();  ///< rad or m
        double upper    = std::numeric_limits<double>::infinity();   ///< rad or m
        double effort   = std::numeric_limits<double>::infinity();   ///< N m or N
        double velocity = std::numeric_limits<double>::infinity();   ///< rad/s or m/s
    };

    /// A collision box of a link (URDF `<collision>` with `<geometry><box size=.../>`).
    struct CollisionBox {
        Eigen::Matrix3d Rlb  = Eigen::Matrix3d::Identity();  ///< box axes in the link frame {l}
        Eigen::Vector3d rBLl = Eigen::Vector3d::Zero();      ///< (m) box centre in {l}
        Eigen::Vector3d size = Eigen::Vector3d::Zero();      ///< (m) full edge lengths along the box axes, >= 0
    };

    /// One link of the tree together with the joint that connects it to its parent.
    struct Link {
        std::string name;
        int parent = -1;            ///< index of the parent link; -1 for the root
        std::vector<int> children;  ///< indices of child links
        std::string joint_name;     ///< joint to the parent; empty for the root
        JointType joint_type = JointType::FIXED;
        Eigen::Matrix3d Rpj  = Eigen::Matrix3d::Identity();  ///< joint origin: rotation from joint frame to parent link
        Eigen::Vector3d rJPp = Eigen::Vector3d::Zero();      ///< joint origin: position in the parent link frame (m)
        Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();     ///< unit joint axis in the joint (= child link) frame
        int q_index          = -1;  ///< first index of this joint in q; -1 when it has no degree of freedom
        int v_index          = -1;  ///< first index of this joint in v (velocities, torques)
        int nq               = 0;   ///< number of position coordinates (0, 1 or 7)
        int nv               = 0;   ///< number of velocity coordinates (0, 1 or 6)
        JointLimits limits;
        double mass             = 0.0;                      ///< kg
        Eigen::Vector3d rCLl    = Eigen::Vector3d::Zero();  ///< centre of mass in the link frame (m)
        Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the centre of mass, link axes (kg m^2)
        int axis_code           = -1;  ///< 0/1/2: axis is +x/+y/+z, 3/4/5: -x/-y/-z, -1: general (fast FK path)
        /// collision boxes in file order; other collision shapes (cylinder, sphere, mesh) are not read
        std::vector<CollisionBox> collision_boxes;
    };

    /// Error in a robot description: the message names the file and the element.
    class ModelError : public std::runtime_error {
    public:
        using std::runtime_error::runtime_error;
    };

    /// Immutable rigid-body tree built from a URDF (see UrdfParser.hpp). Links are stored depth-first from the root
    /// (children in file order, MuJoCo's order), so a parent always comes before its children; q and v follow that
    /// order.
    class RobotModel {
    public:
        /// The tree from its links in depth-first order (parent indices set); fills children, q/v indices and
        /// axis codes. Throws ModelError naming `source` when the links do not form one tree.
        RobotModel(std::string name, std::vector<Link> links, std::string source);

        const std::string& name() const { return name_; }
        /// File or description the model came from (used in error messages).
        const std::string& source() const { return source_; }
        const std::vector<Link>& links() const { return links_; }
        const Link& link(int index) const { return links_.at(static_cast<std::size_t>(index)); }
        int n_links() const { return static_cast<int>(links_.size()); }
        /// Number of position coordinates.
        int n_q() const { return n_q_; }
        /// Number of velocity coordinates (degrees of freedom).
        int n_v() const { return n_v_; }

        /// Link index by name; nullopt when absent.
        std::optional<int> find_link(std::string_view name) const;
        /// Link index by name; throws ModelError naming the model when absent.
        int link_index(std::string_view name) const;
        /// Link whose parent joint has this name; throws ModelError when absent.
        int joint_link(std::string_view joint_name) const;
        /// Link whose parent joint has this name; nullopt when absent.
        std::optional<int> find_joint_link(std::string_view joint_name) const;
        /// First q index of a joint by name; throws ModelError when absent or when the joint has no coordinate.
        int q_index(std::string_view joint_name) const;
        /// Names of the joints with coordinates, in q order (a floating joint appears once).
        std::vector<std::string> joint_names() const;
        /// Link owning each velocity coordinate (size n_v).
        const std::vector<int>& dof_link() const { return dof_link_; }
        /// Previous velocity coordinate on the path to the root for each coordinate; -1 at the root (size n_v).
        const std::vector<int>& dof_parent() const { return dof_parent_; }

        /// Neutral configuration: zeros, identity quaternions for floating joints.
        Eigen::VectorXd neutral_configuration() const;
        /// Lower / upper position limits in q order (+-infinity where unlimited, floating joints unlimited).
        Eigen::VectorXd lower_limits() const;
        Eigen::VectorXd upper_limits() const;
        /// Sum of all link masses (kg).
        double total_mass() const { return total_mass_; }
        /// True when `ancestor` is on the path from `link` to the root (a link is its own ancestor).
        bool is_ancestor(int ancestor, int link) const;

    private:
        std::string name_;
        std::vector<Link> links_;
        std::string source_;
        int n_q_           = 0;
        int n_v_           = 0;
        double total_mass_ = 0.0;
        std::vector<int> dof_link_;
        std::vector<int> dof_parent_;
    };

}  // namespace kestrel::kinematics
