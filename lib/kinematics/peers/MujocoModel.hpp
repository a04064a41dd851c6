// SPDX-License-Identifier: MIT
#pragma once

// Test and benchmark helper: the robot loaded by MuJoCo 2.2.2 from the same URDF (torso welded to the world).
// Not part of the product.

#include <memory>
#include <string>

#include <mujoco/mujoco.h>

namespace kestrel::kinematics::peers {

    struct MujocoModel {
        struct Deleter {
            void operator()(mjModel* m) const { mj_deleteModel(m); }
            void operator()(mjData* d) const { mj_deleteData(d); }
        };
        std::unique_ptr<mjModel, Deleter> model;
        std::unique_ptr<mjData, Deleter> data;

        /// body id by name; throws when absent
        int body(const std::string& name) const;
        /// qpos address of a joint by name; throws when absent
        int qpos(const std::string& joint) const;
        /// dof address of a joint by name; throws when absent
        int dof(const std::string& joint) const;
    };

    /// mj_loadXML on a URDF or MJCF file; throws std::runtime_error with MuJoCo's message on failure.
    MujocoModel load_mujoco_model(const std::string& path);

}  // namespace kestrel::kinematics::peers
