// SPDX-License-Identifier: MIT
#include "KdlModel.hpp"

#include <functional>
#include <stdexcept>

#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <urdf_parser/urdf_parser.h>

namespace kestrel::kinematics::peers {

    namespace {

        KDL::Frame to_kdl(const urdf::Pose& p) {
            return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                              KDL::Vector(p.position.x, p.position.y, p.position.z));
        }

        KDL::RigidBodyInertia to_kdl(const urdf::InertialSharedPtr& in) {
            if (!in) {
                return KDL::RigidBodyInertia::Zero();
            }
            // urdfdom gives the tensor about the centre of mass in the inertial frame; KDL shifts it to the link origin
            const KDL::Frame Hlc = to_kdl(in->origin);
            const KDL::RotationalInertia Ic(in->ixx, in->iyy, in->izz, in->ixy, in->ixz, in->iyz);
            return Hlc * KDL::RigidBodyInertia(in->mass, KDL::Vector::Zero(), Ic);
        }

    }  // namespace

    KdlModel load_kdl_model(const std::string& urdf_path) {
        const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(urdf_path);
        if (!urdf) {
            throw std::runtime_error(urdf_path + ": urdfdom could not parse the file");
        }
        KdlModel out;
        out.root = urdf->getRoot()->name;
        out.tree = KDL::Tree(out.root);
        // depth-first: each child link becomes a segment whose joint sits at the URDF joint origin
        std::function<void(const urdf::LinkConstSharedPtr&)> add = [&](const urdf::LinkConstSharedPtr& link) {
            for (const auto& child : link->child_links) {
                const auto& j          = child->parent_joint;
                const KDL::Frame Hpj   = to_kdl(j->parent_to_joint_origin_transform);
                const KDL::Vector axis = Hpj.M * KDL::Vector(j->axis.x, j->axis.y, j->axis.z);
                KDL::Joint joint;
                switch (j->type) {
                    case urdf::Joint::REVOLUTE:
                    case urdf::Joint::CONTINUOUS:
                        joint = KDL::Joint(j->name, Hpj.p, axis, KDL::Joint::RotAxis);
                        break;
                    case urdf::Joint::PRISMATIC:
                        joint = KDL::Joint(j->name, Hpj.p, axis, KDL::Joint::TransAxis);
                        break;
                    case urdf::Joint::FIXED:
                        joint = KDL::Joint(j->name, KDL::Joint::None);
                        break;
                    default:
                        throw std::runtime_error(urdf_path + ": joint '" + j->name +
                                                 "': type not supported by the peer");
                }
                const KDL::Segment segment(child->name, joint, Hpj, to_kdl(child->inertial));
                if (!out.tree.addSegment(segment, link->name)) {
                    throw std::runtime_error(urdf_path + ": KDL refused segment '" + child->name + "'");
                }
                add(child);
            }
        };
        add(urdf->getRoot());
        for (const auto& [name, element] : out.tree.getSegments()) {
            const KDL::Joint& j = element.segment.getJoint();
            if (j.getType() != KDL::Joint::None) {
                out.joint_q[j.getName()] = element.q_nr;
            }
        }
        return out;
    }

    KDL::Chain kdl_chain(const KdlModel& model, const std::string& root, const std::string& tip) {
        KDL::Chain chain;
        if (!model.tree.getChain(root, tip, chain)) {
            throw std::runtime_error("KDL: no chain from '" + root + "' to '" + tip + "'");
        }
        return chain;
    }

}  // namespace kestrel::kinematics::peers
