// SPDX-License-Identifier: MIT
// ./b bench kinematics: ours, KDL's and MuJoCo's FK, Jacobian, leg IK, RNEA and CRBA on the same NUgus URDF,
// in one run, with the ratios printed at the end.
#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include <benchmark/benchmark.h>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>

#include "KdlModel.hpp"
#include "MujocoModel.hpp"
#include "kestrel/kinematics/Dynamics.hpp"
#include "kestrel/kinematics/ForwardKinematics.hpp"
#include "kestrel/kinematics/LegIk.hpp"
#include "kestrel/kinematics/UrdfParser.hpp"
#include "kestrel/nugus/RobotFiles.hpp"

namespace {

    using namespace kestrel::kinematics;

    constexpr int TARGETS = 256;

    /// everything the benchmarks share: the model three ways, seeded configurations and leg targets
    struct World {
        std::string urdf      = kestrel::nugus::robot_files().urdf.string();
        RobotModel model      = parse_urdf_file(urdf);
        peers::KdlModel kdl   = peers::load_kdl_model(urdf);
        peers::MujocoModel mj = peers::load_mujoco_model(urdf);
        std::vector<Eigen::VectorXd> q;               ///< whole-body configurations (walking-like)
        std::vector<Eigen::VectorXd> v, a;            ///< velocities, accelerations
        std::vector<Eigen::Isometry3d> sole;          ///< left sole targets, from q
        std::vector<KDL::JntArray> kq, kv, ka;        ///< the same in KDL's order
        std::vector<std::vector<mjtNum>> mq, mv, ma;  ///< the same in MuJoCo's order (qpos, dof addresses)
        std::vector<KDL::Frame> ksole;
        std::vector<std::array<double, 6>> leg_q;  ///< left-leg angles of each q (chain order)
        std::vector<int> leg;                      ///< our q index of the left-leg chain joints

        World() {
            mj.model->opt.disableflags |= mjDSBL_CONTACT;
            std::mt19937 rng(12345);
            std::uniform_real_distribution<double> u(-0.4, 0.4), hip(-1.5, 0.5), knee(0.3, 2.2);
            KinematicsData d(model);
            const int s = model.link_index("left_foot_base");
            for (const char* j : {"left_hip_yaw",
                                  "left_hip_roll",
                                  "left_hip_pitch",
                                  "left_knee_pitch",
                                  "left_ankle_pitch",
                                  "left_ankle_roll"}) {
                leg.push_back(model.q_index(j));
            }
            for (int i = 0; i < TARGETS; ++i) {
                Eigen::VectorXd qi(model.n_q()), vi(model.n_v()), ai(model.n_v());
                for (int k = 0; k < model.n_q(); ++k) {
                    qi[k] = u(rng);
                    vi[k] = 2.0 * u(rng);
                    ai[k] = 10.0 * u(rng);
                }
                qi[model.q_index("left_hip_pitch")]  = hip(rng);
                qi[model.q_index("left_knee_pitch")] = knee(rng);
                forward_kinematics(model, d, qi);
                sole.push_back(link_pose(d, s));
                q.push_back(qi);
                v.push_back(vi);
                a.push_back(ai);
                kq.push_back(to_kdl(qi));
                kv.push_back(to_kdl(vi));
                ka.push_back(to_kdl(ai));
                mq.push_back(to_mujoco_order(qi, false));
                mv.push_back(to_mujoco_order(vi, true));
                ma.push_back(to_mujoco_order(ai, true));
                KDL::Frame F;
                const Eigen::Isometry3d& H = sole.back();
                for (int r = 0; r < 3; ++r) {
                    F.p(r) = H.translation()[r];
                    for (int c = 0; c < 3; ++c) {
                        F.M(r, c) = H.linear()(r, c);
                    }
                }
                ksole.push_back(F);
                std::array<double, 6> lq{};
                for (int k = 0; k < 6; ++k) {
                    lq[static_cast<std::size_t>(k)] = qi[leg[static_cast<std::size_t>(k)]];
                }
                leg_q.push_back(lq);
            }
        }

        KDL::JntArray to_kdl(const Eigen::VectorXd& x) const {
            KDL::JntArray out(kdl.tree.getNrOfJoints());
            for (const Link& l : model.links()) {
                if (l.nq == 1) {
                    out(kdl.joint_q.at(l.joint_name)) = x[l.q_index];
                }
            }
            return out;
        }

        /// x in MuJoCo's order: at the joints' qpos addresses (from qpos0), or at their dof addresses (from 0)
        std::vector<mjtNum> to_mujoco_order(const Eigen::VectorXd& x, bool dofs) const {
            std::vector<mjtNum> out = dofs ? std::vector<mjtNum>(static_cast<std::size_t>(mj.model->nv), 0.0)
                                           : std::vector<mjtNum>(mj.model->qpos0, mj.model->qpos0 + mj.model->nq);
            for (const Link& l : model.links()) {
                if (l.nq == 1) {
                    const int address                      = dofs ? mj.dof(l.joint_name) : mj.qpos(l.joint_name);
                    out[static_cast<std::size_t>(address)] = x[dofs ? l.v_index : l.q_index];
                }
            }
            return out;
        }

        /// sample i into mjData: a copy of arrays ordered in World(), as ours and KDL read theirs ready-made (the
        /// name look-ups that find MuJoCo's addresses are set-up, not what is measured)
        void to_mujoco(std::size_t i, bool with_velocity) const {
            std::copy(mq[i].begin(), mq[i].end(), mj.data->qpos);
            if (with_velocity) {
                std::copy(mv[i].begin(), mv[i].end(), mj.data->qvel);
                std::copy(ma[i].begin(), ma[i].end(), mj.data->qacc);
            }
        }
    };

    World& world() {
        // built once per process: parsing and sampling are not what is measured
        static World w;
        return w;
    }

    // ---- FK of all links + one foot Jacobian ----

    void fk_jacobian_ours(benchmark::State& state) {
        World& w = world();
        KinematicsData d(w.model);
        Jacobian J(6, w.model.n_v());
        const int foot = w.model.link_index("left_foot_base");
        std::size_t i  = 0;
        for (auto _ : state) {
            forward_kinematics(w.model, d, w.q[i]);
            jacobian(w.model, d, foot, J);
            benchmark::DoNotOptimize(J.data());
            i = (i + 1) % TARGETS;
        }
    }

    void fk_jacobian_kdl(benchmark::State& state) {
        // KDL has FK of all segments only per chain: the five limbs from the torso, plus the leg Jacobian
        World& w = world();
        std::vector<std::unique_ptr<KDL::Chain>> chains;
        std::vector<std::unique_ptr<KDL::ChainFkSolverPos_recursive>> fk;
        std::vector<std::vector<int>> chain_q;
        for (const char* tip :
             {"left_foot_base", "right_foot_base", "left_camera", "left_lower_arm", "right_lower_arm"}) {
            chains.push_back(std::make_unique<KDL::Chain>(peers::kdl_chain(w.kdl, "torso", tip)));
            fk.push_back(std::make_unique<KDL::ChainFkSolverPos_recursive>(*chains.back()));
            std::vector<int> idx;
            for (const auto& seg : chains.back()->segments) {
                if (seg.getJoint().getType() != KDL::Joint::None) {
                    idx.push_back(w.model.q_index(seg.getJoint().getName()));
                }
            }
            chain_q.push_back(idx);
        }
        KDL::ChainJntToJacSolver jac(*chains[0]);
        std::vector<KDL::JntArray> qc;
        std::vector<std::vector<KDL::Frame>> frames;
        for (std::size_t c = 0; c < chains.size(); ++c) {
            qc.emplace_back(chains[c]->getNrOfJoints());
            frames.emplace_back(chains[c]->getNrOfSegments());
        }
        KDL::Jacobian J(chains[0]->getNrOfJoints());
        std::size_t i = 0;
        for (auto _ : state) {
            for (std::size_t c = 0; c < chains.size(); ++c) {
                for (std::size_t k = 0; k < chain_q[c].size(); ++k) {
                    qc[c](static_cast<unsigned int>(k)) = w.q[i][chain_q[c][k]];
                }
                fk[c]->JntToCart(qc[c], frames[c]);
            }
            jac.JntToJac(qc[0], J);
            benchmark::DoNotOptimize(J.data.data());
            i = (i + 1) % TARGETS;
        }
    }

    void fk_jacobian_mujoco(benchmark::State& state) {
        World& w       = world();
        const int nv   = w.mj.model->nv;
        const int foot = w.mj.body("left_foot_base");
        std::vector<double> jacp(3 * static_cast<std::size_t>(nv)), jacr(3 * static_cast<std::size_t>(nv));
        std::size_t i = 0;
        for (auto _ : state) {
            w.to_mujoco(i, false);
            mj_kinematics(w.mj.model.get(), w.mj.data.get());
            mj_jacBody(w.mj.model.get(), w.mj.data.get(), jacp.data(), jacr.data(), foot);
            benchmark::DoNotOptimize(jacp.data());
            i = (i + 1) % TARGETS;
        }
    }

    // ---- leg IK, torso -> left sole ----

    /// start angles: "warm" = the true angles + 0.05 rad (a control tick's change), "cold" = a fixed crouch
    void set_start(World& w, std::size_t i, bool warm, Eigen::VectorXd& q) {
        const std::array<double, 6> crouch = {0.0, 0.0, -0.5, 1.0, -0.5, 0.0};
        for (std::size_t k = 0; k < 6; ++k) {
            q[w.leg[k]] = warm ? w.leg_q[i][k] + (k % 2 == 0 ? 0.05 : -0.05) : crouch[k];
        }
    }

    void leg_ik_ours(benchmark::State& state, bool warm) {
        World& w = world();
        LegIk leg(w.model, "left_foot_base", "torso");
        Eigen::VectorXd q = w.model.neutral_configuration();
        std::size_t i     = 0;
        long iterations = 0, solves = 0, failures = 0;
        for (auto _ : state) {
            set_start(w, i, warm, q);
            const IkResult r = leg.solve_warm(w.sole[i], q);
            iterations += r.iterations;
            failures += r.converged() ? 0 : 1;
            ++solves;
            i = (i + 1) % TARGETS;
        }
        state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(solves);
        state.counters["failed"]     = static_cast<double>(failures);
    }

    void leg_ik_ours_warm(benchmark::State& state) {
        leg_ik_ours(state, true);
    }
    void leg_ik_ours_cold(benchmark::State& state) {
        leg_ik_ours(state, false);
    }

    void leg_ik_ours_closed_form(benchmark::State& state) {
        // closed form plus the LM check/polish (what LegIk::solve does)
        World& w = world();
        LegIk leg(w.model, "left_foot_base", "torso");
        Eigen::VectorXd q = w.model.neutral_configuration();
        std::size_t i     = 0;
        long failures     = 0;
        for (auto _ : state) {
            failures += leg.solve(w.sole[i], q).converged() ? 0 : 1;
            i = (i + 1) % TARGETS;
        }
        state.counters["failed"] = static_cast<double>(failures);
    }

    void leg_ik_kdl(benchmark::State& state, bool warm) {
        World& w               = world();
        const KDL::Chain chain = peers::kdl_chain(w.kdl, "torso", "left_foot_base");
        KDL::ChainIkSolverPos_LMA ik(chain, 1e-5, 500);
        KDL::JntArray start(6), out(6);
        std::size_t i = 0;
        long failures = 0;
        for (auto _ : state) {
            const std::array<double, 6> crouch = {0.0, 0.0, -0.5, 1.0, -0.5, 0.0};
            for (unsigned int k = 0; k < 6; ++k) {
                start(k) = warm ? w.leg_q[i][k] + (k % 2 == 0 ? 0.05 : -0.05) : crouch[k];
            }
            failures += ik.CartToJnt(start, w.ksole[i], out) >= 0 ? 0 : 1;
            i = (i + 1) % TARGETS;
        }
        state.counters["failed"] = static_cast<double>(failures);
    }

    void leg_ik_kdl_warm(benchmark::State& state) {
        leg_ik_kdl(state, true);
    }
    void leg_ik_kdl_cold(benchmark::State& state) {
        leg_ik_kdl(state, false);
    }

    // ---- RNEA ----

    void rnea_ours(benchmark::State& state) {
        World& w = world();
        KinematicsData d(w.model);
        std::size_t i = 0;
        for (auto _ : state) {
            benchmark::DoNotOptimize(inverse_dynamics(w.model, d, w.q[i], w.v[i], w.a[i]).data());
            i = (i + 1) % TARGETS;
        }
    }

    void rnea_kdl(benchmark::State& state) {
        World& w = world();
        KDL::TreeIdSolver_RNE rne(w.kdl.tree, KDL::Vector(0, 0, -9.81));
        KDL::JntArray tau(w.kdl.tree.getNrOfJoints());
        const KDL::WrenchMap none;
        std::size_t i = 0;
        for (auto _ : state) {
            rne.CartToJnt(w.kq[i], w.kv[i], w.ka[i], none, tau);
            benchmark::DoNotOptimize(tau.data.data());
            i = (i + 1) % TARGETS;
        }
    }

    void rnea_mujoco(benchmark::State& state) {
        // the pipeline stages mj_rne needs: positions, com-based dofs, velocities
        World& w = world();
        std::vector<double> tau(static_cast<std::size_t>(w.mj.model->nv));
        std::size_t i = 0;
        for (auto _ : state) {
            w.to_mujoco(i, true);
            mj_kinematics(w.mj.model.get(), w.mj.data.get());
            mj_comPos(w.mj.model.get(), w.mj.data.get());
            mj_comVel(w.mj.model.get(), w.mj.data.get());
            mj_rne(w.mj.model.get(), w.mj.data.get(), 1, tau.data());
            benchmark::DoNotOptimize(tau.data());
            i = (i + 1) % TARGETS;
        }
    }

    // ---- CRBA ----

    void crba_ours(benchmark::State& state) {
        World& w = world();
        KinematicsData d(w.model);
        std::size_t i = 0;
        for (auto _ : state) {
            benchmark::DoNotOptimize(mass_matrix(w.model, d, w.q[i]).data());
            i = (i + 1) % TARGETS;
        }
    }

    void crba_mujoco(benchmark::State& state) {
        // MuJoCo's sparse qM (no dense copy), which is what its own pipeline uses
        World& w      = world();
        std::size_t i = 0;
        for (auto _ : state) {
            w.to_mujoco(i, false);
            mj_kinematics(w.mj.model.get(), w.mj.data.get());
            mj_comPos(w.mj.model.get(), w.mj.data.get());
            mj_crb(w.mj.model.get(), w.mj.data.get());
            benchmark::DoNotOptimize(w.mj.data->qM);
            i = (i + 1) % TARGETS;
        }
    }

    void crba_mujoco_dense(benchmark::State& state) {
        // as crba_mujoco plus mj_fullM: the same dense n_v x n_v matrix ours returns
        World& w = world();
        std::vector<double> M(static_cast<std::size_t>(w.mj.model->nv * w.mj.model->nv));
        std::size_t i = 0;
        for (auto _ : state) {
            w.to_mujoco(i, false);
            mj_kinematics(w.mj.model.get(), w.mj.data.get());
            mj_comPos(w.mj.model.get(), w.mj.data.get());
            mj_crb(w.mj.model.get(), w.mj.data.get());
            mj_fullM(w.mj.model.get(), M.data(), w.mj.data->qM);
            benchmark::DoNotOptimize(M.data());
            i = (i + 1) % TARGETS;
        }
    }

    void crba_kdl_limbs(benchmark::State& state) {
        // KDL has no tree mass matrix: the five limb blocks with ChainDynParam (less work than the full matrix)
        World& w = world();
        std::vector<std::unique_ptr<KDL::Chain>> chains;
        std::vector<std::unique_ptr<KDL::ChainDynParam>> dyn;
        std::vector<std::vector<int>> chain_q;
        std::vector<KDL::JntArray> qc;
        std::vector<KDL::JntSpaceInertiaMatrix> Mc;
        for (const char* tip :
             {"left_foot_base", "right_foot_base", "left_camera", "left_lower_arm", "right_lower_arm"}) {
            chains.push_back(std::make_unique<KDL::Chain>(peers::kdl_chain(w.kdl, "torso", tip)));
            dyn.push_back(std::make_unique<KDL::ChainDynParam>(*chains.back(), KDL::Vector(0, 0, -9.81)));
            std::vector<int> idx;
            for (const auto& seg : chains.back()->segments) {
                if (seg.getJoint().getType() != KDL::Joint::None) {
                    idx.push_back(w.model.q_index(seg.getJoint().getName()));
                }
            }
            chain_q.push_back(idx);
            qc.emplace_back(chains.back()->getNrOfJoints());
            Mc.emplace_back(chains.back()->getNrOfJoints());
        }
        std::size_t i = 0;
        for (auto _ : state) {
            for (std::size_t c = 0; c < chains.size(); ++c) {
                for (std::size_t k = 0; k < chain_q[c].size(); ++k) {
                    qc[c](static_cast<unsigned int>(k)) = w.q[i][chain_q[c][k]];
                }
                dyn[c]->JntToMass(qc[c], Mc[c]);
            }
            benchmark::DoNotOptimize(Mc[0].data.data());
            i = (i + 1) % TARGETS;
        }
    }

    /// console output as usual, plus the CPU time per benchmark for the ratio table (CPU rather than wall time:
    /// the reference machine is shared, and wall time includes waiting for a core); with --benchmark_repetitions the
    /// median of the repetitions, so with --benchmark_enable_random_interleaving=true both sides of a ratio are
    /// medians over the same stretch of the run
    class RatioReporter : public benchmark::ConsoleReporter {
    public:
        void ReportRuns(const std::vector<Run>& runs) override {
            ConsoleReporter::ReportRuns(runs);
            for (const auto& r : runs) {
                if (r.run_type == Run::RT_Iteration) {
                    single[r.run_name.str()] = r.GetAdjustedCPUTime();
                } else if (r.aggregate_name == "median") {
                    median[r.run_name.str()] = r.GetAdjustedCPUTime();
                }
            }
        }
        /// the median where there were repetitions, else the one run
        [[nodiscard]] std::optional<double> ns(const std::string& name) const {
            for (const auto* table : {&median, &single}) {
                if (const auto it = table->find(name); it != table->end()) {
                    return it->second;
                }
            }
            return std::nullopt;
        }

    private:
        std::map<std::string, double> single, median;
    };

}  // namespace

BENCHMARK(fk_jacobian_ours);
BENCHMARK(fk_jacobian_kdl);
BENCHMARK(fk_jacobian_mujoco);
BENCHMARK(leg_ik_ours_warm);
BENCHMARK(leg_ik_ours_cold);
BENCHMARK(leg_ik_ours_closed_form);
BENCHMARK(leg_ik_kdl_warm);
BENCHMARK(leg_ik_kdl_cold);
BENCHMARK(rnea_ours);
BENCHMARK(rnea_kdl);
BENCHMARK(rnea_mujoco);
BENCHMARK(crba_ours);
BENCHMARK(crba_mujoco);
BENCHMARK(crba_mujoco_dense);
BENCHMARK(crba_kdl_limbs);

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    // ours / peer: below 1 means ours is faster
    const auto ratio = [&](const char* ours, const char* peer) {
        const auto a = reporter.ns(ours), b = reporter.ns(peer);
        if (a && b && *b > 0.0) {
            std::printf("  %-26s / %-26s = %.3f\n", ours, peer, *a / *b);
        }
    };
    std::printf("\nratios (CPU time ours / CPU time peer, medians of repetitions; < 1: ours faster)\n");
    ratio("fk_jacobian_ours", "fk_jacobian_kdl");
    ratio("fk_jacobian_ours", "fk_jacobian_mujoco");
    ratio("leg_ik_ours_warm", "leg_ik_kdl_warm");
    ratio("leg_ik_ours_cold", "leg_ik_kdl_cold");
    ratio("rnea_ours", "rnea_kdl");
    ratio("rnea_ours", "rnea_mujoco");
    ratio("crba_ours", "crba_mujoco");
    ratio("crba_ours", "crba_mujoco_dense");
    ratio("crba_ours", "crba_kdl_limbs");
    return 0;
}
