// SPDX-License-Identifier: MIT
// Our kinematics and dynamics against MuJoCo 2.2.2 loading the same URDF (an implementation nobody here wrote).
#include "MujocoModel.hpp"

#include <gtest/gtest.h>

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
            peers::MujocoModel mj = peers::load_mujoco_model(nugus::robot_files().urdf.string());
            std::vector<int> body;  ///< MuJoCo body of each of our links
            std::vector<int> qpos;  ///< MuJoCo qpos address of each of our q entries
            std::vector<int> dof;   ///< MuJoCo dof address of each of our v entries

            Fixture() {
                // self-contacts of the collision boxes do not matter here and would fill the contact buffer
                mj.model->opt.disableflags |= mjDSBL_CONTACT;
                for (const Link& l : model.links()) {
                    body.push_back(mj.body(l.name));
                }
                qpos.assign(static_cast<std::size_t>(model.n_q()), -1);
                dof.assign(static_cast<std::size_t>(model.n_v()), -1);
                for (const Link& l : model.links()) {
                    if (l.nq == 1) {
                        qpos[static_cast<std::size_t>(l.q_index)] = mj.qpos(l.joint_name);
                        dof[static_cast<std::size_t>(l.v_index)]  = mj.dof(l.joint_name);
                    }
                }
            }

            void set(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
                for (int i = 0; i < model.n_q(); ++i) {
                    mj.data->qpos[qpos[static_cast<std::size_t>(i)]] = q[i];
                }
                for (int i = 0; i < model.n_v(); ++i) {
                    mj.data->qvel[dof[static_cast<std::size_t>(i)]] = v[i];
                    mj.data->qacc[dof[static_cast<std::size_t>(i)]] = a[i];
                }
            }
        };

        /// Our model with each link inertia replaced by the tensor MuJoCo holds after compiling (principal moments
        /// and axes from its own eigen-decomposition, which is accurate to about 1e-6 relative). Dynamics are
        /// compared on exactly the same inputs; the decomposition error itself is checked in SameModel.
        RobotModel with_mujoco_inertias(const RobotModel& model, const peers::MujocoModel& mj) {
            std::vector<Link> links = model.links();
            for (Link& l : links) {
                const int b = mj.body(l.name);
                const Eigen::Quaterniond iquat(mj.model->body_iquat[4 * b],
                                               mj.model->body_iquat[4 * b + 1],
                                               mj.model->body_iquat[4 * b + 2],
                                               mj.model->body_iquat[4 * b + 3]);
                const Eigen::Map<const Eigen::Vector3d> principal(mj.model->body_inertia + 3 * b);
                const Eigen::Matrix3d R = iquat.normalized().toRotationMatrix();
                l.inertia               = R * principal.asDiagonal() * R.transpose();
            }
            return RobotModel(model.name(), std::move(links), model.source() + " (MuJoCo inertias)");
        }

        TEST(MujocoComparison, SameModel) {
            Fixture f;
            EXPECT_EQ(f.mj.model->nq, f.model.n_q());
            EXPECT_EQ(f.mj.model->nv, f.model.n_v());
            double mj_mass = 0.0;
            for (int b = 0; b < f.mj.model->nbody; ++b) {
                mj_mass += f.mj.model->body_mass[b];
            }
            EXPECT_NEAR(f.model.total_mass(), mj_mass, 1e-12);
            // the same inertias up to MuJoCo's principal-axis decomposition
            const RobotModel mjm = with_mujoco_inertias(f.model, f.mj);
            for (int i = 0; i < f.model.n_links(); ++i) {
                const Link& ours = f.model.link(i);
                EXPECT_LE((mjm.link(i).inertia - ours.inertia).norm(), 1e-5 * ours.inertia.norm() + 1e-15) << ours.name;
                if (ours.mass > 0.0) {
                    const int b = f.mj.body(ours.name);
                    EXPECT_NEAR(f.mj.model->body_mass[b], ours.mass, 1e-15) << ours.name;
                    const Eigen::Map<const Eigen::Vector3d> ipos(f.mj.model->body_ipos + 3 * b);
                    EXPECT_LT((ipos - ours.rCLl).norm(), 1e-15) << ours.name;
                }
            }
        }

        TEST(MujocoComparison, BodyPosesAndBodyAndPointJacobians) {
            Fixture f;
            std::mt19937 rng(20261212);
            const int nv = f.model.n_v();
            Jacobian J(6, nv);
            std::vector<double> jacp(3 * static_cast<std::size_t>(nv)), jacr(3 * static_cast<std::size_t>(nv));
            double worst_pos = 0.0, worst_rot = 0.0, worst_jac = 0.0;
            // our 6 x nv Jacobian against MuJoCo's row-major 3 x nv jacp / jacr in its dof order
            const auto compare =
                [&](const Jacobian& Jo, const std::vector<double>& p, const std::vector<double>& r, double& worst) {
                    for (int c = 0; c < nv; ++c) {
                        const int d = f.dof[static_cast<std::size_t>(c)];
                        for (int k = 0; k < 3; ++k) {
                            worst = std::max(worst, std::abs(Jo(k, c) - p[static_cast<std::size_t>(k * nv + d)]));
                            worst = std::max(worst, std::abs(Jo(3 + k, c) - r[static_cast<std::size_t>(k * nv + d)]));
                        }
                    }
                };
            for (int s = 0; s < SAMPLES; ++s) {
                const Eigen::VectorXd q = test::random_configuration(f.model, rng);
                f.set(q, Eigen::VectorXd::Zero(nv), Eigen::VectorXd::Zero(nv));
                mj_kinematics(f.mj.model.get(), f.mj.data.get());
                mj_comPos(f.mj.model.get(), f.mj.data.get());
                forward_kinematics(f.model, f.data, q);
                for (int i = 0; i < f.model.n_links(); ++i) {
                    const int b = f.body[static_cast<std::size_t>(i)];
                    const Eigen::Map<const Eigen::Vector3d> xpos(f.mj.data->xpos + 3 * b);
                    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> xmat(f.mj.data->xmat + 9 * b);
                    worst_pos = std::max(worst_pos, (f.data.rLBb[static_cast<std::size_t>(i)] - xpos).norm());
                    worst_rot = std::max(worst_rot, (f.data.Rbl[static_cast<std::size_t>(i)] - xmat).norm());
                    // body-origin Jacobian (MuJoCo's jacBody): the same columns as our geometric Jacobian
                    jacobian(f.model, f.data, i, J);
                    mj_jacBody(f.mj.model.get(), f.mj.data.get(), jacp.data(), jacr.data(), b);
                    compare(J, jacp, jacr, worst_jac);
                    // a site-like point fixed in the link (e.g. a sole corner): mj_jac at that world point
                    const Eigen::Vector3d rPLl(0.105, -0.06, 0.01);
                    jacobian(f.model, f.data, i, J, rPLl);
                    const Eigen::Vector3d rPBb =
                        f.data.rLBb[static_cast<std::size_t>(i)] + f.data.Rbl[static_cast<std::size_t>(i)] * rPLl;
                    mj_jac(f.mj.model.get(), f.mj.data.get(), jacp.data(), jacr.data(), rPBb.data(), b);
                    compare(J, jacp, jacr, worst_jac);
                }
            }
            std::printf(
                "MuJoCo: worst body position %.3g m, rotation %.3g, Jacobian %.3g\n", worst_pos, worst_rot, worst_jac);
            EXPECT_LT(worst_pos, TOL);
            EXPECT_LT(worst_rot, TOL);
            EXPECT_LT(worst_jac, TOL);
        }

        TEST(MujocoComparison, CentreOfMassMassMatrixAndInverseDynamics) {
            Fixture f;
            const RobotModel model = with_mujoco_inertias(f.model, f.mj);
            KinematicsData data(model);
            std::mt19937 rng(7);
            const int nv = f.model.n_v();
            std::vector<double> fullM(static_cast<std::size_t>(nv * nv));
            std::vector<double> rne(static_cast<std::size_t>(nv));
            double worst_com = 0.0, worst_M = 0.0, worst_tau = 0.0;
            for (int s = 0; s < SAMPLES; ++s) {
                const Eigen::VectorXd q = test::random_configuration(f.model, rng);
                const Eigen::VectorXd v = test::random_vector(nv, rng, 2.0);
                const Eigen::VectorXd a = test::random_vector(nv, rng, 5.0);
                f.set(q, v, a);
                mj_forward(f.mj.model.get(), f.mj.data.get());
                // mj_forward overwrites qacc with the forward-dynamics result; mj_rne reads it
                for (int i = 0; i < nv; ++i) {
                    f.mj.data->qacc[f.dof[static_cast<std::size_t>(i)]] = a[i];
                }
                // MuJoCo's world body is welded to our root, so subtree_com of body 1 (torso) is the whole robot
                forward_kinematics(f.model, f.data, q);
                const Eigen::Map<const Eigen::Vector3d> com(f.mj.data->subtree_com + 3 * f.body[0]);
                worst_com = std::max(worst_com, (centre_of_mass(f.model, f.data) - com).norm());

                mj_fullM(f.mj.model.get(), fullM.data(), f.mj.data->qM);
                const Eigen::MatrixXd& M = mass_matrix(model, data, q);
                for (int r = 0; r < nv; ++r) {
                    for (int c = 0; c < nv; ++c) {
                        const double ref = fullM[static_cast<std::size_t>(f.dof[static_cast<std::size_t>(r)] * nv +
                                                                          f.dof[static_cast<std::size_t>(c)])];
                        worst_M          = std::max(worst_M, std::abs(M(r, c) - ref));
                    }
                }
                mj_rne(f.mj.model.get(), f.mj.data.get(), 1, rne.data());
                const Eigen::VectorXd& tau = inverse_dynamics(model, data, q, v, a);
                for (int r = 0; r < nv; ++r) {
                    worst_tau =
                        std::max(worst_tau,
                                 std::abs(tau[r] - rne[static_cast<std::size_t>(f.dof[static_cast<std::size_t>(r)])]));
                }
            }
            std::printf("MuJoCo: worst CoM %.3g m, mass matrix %.3g, RNEA %.3g N m\n", worst_com, worst_M, worst_tau);
            EXPECT_LT(worst_com, TOL);
            EXPECT_LT(worst_M, TOL);
            EXPECT_LT(worst_tau, TOL);
        }

    }  // namespace
}  // namespace kestrel::kinematics
