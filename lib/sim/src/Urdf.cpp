// SPDX-License-Identifier: MIT
#include "kestrel/sim/Urdf.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <tinyxml2.h>

#include "kestrel/sim/Error.hpp"

namespace kestrel::sim {

    namespace {

        [[noreturn]] void fail(const std::string& source, const std::string& where, const std::string& problem) {
            throw Error(source + ": " + where + ": " + problem);
        }

        // reads "a b c" into a vector; absent attributes give the default
        Eigen::Vector3d triple(const tinyxml2::XMLElement* e,
                               const char* attribute,
                               const Eigen::Vector3d& fallback,
                               const std::string& source,
                               const std::string& where) {
            const char* text = e == nullptr ? nullptr : e->Attribute(attribute);
            if (text == nullptr) {
                return fallback;
            }
            std::istringstream in(text);
            Eigen::Vector3d v;
            if (!(in >> v.x() >> v.y() >> v.z()) || !v.allFinite()) {
                fail(source, where, std::string("expected three numbers in ") + attribute + ", got '" + text + "'");
            }
            return v;
        }

        // URDF rpy are fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)
        Eigen::Isometry3d origin(const tinyxml2::XMLElement* parent,
                                 const std::string& source,
                                 const std::string& where) {
            const auto* o             = parent->FirstChildElement("origin");
            const Eigen::Vector3d xyz = triple(o, "xyz", Eigen::Vector3d::Zero(), source, where + "/origin");
            const Eigen::Vector3d rpy = triple(o, "rpy", Eigen::Vector3d::Zero(), source, where + "/origin");
            Eigen::Isometry3d H       = Eigen::Isometry3d::Identity();
            H.linear()                = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                             .toRotationMatrix();
            H.translation() = xyz;
            return H;
        }

        double number(const tinyxml2::XMLElement* e,
                      const char* attribute,
                      const std::string& source,
                      const std::string& where) {
            double value = 0.0;
            if (e->QueryDoubleAttribute(attribute, &value) != tinyxml2::XML_SUCCESS || !std::isfinite(value)) {
                fail(source, where, std::string("expected a number in attribute ") + attribute);
            }
            return value;
        }

        UrdfLink read_link(const tinyxml2::XMLElement* e, const std::string& source) {
            UrdfLink link;
            link.name               = e->Attribute("name");
            const std::string where = "<link name=\"" + link.name + "\">";

            // mass properties: inertia about the centre of mass, rotated from the inertial frame into link axes
            if (const auto* inertial = e->FirstChildElement("inertial")) {
                const Eigen::Isometry3d H = origin(inertial, source, where + "/inertial");
                if (const auto* mass = inertial->FirstChildElement("mass")) {
                    link.mass = number(mass, "value", source, where + "/inertial/mass");
                }
                if (link.mass < 0.0) {
                    fail(source, where, "negative mass " + std::to_string(link.mass) + " kg");
                }
                if (const auto* i = inertial->FirstChildElement("inertia")) {
                    const std::string w = where + "/inertial/inertia";
                    Eigen::Matrix3d I;
                    I(0, 0) = number(i, "ixx", source, w);
                    I(1, 1) = number(i, "iyy", source, w);
                    I(2, 2) = number(i, "izz", source, w);
                    I(0, 1) = I(1, 0) = i->DoubleAttribute("ixy", 0.0);
                    I(0, 2) = I(2, 0) = i->DoubleAttribute("ixz", 0.0);
                    I(1, 2) = I(2, 1) = i->DoubleAttribute("iyz", 0.0);
                    link.inertia      = H.linear() * I * H.linear().transpose();
                }
                link.rCLl = H.translation();
            }

            // collision boxes; other collision shapes are not used by the simulator
            for (const auto* c = e->FirstChildElement("collision"); c != nullptr;
                 c             = c->NextSiblingElement("collision")) {
                const auto* geometry = c->FirstChildElement("geometry");
                const auto* box      = geometry == nullptr ? nullptr : geometry->FirstChildElement("box");
                if (box == nullptr) {
                    continue;
                }
                UrdfBox b;
                b.Hlb  = origin(c, source, where + "/collision");
                b.size = triple(box, "size", Eigen::Vector3d::Zero(), source, where + "/collision/geometry/box");
                if ((b.size.array() < 0.0).any()) {
                    fail(source, where, "negative box size");
                }
                link.boxes.push_back(b);
            }
            return link;
        }

        UrdfJoint read_joint(const tinyxml2::XMLElement* e, const std::string& source) {
            UrdfJoint joint;
            joint.name              = e->Attribute("name");
            const std::string where = "<joint name=\"" + joint.name + "\">";
            const std::string type  = e->Attribute("type") == nullptr ? "" : e->Attribute("type");
            if (type == "revolute") {
                joint.type = UrdfJointType::REVOLUTE;
            } else if (type == "continuous") {
                joint.type = UrdfJointType::CONTINUOUS;
            } else if (type == "fixed") {
                joint.type = UrdfJointType::FIXED;
            } else {
                fail(source, where, "unsupported joint type '" + type + "' (expected revolute, continuous or fixed)");
            }
            const auto* parent = e->FirstChildElement("parent");
            const auto* child  = e->FirstChildElement("child");
            if (parent == nullptr || parent->Attribute("link") == nullptr || child == nullptr ||
                child->Attribute("link") == nullptr) {
                fail(source, where, "needs <parent link=...> and <child link=...>");
            }
            joint.parent = parent->Attribute("link");
            joint.child  = child->Attribute("link");
            joint.Hpc    = origin(e, source, where);
            if (const auto* axis = e->FirstChildElement("axis")) {
                joint.axis = triple(axis, "xyz", Eigen::Vector3d::UnitX(), source, where + "/axis");
            } else {
                joint.axis = Eigen::Vector3d::UnitX();  // the URDF default
            }
            if (joint.axis.norm() < 1e-9) {
                fail(source, where, "zero joint axis");
            }
            joint.axis.normalize();
            if (const auto* limit = e->FirstChildElement("limit")) {
                if (limit->Attribute("lower") != nullptr && limit->Attribute("upper") != nullptr) {
                    joint.limited = true;
                    joint.lower   = number(limit, "lower", source, where + "/limit");
                    joint.upper   = number(limit, "upper", source, where + "/limit");
                    if (joint.lower > joint.upper) {
                        fail(source, where, "limit lower > upper");
                    }
                }
            }
            return joint;
        }

    }  // namespace

    const UrdfLink* Urdf::link(std::string_view link_name) const {
        for (const auto& l : links) {
            if (l.name == link_name) {
                return &l;
            }
        }
        return nullptr;
    }

    const UrdfJoint* Urdf::joint(std::string_view joint_name) const {
        for (const auto& j : joints) {
            if (j.name == joint_name) {
                return &j;
            }
        }
        return nullptr;
    }

    const UrdfJoint* Urdf::parent_joint(std::string_view link_name) const {
        for (const auto& j : joints) {
            if (j.child == link_name) {
                return &j;
            }
        }
        return nullptr;
    }

    Urdf parse_urdf(std::string_view xml, const std::string& source) {
        tinyxml2::XMLDocument doc;
        if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
            fail(source, "line " + std::to_string(doc.ErrorLineNum()), std::string("malformed XML: ") + doc.ErrorStr());
        }
        const auto* robot = doc.FirstChildElement("robot");
        if (robot == nullptr) {
            fail(source, "document", "no <robot> element (is this a URDF file?)");
        }
        Urdf urdf;
        urdf.source = source;
        urdf.name   = robot->Attribute("name") == nullptr ? "" : robot->Attribute("name");

        // links and joints, each named once
        std::set<std::string> names;
        for (const auto* e = robot->FirstChildElement("link"); e != nullptr; e = e->NextSiblingElement("link")) {
            if (e->Attribute("name") == nullptr) {
                fail(source, "<link>", "has no name");
            }
            if (!names.insert(e->Attribute("name")).second) {
                fail(source, std::string("<link name=\"") + e->Attribute("name") + "\">", "defined twice");
            }
            urdf.links.push_back(read_link(e, source));
        }
        for (const auto* e = robot->FirstChildElement("joint"); e != nullptr; e = e->NextSiblingElement("joint")) {
            if (e->Attribute("name") == nullptr) {
                fail(source, "<joint>", "has no name");
            }
            urdf.joints.push_back(read_joint(e, source));
        }
        if (urdf.links.empty()) {
            fail(source, "<robot>", "has no links");
        }

        // joints connect known links into one tree
        std::set<std::string> children;
        for (const auto& j : urdf.joints) {
            const std::string where = "<joint name=\"" + j.name + "\">";
            if (urdf.link(j.parent) == nullptr) {
                fail(source, where, "parent link '" + j.parent + "' is not defined");
            }
            if (urdf.link(j.child) == nullptr) {
                fail(source, where, "child link '" + j.child + "' is not defined");
            }
            if (!children.insert(j.child).second) {
                fail(source, where, "link '" + j.child + "' has two parents");
            }
        }
        std::vector<std::string> roots;
        for (const auto& l : urdf.links) {
            if (children.count(l.name) == 0) {
                roots.push_back(l.name);
            }
        }
        if (roots.size() != 1) {
            fail(source, "<robot>", "expected one root link, found " + std::to_string(roots.size()));
        }
        urdf.root = roots.front();
        return urdf;
    }

    Urdf load_urdf(const std::filesystem::path& file) {
        std::ifstream in(file, std::ios::binary);
        if (!in) {
            throw Error(file.string() + ": cannot read robot file (does it exist?)");
        }
        std::ostringstream text;
        text << in.rdbuf();
        return parse_urdf(text.str(), file.string());
    }

}  // namespace kestrel::sim
