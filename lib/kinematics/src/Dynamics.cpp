// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/Dynamics.hpp"

#include "kestrel/kinematics/ForwardKinematics.hpp"

namespace kestrel::kinematics {

    namespace {

        // All spatial quantities live in the base frame, so composite inertias are plain sums and no spatial
        // transforms are needed. A body's inertia about the base origin is [[Io, [h]x], [-[h]x, m 1]] with h = m c.

        Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
            Eigen::Matrix3d S;
            S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
            return S;
        }

        /// body inertias about the base origin after forward kinematics
        void body_inertias(const RobotModel& model, KinematicsData& data) {
            const auto& links = model.links();
            for (std::size_t i = 0; i < links.size(); ++i) {
                const Link& l           = links[i];
                const Eigen::Vector3d c = data.rLBb[i] + data.Rbl[i] * l.rCLl;
                data.h[i]               = l.mass * c;
                const Eigen::Matrix3d C = skew(c);
                data.Io[i].noalias()    = data.Rbl[i] * l.inertia * data.Rbl[i].transpose();
                data.Io[i].noalias() -= l.mass * (C * C);
            }
        }

        /// motion subspace of every dof as a base-frame Plücker vector (angular; linear at the base origin)
        void motion_subspaces(const RobotModel& model, KinematicsData& data) {
            const auto& links = model.links();
            for (std::size_t i = 1; i < links.size(); ++i) {
                const Link& l = links[i];
                const auto& R = data.Rbl[i];
                const auto& r = data.rLBb[i];
                switch (l.joint_type) {
                    case JointType::FIXED:
                        break;
                    case JointType::REVOLUTE:
                    case JointType::CONTINUOUS: {
                        const Eigen::Vector3d axis       = R * l.axis;
                        data.S.block<3, 1>(0, l.v_index) = axis;
                        data.S.block<3, 1>(3, l.v_index) = r.cross(axis);
                        break;
                    }
                    case JointType::PRISMATIC:
                        data.S.block<3, 1>(0, l.v_index).setZero();
                        data.S.block<3, 1>(3, l.v_index) = R * l.axis;
                        break;
                    case JointType::FLOATING:
                        for (int k = 0; k < 3; ++k) {
                            data.S.block<3, 1>(0, l.v_index + k).setZero();
                            data.S.block<3, 1>(3, l.v_index + k)     = R.col(k);
                            data.S.block<3, 1>(0, l.v_index + 3 + k) = R.col(k);
                            data.S.block<3, 1>(3, l.v_index + 3 + k) = r.cross(R.col(k));
                        }
                        break;
                }
            }
        }

        /// spatial motion cross product v x m
        Vector6d cross_motion(const Vector6d& v, const Vector6d& m) {
            Vector6d out;
            out.head<3>() = v.head<3>().cross(m.head<3>());
            out.tail<3>() = v.head<3>().cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
            return out;
        }

        /// spatial force cross product v x* f
        Vector6d cross_force(const Vector6d& v, const Vector6d& f) {
            Vector6d out;
            out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
            out.tail<3>() = v.head<3>().cross(f.tail<3>());
            return out;
        }

        /// body inertia (m, h, Io) applied to a spatial motion vector
        Vector6d apply_inertia(double m, const Eigen::Vector3d& h, const Eigen::Matrix3d& Io, const Vector6d& x) {
            Vector6d out;
            out.head<3>().noalias() = Io * x.head<3>();
            out.head<3>() += h.cross(x.tail<3>());
            out.tail<3>() = m * x.tail<3>() - h.cross(x.head<3>());
            return out;
        }

        /// RNEA given kinematics already done; acc_scale 0 drops the joint accelerations (bias forces)
        void rnea(const RobotModel& model,
                  KinematicsData& data,
                  const Eigen::Ref<const Eigen::VectorXd>& v,
                  const Eigen::Ref<const Eigen::VectorXd>* a,
                  Eigen::VectorXd& tau) {
            const auto& links = model.links();
            // forward: velocities and accelerations; gravity enters as a base acceleration of -g
            data.V[0].setZero();
            data.A[0].head<3>().setZero();
            data.A[0].tail<3>() = -data.gravity;
            for (std::size_t i = 1; i < links.size(); ++i) {
                const Link& l = links[i];
                const auto p  = static_cast<std::size_t>(l.parent);
                data.V[i]     = data.V[p];
                data.A[i]     = data.A[p];
                for (int k = 0; k < l.nv; ++k) {
                    data.V[i] += data.S.col(l.v_index + k) * v[l.v_index + k];
                }
                for (int k = 0; k < l.nv; ++k) {
                    const int d = l.v_index + k;
                    data.A[i] += cross_motion(data.V[i], data.S.col(d)) * v[d];
                    if (a != nullptr) {
                        data.A[i] += data.S.col(d) * (*a)[d];
                    }
                }
                const Vector6d Iv = apply_inertia(l.mass, data.h[i], data.Io[i], data.V[i]);
                data.f[i] = apply_inertia(l.mass, data.h[i], data.Io[i], data.A[i]) + cross_force(data.V[i], Iv);
            }
            // backward: joint torques are the projections of the subtree forces
            for (std::size_t i = links.size(); i-- > 1;) {
                const Link& l = links[i];
                for (int k = 0; k < l.nv; ++k) {
                    tau[l.v_index + k] = data.S.col(l.v_index + k).dot(data.f[i]);
                }
                data.f[static_cast<std::size_t>(l.parent)] += data.f[i];
            }
        }

        void crba(const RobotModel& model, KinematicsData& data) {
            const auto& links = model.links();
            // composite inertias, children before parents
            for (std::size_t i = 0; i < links.size(); ++i) {
                data.mc[i] = links[i].mass;
                data.hc[i] = data.h[i];
                data.Ic[i] = data.Io[i];
            }
            for (std::size_t i = links.size(); i-- > 1;) {
                const auto p = static_cast<std::size_t>(links[i].parent);
                data.mc[p] += data.mc[i];
                data.hc[p] += data.hc[i];
                data.Ic[p] += data.Ic[i];
            }
            // M(j, k) = S_j . (Ic_k S_k) for j on the path from dof k to the root
            const auto& dof_link   = model.dof_link();
            const auto& dof_parent = model.dof_parent();
            for (int k = 0; k < model.n_v(); ++k) {
                const auto i     = static_cast<std::size_t>(dof_link[static_cast<std::size_t>(k)]);
                const Vector6d F = apply_inertia(data.mc[i], data.hc[i], data.Ic[i], data.S.col(k));
                data.M(k, k)     = data.S.col(k).dot(F);
                for (int j = dof_parent[static_cast<std::size_t>(k)]; j >= 0;
                     j     = dof_parent[static_cast<std::size_t>(j)]) {
                    data.M(j, k) = data.M(k, j) = data.S.col(j).dot(F);
                }
            }
        }

        void prepare(const RobotModel& model, KinematicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
            forward_kinematics(model, data, q);
            body_inertias(model, data);
            motion_subspaces(model, data);
        }

    }  // namespace

    const Eigen::MatrixXd& mass_matrix(const RobotModel& model,
                                       KinematicsData& data,
                                       const Eigen::Ref<const Eigen::VectorXd>& q) {
        data.M.setZero();
        prepare(model, data, q);
        crba(model, data);
        return data.M;
    }

    const Eigen::VectorXd& inverse_dynamics(const RobotModel& model,
                                            KinematicsData& data,
                                            const Eigen::Ref<const Eigen::VectorXd>& q,
                                            const Eigen::Ref<const Eigen::VectorXd>& v,
                                            const Eigen::Ref<const Eigen::VectorXd>& a) {
        prepare(model, data, q);
        rnea(model, data, v, &a, data.tau);
        return data.tau;
    }

    const Eigen::VectorXd& gravity_torques(const RobotModel& model,
                                           KinematicsData& data,
                                           const Eigen::Ref<const Eigen::VectorXd>& q) {
        prepare(model, data, q);
        rnea(model, data, data.zero_v, nullptr, data.tau);
        return data.tau;
    }

    bool forward_dynamics(const RobotModel& model,
                          KinematicsData& data,
                          const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& v,
                          const Eigen::Ref<const Eigen::VectorXd>& tau) {
        // one kinematics pass serves both the bias forces and the mass matrix
        prepare(model, data, q);
        rnea(model, data, v, nullptr, data.bias);
        data.M.setZero();
        crba(model, data);
        data.ldlt.compute(data.M);
        if (data.ldlt.info() != Eigen::Success || !(data.ldlt.vectorD().minCoeff() > 0.0)) {
            data.a.setZero();
            return false;
        }
        data.a = tau - data.bias;
        data.ldlt.solveInPlace(data.a);
        return true;
    }

}  // namespace kestrel::kinematics
