// scratch (not committed): print the walk stand pose; play scripts on the simulated NUgus
#include <cstdlib>
#include <cmath>
#include <iostream>
#include <sstream>
#include <gtest/gtest.h>
#include "SimWalker.hpp"
#include "kestrel/math/Rotation.hpp"
#include "kestrel/script/Script_config.hpp"
namespace kestrel::script {
    TEST(Tune, StandPose) {
        walk::test::SimWalker robot;
        for (std::size_t i = 0; i < 20; ++i) std::cout << "  - { servo: " << nugus::SERVO_TABLE[i].name << ", position: " << robot.targets()[i] << " }\n";
    }
    // keyframes by IK: env POSES = "tx ty tz pitch lx ly lz rx ry rz;..." (world frame on the ground, torso pitch rad)
    TEST(Tune, Ik) {
        const char* poses = std::getenv("POSES");
        if (!poses) GTEST_SKIP();
        walk::test::SimWalker robot;
        const kinematics::RobotModel model = kinematics::parse_urdf_file(nugus::robot_files().urdf);
        walk::LegSolver legs(model, walk::test::nugus_joints());
        std::vector<double> q(20, 0.0);
        std::stringstream all(poses);
        std::string item;
        while (std::getline(all, item, ';')) {
            std::stringstream in(item);
            double tx, ty, tz, p, lx, ly, lz, rx, ry, rz;
            in >> tx >> ty >> tz >> p >> lx >> ly >> lz >> rx >> ry >> rz;
            Eigen::Isometry3d Hwt = math::pose_from_rpy({tx, ty, tz}, {0, p, 0});
            auto sole = [](double x, double y, double z) { Eigen::Isometry3d H = Eigen::Isometry3d::Identity(); H.translation() = Eigen::Vector3d(x, y, z); return H; };
            legs.reset();
            auto sol = legs.solve(Hwt.inverse() * sole(lx, ly, lz), Hwt.inverse() * sole(rx, ry, rz), q);
            std::cout << "# " << item << (sol.converged ? "" : "  NOT CONVERGED") << "\n";
            for (std::size_t i = 6; i < 18; ++i) std::cout << "      - { servo: " << nugus::SERVO_TABLE[i].name << ", position: " << std::round(q[i] * 1e4) / 1e4 << " }\n";
        }
    }
    TEST(Tune, Play) {
        const char* file = std::getenv("SCRIPT");
        if (!file) GTEST_SKIP();
        std::array<std::string_view, 20> names{};
        for (std::size_t i = 0; i < 20; ++i) names[i] = nugus::SERVO_TABLE[i].name;
        walk::test::SimWalker robot;
        auto& world = robot.world();
        const char* lie = std::getenv("LIE");
        if (lie) {
            Eigen::Isometry3d H = Eigen::Isometry3d::Identity();
            const std::string l = lie;
            const double a = std::getenv("ANGLE") ? std::atof(std::getenv("ANGLE")) : 1.5;
            if (l == "front") H.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
            if (l == "back") H.linear() = Eigen::AngleAxisd(-a, Eigen::Vector3d::UnitY()).toRotationMatrix();
            if (l == "side") H.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
            H.translation() = Eigen::Vector3d(-1.0, -2.2, 0.2);
            world.place_robot(0, H, robot.targets());
            world.step(1000);
        } else {
            robot.run(1.0, Eigen::Vector3d::Zero());
        }
        if (const char* side = std::getenv("BALL")) {
            const auto soles = world.Hfs(0);
            const Eigen::Isometry3d& sole = soles[std::string(side) == "left" ? 0 : 1];
            Eigen::Vector3d b = sole * Eigen::Vector3d(0.25, 0.0, 0.0);
            b.z() = world.description().ball.radius;
            world.place_ball(b);
        }
        const Script s = load_script(file, names);
        std::vector<double> start = world.joint_positions(0);
        Timeline tl(s, start);
        std::vector<Setpoint> sp(20);
        const Eigen::Vector3d ball0 = world.rBFf();
        double vmax = 0.0, fmax = 0.0;
        Eigen::Vector3d fprev = world.Hfs(0)[1].translation();
        for (double t = 0; t < tl.duration() + 2.0; t += 0.01) {
            tl.sample(t, sp);
            for (int i = 0; i < 20; ++i) if (sp[i].active) world.set_servo(0, i, sim::ServoTarget{sp[i].position, sp[i].gain, sp[i].torque > 0.0});
            world.step(5);
            vmax = std::max(vmax, world.vBf().norm());
            const Eigen::Vector3d fnow = world.Hfs(0)[1].translation();
            fmax = std::max(fmax, (fnow - fprev).norm() / 0.01);
            fprev = fnow;
            if (std::getenv("VERBOSE") && int(t * 100) % 25 == 0) {
                auto H = world.Hft(0);
                std::cout << "t " << t << " frame " << tl.frame_at(t) << " z " << H.translation().z() << " rpy " << math::rotation_to_rpy(H.linear()).transpose() << "\n";
            }
        }
        auto H = world.Hft(0);
        std::cout << "RESULT up " << (H.linear()(2,2) > 0.9 && H.translation().z() > 0.35) << " z " << H.translation().z() << " rpy " << math::rotation_to_rpy(H.linear()).transpose() << " pos " << H.translation().transpose() << " ball " << (world.rBFf() - ball0).transpose() << " vmax " << vmax << " foot vmax " << fmax << "\n";
    }
}
