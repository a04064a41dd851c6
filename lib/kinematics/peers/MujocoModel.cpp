// SPDX-License-Identifier: MIT
#include "MujocoModel.hpp"

#include <array>
#include <stdexcept>

namespace kestrel::kinematics::peers {

    int MujocoModel::body(const std::string& name) const {
        const int id = mj_name2id(model.get(), mjOBJ_BODY, name.c_str());
        if (id < 0) {
            throw std::runtime_error("MuJoCo model has no body '" + name + "'");
        }
        return id;
    }

    int MujocoModel::qpos(const std::string& joint) const {
        const int id = mj_name2id(model.get(), mjOBJ_JOINT, joint.c_str());
        if (id < 0) {
            throw std::runtime_error("MuJoCo model has no joint '" + joint + "'");
        }
        return model->jnt_qposadr[id];
    }

    int MujocoModel::dof(const std::string& joint) const {
        const int id = mj_name2id(model.get(), mjOBJ_JOINT, joint.c_str());
        if (id < 0) {
            throw std::runtime_error("MuJoCo model has no joint '" + joint + "'");
        }
        return model->jnt_dofadr[id];
    }

    MujocoModel load_mujoco_model(const std::string& path) {
        std::array<char, 1024> error{};
        MujocoModel out;
        out.model.reset(mj_loadXML(path.c_str(), nullptr, error.data(), static_cast<int>(error.size())));
        if (!out.model) {
            throw std::runtime_error(path + ": MuJoCo: " + error.data());
        }
        out.data.reset(mj_makeData(out.model.get()));
        return out;
    }

}  // namespace kestrel::kinematics::peers
