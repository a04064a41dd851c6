// SPDX-License-Identifier: MIT
// Our kinematics and dynamics against Orocos KDL, with urdfdom as an independent URDF parser.
#include "KdlModel.hpp"

#include <gtest/gtest.h>
#include <kdl/chaindynparam.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl/treejnttojacsolver.hpp>

#include "TestSupport.hpp"
#include "kestrel/kinematics/Dynamics.hpp"
#include "kestrel/kinematics/ForwardKinematics.hpp"

namespace kestrel::kinematics {
    namespace {

        constexpr int SAMPLES = 1000;
        constexpr double TOL  = 1e-9;

        struct Fixture {
            RobotModel model = test::nugus();
            KinematicsData data{model};
            peers::KdlModel kdl = peers::load_kdl_model(nugus::robot_files().urdf.string());
            std::vector<unsigned int> kq;  ///< KDL q index of each of our q entries

            Fixture() {
                for (const Link& l : model.links()) {
                    if (l.nq == 1) {
                        kq.resize(static_cast<std::size_t>(model.n_q()));
                        kq[static_cast<std::size_t>(l.q_index)] = kdl.joint_q.at(l.joint_name);
                    }
                }
            }

            KDL::JntArray to_kdl(const Eigen::VectorXd& x) const {
                KDL::JntArray out(kdl.tree.getNrOfJoints());
                for (Eigen::Index i = 0; i < x.size(); ++i) {
                    out(kq[static_cast<std::size_t>(i)]) = x[i];
                }
                return out;
            }
        };

        TEST(KdlComparison, SameTree) {
            Fixture f;
            EXPECT_EQ(f.kdl.tree.getNrOfJoints(), static_cast<unsigned int>(f.model.n_q()));
            EXPECT_EQ(f.kdl.tree.getNrOfSegments() + 1, static_cast<unsigned int>(f.model.n_links()));
            EXPECT_EQ(f.kdl.root, f.model.link(0).name);
        }

        TEST(KdlComparison, LinkPosesAndJacobians) {
            Fixture f;
            KDL::TreeFkSolverPos_recursive fk(f.kdl.tree);
            KDL::TreeJntToJacSolver jac(f.kdl.tree);
            std::mt19937 rng(42);
            const int nv = f.model.n_v();
            Jacobian J(6, nv);
            KDL::Jacobian Jk(f.kdl.tree.getNrOfJoints());
            double worst_pose = 0.0, worst_jac = 0.0;
            const std::vector<std::string> jac_links = {
                "left_foot_base", "right_foot_base", "left_camera", "left_lower_arm", "right_lower_arm", "head"};
            for (int s = 0; s < SAMPLES; ++s) {
                const Eigen::VectorXd q = test::random_configuration(f.model, rng);
                const KDL::JntArray qk  = f.to_kdl(q);
                forward_kinematics(f.model, f.data, q);
                for (int i = 1; i < f.model.n_links(); ++i) {
                    KDL::Frame F;
                    ASSERT_GE(fk.JntToCart(qk, F, f.model.link(i).name), 0);
                    const Eigen::Isometry3d H = link_pose(f.data, i);
                    for (int r = 0; r < 3; ++r) {
                        worst_pose = std::max(worst_pose, std::abs(H.translation()[r] - F.p(r)));
                        for (int c = 0; c < 3; ++c) {
                            worst_pose = std::max(worst_pose, std::abs(H.linear()(r, c) - F.M(r, c)));
                        }
                    }
                }
                for (const auto& name : jac_links) {
                    ASSERT_GE(jac.JntToJac(qk, Jk, name), 0);
                    jacobian(f.model, f.data, f.model.link_index(name), J);
                    for (int c = 0; c < nv; ++c) {
                        for (int r = 0; r < 6; ++r) {
                            worst_jac = std::max(worst_jac,
                                                 std::abs(J(r, c) - Jk(static_cast<unsigned int>(r),
                                                                       f.kq[static_cast<std::size_t>(c)])));
                        }
                    }
                }
            }
            std::printf(
                "KDL: worst link pose difference %.3g, worst Jacobian difference %.3g\n", worst_pose, worst_jac);
            EXPECT_LT(worst_pose, TOL);
            EXPECT_LT(worst_jac, TOL);
        }

        TEST(KdlComparison, InverseDynamicsMassMatrixAndGravity) {
            Fixture f;
            const KDL::Vector gravity(0.0, 0.0, -9.81);
            KDL::TreeIdSolver_RNE rne(f.kdl.tree, gravity);
            // KDL has mass matrices for chains only: each limb is a chain from the torso with nothing else below it
            struct Limb {
                std::unique_ptr<KDL::Chain> chain;  ///< ChainDynParam keeps a reference: the chain must not move
                std::unique_ptr<KDL::ChainDynParam> dyn;
                std::vector<int> v;  ///< our v index of each chain joint
            };
            std::vector<Limb> limbs;
            for (const char* tip :
                 {"left_foot_base", "right_foot_base", "left_camera", "left_lower_arm", "right_lower_arm"}) {
                Limb limb;
                limb.chain = std::make_unique<KDL::Chain>(peers::kdl_chain(f.kdl, "torso", tip));
                limb.dyn   = std::make_unique<KDL::ChainDynParam>(*limb.chain, gravity);
                for (const auto& seg : limb.chain->segments) {
                    if (seg.getJoint().getType() != KDL::Joint::None) {
                        limb.v.push_back(f.model.link(f.model.joint_link(seg.getJoint().getName())).v_index);
                    }
                }
                limbs.push_back(std::move(limb));
            }
            std::mt19937 rng(99);
            const int nv = f.model.n_v();
            KDL::JntArray tau_k(f.kdl.tree.getNrOfJoints());
            double worst_tau = 0.0, worst_M = 0.0, worst_g = 0.0;
            for (int s = 0; s < SAMPLES; ++s) {
                const Eigen::VectorXd q = test::random_configuration(f.model, rng);
                const Eigen::VectorXd v = test::random_vector(nv, rng, 2.0);
                const Eigen::VectorXd a = test::random_vector(nv, rng, 5.0);
                ASSERT_GE(rne.CartToJnt(f.to_kdl(q), f.to_kdl(v), f.to_kdl(a), KDL::WrenchMap(), tau_k), 0);
                const Eigen::VectorXd& tau = inverse_dynamics(f.model, f.data, q, v, a);
                for (int i = 0; i < nv; ++i) {
                    worst_tau = std::max(worst_tau, std::abs(tau[i] - tau_k(f.kq[static_cast<std::size_t>(i)])));
                }
                const Eigen::MatrixXd M = mass_matrix(f.model, f.data, q);
                const Eigen::VectorXd g = gravity_torques(f.model, f.data, q);
                for (auto& limb : limbs) {
                    const auto n = static_cast<unsigned int>(limb.v.size());
                    KDL::JntArray ql(n);
                    for (unsigned int k = 0; k < n; ++k) {
                        ql(k) = q[limb.v[k]];
                    }
                    KDL::JntSpaceInertiaMatrix Mk(n);
                    KDL::JntArray gk(n);
                    ASSERT_GE(limb.dyn->JntToMass(ql, Mk), 0);
                    ASSERT_GE(limb.dyn->JntToGravity(ql, gk), 0);
                    for (unsigned int r = 0; r < n; ++r) {
                        worst_g = std::max(worst_g, std::abs(g[limb.v[r]] - gk(r)));
                        for (unsigned int c = 0; c < n; ++c) {
                            worst_M = std::max(worst_M, std::abs(M(limb.v[r], limb.v[c]) - Mk(r, c)));
                        }
                    }
                }
            }
            std::printf("KDL: worst RNEA %.3g N m, mass matrix %.3g, gravity %.3g\n", worst_tau, worst_M, worst_g);
            EXPECT_LT(worst_tau, TOL);
            EXPECT_LT(worst_M, TOL);
            EXPECT_LT(worst_g, TOL);
        }

    }  // namespace
}  // namespace kestrel::kinematics
