// SPDX-License-Identifier: MIT
// After setup, FK, Jacobians, dynamics and IK never touch the heap. This file replaces malloc and friends for the
// whole test executable (glibc symbol interposition) and counts calls inside a guarded scope; it covers both
// operator new and Eigen's own allocations. Skipped under sanitizers, which own malloc.
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "TestSupport.hpp"
#include "kestrel/kinematics/Dynamics.hpp"
#include "kestrel/kinematics/ForwardKinematics.hpp"
#include "kestrel/kinematics/HeadIk.hpp"
#include "kestrel/kinematics/InverseKinematics.hpp"
#include "kestrel/kinematics/LegIk.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define KESTREL_COUNT_MALLOC 0
#else
#define KESTREL_COUNT_MALLOC 1
#endif

namespace {
    std::atomic<bool> counting{false};
    std::atomic<long> allocations{0};
}  // namespace

#if KESTREL_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) {
    if (counting.load(std::memory_order_relaxed)) {
        allocations.fetch_add(1, std::memory_order_relaxed);
    }
    return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
    if (counting.load(std::memory_order_relaxed)) {
        allocations.fetch_add(1, std::memory_order_relaxed);
    }
    return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
    if (counting.load(std::memory_order_relaxed)) {
        allocations.fetch_add(1, std::memory_order_relaxed);
    }
    return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
    if (counting.load(std::memory_order_relaxed)) {
        allocations.fetch_add(1, std::memory_order_relaxed);
    }
    return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
    if (counting.load(std::memory_order_relaxed)) {
        allocations.fetch_add(1, std::memory_order_relaxed);
    }
    *out = __libc_memalign(alignment, size);
    return *out != nullptr ? 0 : ENOMEM;
}
}
#endif

namespace kestrel::kinematics {
    namespace {

        /// counts heap allocations while alive
        class AllocationCounter {
        public:
            AllocationCounter() {
                allocations = 0;
                counting    = true;
            }
            ~AllocationCounter() { counting = false; }
            AllocationCounter(const AllocationCounter&)            = delete;
            AllocationCounter& operator=(const AllocationCounter&) = delete;
            long count() const { return allocations.load(); }
        };

        TEST(NoAllocation, CounterSeesAllocations) {
            if (!KESTREL_COUNT_MALLOC) {
                GTEST_SKIP() << "sanitizer build: malloc is not ours to count";
            }
            long count = 0;
            double sum = 0.0;
            {
                AllocationCounter counter;
                Eigen::VectorXd v = Eigen::VectorXd::Ones(1000);                 // Eigen's heap path
                std::vector<double> w(static_cast<std::size_t>(v.size()), 2.0);  // operator new path
                sum   = v.sum() + std::accumulate(w.begin(), w.end(), 0.0);
                count = counter.count();
            }
            EXPECT_EQ(sum, 3000.0);
            EXPECT_GE(count, 2);
        }

        TEST(NoAllocation, HotCallsDoNotAllocate) {
            if (!KESTREL_COUNT_MALLOC) {
                GTEST_SKIP() << "sanitizer build: malloc is not ours to count";
            }
            // setup (allocates freely)
            const RobotModel m = test::nugus();
            KinematicsData d(m);
            Jacobian J(6, m.n_v());
            PointJacobian Jc(3, m.n_v());
            IkSolver lm(m, "left_foot_base", "torso");
            LegIk leg(m, "right_foot_base", "torso");
            HeadIk head(m, "left_camera", "torso");
            std::mt19937 rng(1);
            Eigen::VectorXd q                = test::random_configuration(m, rng, 0.3);
            q[m.q_index("left_knee_pitch")]  = 1.0;
            q[m.q_index("right_knee_pitch")] = 1.0;
            const Eigen::VectorXd v          = test::random_vector(m.n_v(), rng);
            const Eigen::VectorXd a          = test::random_vector(m.n_v(), rng);
            forward_kinematics(m, d, q);
            const Eigen::Isometry3d left  = link_pose(d, m.link_index("left_foot_base"));
            const Eigen::Isometry3d right = link_pose(d, m.link_index("right_foot_base"));
            Eigen::VectorXd q_ik          = q;
            q_ik[m.q_index("left_knee_pitch")] += 0.1;
            q_ik[m.q_index("right_knee_pitch")] += 0.1;
            const int foot = m.link_index("left_foot_base");

            long count = 0;
            IkResult r1, r2, r3;
            bool fd_ok = false;
            {
                AllocationCounter counter;
                forward_kinematics(m, d, q);
                jacobian(m, d, foot, J);
                jacobian_world(m, d, foot, J);
                relative_pose(d, foot, m.link_index("left_camera"));
                centre_of_mass(m, d);
                centre_of_mass_jacobian(m, d, Jc);
                mass_matrix(m, d, q);
                inverse_dynamics(m, d, q, v, a);
                gravity_torques(m, d, q);
                fd_ok = forward_dynamics(m, d, q, v, d.tau);
                r1    = lm.solve(left, q_ik);
                r2    = leg.solve(right, q_ik);
                r3    = leg.solve_warm(right, q_ik);
                leg.solve_closed_form(right, q_ik);
                head.look_at(Eigen::Vector3d(2.0, 0.5, -0.44), q_ik);
                count = counter.count();
            }
            EXPECT_EQ(count, 0) << "heap allocations in hot calls";
            // the calls did real work
            EXPECT_TRUE(fd_ok);
            EXPECT_TRUE(r1.converged());
            EXPECT_TRUE(r2.converged());
            EXPECT_TRUE(r3.converged());
            EXPECT_GT(r1.iterations, 0);
        }

    }  // namespace
}  // namespace kestrel::kinematics
