// SPDX-License-Identifier: MIT
#include "kestrel/kinematics/UrdfParser.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <tinyxml2.h>

namespace kestrel::kinematics {

    namespace {

        /// error prefix naming the file, line and element
        std::string where(const std::string& source, const tinyxml2::XMLElement* e, const std::string& what) {
            return source + ":" + std::to_string(e->GetLineNum()) + ": " + what;
        }

        double parse_number(const std::string& source,
                            const tinyxml2::XMLElement* e,
                            const std::string& element_name,
                            const char* attribute,
                            std::string_view text) {
            // from_chars: locale independent and strict, so "1.0abc" and "" fail
            double value   = 0.0;
            const auto* b  = text.data();
            const auto* en = text.data() + text.size();
            if (!text.empty() && *b == '+') {
                ++b;
            }
            auto [ptr, ec] = std::from_chars(b, en, value);
            if (ec != std::errc() || ptr != en || !std::isfinite(value)) {
                throw ModelError(where(source,
                                       e,
                                       element_name + " attribute '" + attribute + "': expected a number, got '" +
                                           std::string(text) + "'"));
            }
            return value;
        }

        double number_attribute(const std::string& source,
                                const tinyxml2::XMLElement* e,
                                const std::string& element_name,
                                const char* attribute) {
            const char* text = e->Attribute(attribute);
            if (text == nullptr) {
                throw ModelError(where(source, e, element_name + ": missing attribute '" + attribute + "'"));
            }
            return parse_number(source, e, element_name, attribute, text);
        }

        Eigen::Vector3d vector_attribute(const std::string& source,
                                         const tinyxml2::XMLElement* e,
                                         const std::string& element_name,
                                         const char* attribute,
                                         const Eigen::Vector3d& fallback) {
            const char* text = e->Attribute(attribute);
            if (text == nullptr) {
                return fallback;
            }
            // split on whitespace; exactly three numbers
            std::istringstream in(text);
            std::string token;
            Eigen::Vector3d v;
            int n = 0;
            while (in >> token) {
                if (n == 3) {
                    throw ModelError(
                        where(source,
                              e,
                              element_name + " attribute '" + attribute + "': expected 3 numbers, got '" + text + "'"));
                }
                v[n++] = parse_number(source, e, element_name, attribute, token);
            }
            if (n != 3) {
                throw ModelError(
                    where(source,
                          e,
                          element_name + " attribute '" + attribute + "': expected 3 numbers, got '" + text + "'"));
            }
            return v;
        }

        Eigen::Matrix3d rpy_to_matrix(const Eigen::Vector3d& rpy) {
            // URDF fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)
            return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                .toRotationMatrix();
        }

        void read_origin(const std::string& source,
                         const tinyxml2::XMLElement* parent,
                         const std::string& owner,
                         Eigen::Matrix3d& R,
                         Eigen::Vector3d& r) {
            R                  = Eigen::Matrix3d::Identity();
            r                  = Eigen::Vector3d::Zero();
            const auto* origin = parent->FirstChildElement("origin");
            if (origin != nullptr) {
                const std::string name = owner + " <origin>";
                r                      = vector_attribute(source, origin, name, "xyz", Eigen::Vector3d::Zero());
                R = rpy_to_matrix(vector_attribute(source, origin, name, "rpy", Eigen::Vector3d::Zero()));
            }
        }

        void read_inertial(const std::string& source, const tinyxml2::XMLElement* le, Link& link) {
            const auto* inertial = le->FirstChildElement("inertial");
            if (inertial == nullptr) {
                return;
            }
            const std::string owner = "link '" + link.name + "' <inertial>";
            Eigen::Matrix3d R;
            read_origin(source, inertial, owner, R, link.rCLl);
            const auto* mass = inertial->FirstChildElement("mass");
            if (mass == nullptr) {
                throw ModelError(where(source, inertial, owner + ": missing <mass>"));
            }
            link.mass = number_attribute(source, mass, owner + " <mass>", "value");
            if (link.mass < 0.0) {
                throw ModelError(
                    where(source, mass, owner + " <mass>: expected a mass >= 0 kg, got " + std::to_string(link.mass)));
            }
            const auto* ie = inertial->FirstChildElement("inertia");
            if (ie == nullptr) {
                throw ModelError(where(source, inertial, owner + ": missing <inertia>"));
            }
            const std::string iname = owner + " <inertia>";
            Eigen::Matrix3d I;
            I(0, 0) = number_attribute(source, ie, iname, "ixx");
            I(1, 1) = number_attribute(source, ie, iname, "iyy");
            I(2, 2) = number_attribute(source, ie, iname, "izz");
            I(0, 1) = I(1, 0) = number_attribute(source, ie, iname, "ixy");
            I(0, 2) = I(2, 0) = number_attribute(source, ie, iname, "ixz");
            I(1, 2) = I(2, 1) = number_attribute(source, ie, iname, "iyz");
            // a physical inertia is positive semi-definite and obeys the triangle inequality of its principal
            // moments; the tolerance absorbs rounding in exported files
            const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
            const double tol         = 1e-12 + 1e-6 * std::abs(ev.maxCoeff());
            if (ev.minCoeff() < -tol || ev[0] + ev[1] < ev[2] - tol) {
                std::ostringstream msg;
                msg << iname << ": inertia must be positive semi-definite with principal moments obeying "
                    << "I1 + I2 >= I3, got principal moments " << ev.transpose();
                throw ModelError(where(source, ie, msg.str()));
            }
            // the inertial frame may be rotated: express the tensor in link axes
            link.inertia = R * I * R.transpose();
        }

        void read_collisions(const std::string& source, const tinyxml2::XMLElement* le, Link& link) {
            // boxes are what the simulator collides with; the other URDF shapes are skipped, an empty one is an error
            for (const auto* ce = le->FirstChildElement("collision"); ce != nullptr;
                 ce             = ce->NextSiblingElement("collision")) {
                const std::string owner = "link '" + link.name + "' <collision>";
                const auto* geometry    = ce->FirstChildElement("geometry");
                if (geometry == nullptr || geometry->FirstChildElement() == nullptr) {
                    throw ModelError(where(source, ce, owner + ": missing <geometry> with a shape"));
                }
                const auto* box = geometry->FirstChildElement("box");
                if (box == nullptr) {
                    continue;
                }
                const std::string bname = owner + " <box>";
                if (box->Attribute("size") == nullptr) {
                    throw ModelError(where(source, box, bname + ": missing attribute 'size'"));
                }
                CollisionBox b;
                read_origin(source, ce, owner, b.Rlb, b.rBLl);
                b.size = vector_attribute(source, box, bname, "size", Eigen::Vector3d::Zero());
                if ((b.size.array() < 0.0).any()) {
                    std::ostringstream msg;
                    msg << bname << ": expected edge lengths >= 0 m, got size '" << box->Attribute("size") << "'";
                    throw ModelError(where(source, box, msg.str()));
                }
                link.collision_boxes.push_back(b);
            }
        }

        struct JointRecord {
            const tinyxml2::XMLElement* element;
            std::string name;
            std::string parent;
            std::string child;
        };

    }  // namespace

    RobotModel parse_urdf_string(std::string_view text, const std::string& source) {
        if (text.size() > MAX_URDF_BYTES) {
            throw ModelError(source + ": more than the " + std::to_string(MAX_URDF_BYTES) + " bytes a URDF may hold");
        }
        tinyxml2::XMLDocument doc;
        if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
            throw ModelError(source + ":" + std::to_string(doc.ErrorLineNum()) +
                             ": not well-formed XML: " + doc.ErrorStr());
        }
        const auto* robot = doc.RootElement();
        if (robot == nullptr || std::string_view(robot->Name()) != "robot") {
            throw ModelError(source + ": expected a <robot> root element");
        }
        const char* robot_name = robot->Attribute("name");
        const std::string name = robot_name != nullptr ? robot_name : "";

        // links by name, in file order
        std::vector<Link> raw_links;
        std::vector<const tinyxml2::XMLElement*> link_elements;
        std::map<std::string, int> link_ids;
        for (const auto* le = robot->FirstChildElement("link"); le != nullptr; le = le->NextSiblingElement("link")) {
            const char* ln = le->Attribute("name");
            if (ln == nullptr || *ln == '\0') {
                throw ModelError(where(source, le, "<link>: missing attribute 'name'"));
            }
            if (link_ids.size() >= MAX_URDF_LINKS) {
                throw ModelError(where(source, le, "more than " + std::to_string(MAX_URDF_LINKS) + " links"));
            }
            if (link_ids.count(ln) != 0) {
                throw ModelError(where(source, le, "link '" + std::string(ln) + "' is defined twice"));
            }
            Link link;
            link.name = ln;
            read_inertial(source, le, link);
            read_collisions(source, le, link);
            link_ids[ln] = static_cast<int>(raw_links.size());
            raw_links.push_back(std::move(link));
            link_elements.push_back(le);
        }
        if (raw_links.empty()) {
            throw ModelError(source + ": robot '" + name + "' has no <link>");
        }

        // joints: each child link gets exactly one parent
        std::vector<int> parent_of(raw_links.size(), -1);
        std::vector<std::vector<int>> children_of(raw_links.size());
        std::map<std::string, int> joint_names;
        for (const auto* je = robot->FirstChildElement("joint"); je != nullptr; je = je->NextSiblingElement("joint")) {
            const char* jn = je->Attribute("name");
            if (jn == nullptr || *jn == '\0') {
                throw ModelError(where(source, je, "<joint>: missing attribute 'name'"));
            }
            const std::string owner = "joint '" + std::string(jn) + "'";
            if (joint_names.count(jn) != 0) {
                throw ModelError(where(source, je, owner + " is defined twice"));
            }
            joint_names[jn]  = 1;
            const char* type = je->Attribute("type");
            if (type == nullptr) {
                throw ModelError(where(source, je, owner + ": missing attribute 'type'"));
            }
            const std::string_view t(type);
            JointType jt{};
            if (t == "fixed") {
                jt = JointType::FIXED;
            } else if (t == "revolute") {
                jt = JointType::REVOLUTE;
            } else if (t == "continuous") {
                jt = JointType::CONTINUOUS;
            } else if (t == "prismatic") {
                jt = JointType::PRISMATIC;
            } else if (t == "floating") {
                jt = JointType::FLOATING;
            } else {
                throw ModelError(where(source,
                                       je,
                                       owner + ": unknown joint type '" + std::string(t) +
                                           "' (expected revolute, continuous, prismatic, fixed or floating)"));
            }
            const auto link_ref = [&](const char* tag) {
                const auto* e = je->FirstChildElement(tag);
                const char* l = e != nullptr ? e->Attribute("link") : nullptr;
                if (l == nullptr) {
                    throw ModelError(where(source, je, owner + ": missing <" + tag + " link=...>"));
                }
                const auto it = link_ids.find(l);
                if (it == link_ids.end()) {
                    throw ModelError(where(source, e, owner + ": " + tag + " link '" + l + "' does not exist"));
                }
                return it->second;
            };
            const int p = link_ref("parent");
            const int c = link_ref("child");
            Link& child = raw_links[static_cast<std::size_t>(c)];
            if (parent_of[static_cast<std::size_t>(c)] != -1) {
                throw ModelError(
                    where(source,
                          je,
                          owner + ": link '" + child.name + "' already has parent joint '" + child.joint_name + "'"));
            }
            if (p == c) {
                throw ModelError(where(source, je, owner + ": link '" + child.name + "' cannot be its own parent"));
            }
            parent_of[static_cast<std::size_t>(c)] = p;
            children_of[static_cast<std::size_t>(p)].push_back(c);
            child.joint_name = jn;
            child.joint_type = jt;
            read_origin(source, je, owner, child.Rpj, child.rJPp);
            if (const auto* axis = je->FirstChildElement("axis"); axis != nullptr) {
                child.axis = vector_attribute(source, axis, owner + " <axis>", "xyz", Eigen::Vector3d::UnitX());
                if (!(child.axis.norm() > 1e-12)) {
                    throw ModelError(where(source, axis, owner + " <axis>: expected a non-zero vector"));
                }
            } else {
                child.axis = Eigen::Vector3d::UnitX();  // the URDF default
            }
            if (const auto* limit = je->FirstChildElement("limit"); limit != nullptr) {
                const std::string lname = owner + " <limit>";
                const auto optional     = [&](const char* attr, double& out) {
                    if (limit->Attribute(attr) != nullptr) {
                        out = number_attribute(source, limit, lname, attr);
                    }
                };
                optional("lower", child.limits.lower);
                optional("upper", child.limits.upper);
                optional("effort", child.limits.effort);
                optional("velocity", child.limits.velocity);
                if (child.limits.lower > child.limits.upper) {
                    throw ModelError(where(source, limit, lname + ": lower > upper"));
                }
            }
            if (jt == JointType::CONTINUOUS || jt == JointType::FLOATING || jt == JointType::FIXED) {
                child.limits.lower = -std::numeric_limits<double>::infinity();
                child.limits.upper = std::numeric_limits<double>::infinity();
            }
        }

        // exactly one root; every other link must hang below it (anything unreachable sits on a cycle)
        int root = -1;
        for (std::size_t i = 0; i < raw_links.size(); ++i) {
            if (parent_of[i] == -1) {
                if (root != -1) {
                    throw ModelError(where(source,
                                           link_elements[i],
                                           "robot '" + name + "' has two root links, '" +
                                               raw_links[static_cast<std::size_t>(root)].name + "' and '" +
                                               raw_links[i].name + "'"));
                }
                root = static_cast<int>(i);
            }
        }
        if (root == -1) {
            throw ModelError(source + ": robot '" + name + "': the joints form a cycle (no root link)");
        }
        std::vector<int> order;
        std::vector<int> new_index(raw_links.size(), -1);
        std::vector<int> stack{root};
        while (!stack.empty()) {
            const int i = stack.back();
            stack.pop_back();
            new_index[static_cast<std::size_t>(i)] = static_cast<int>(order.size());
            order.push_back(i);
            const auto& ch = children_of[static_cast<std::size_t>(i)];
            for (auto it = ch.rbegin(); it != ch.rend(); ++it) {
                stack.push_back(*it);
            }
        }
        if (order.size() != raw_links.size()) {
            for (std::size_t i = 0; i < raw_links.size(); ++i) {
                if (new_index[i] == -1) {
                    throw ModelError(
                        where(source, link_elements[i], "link '" + raw_links[i].name + "' is on a cycle of joints"));
                }
            }
        }

        // depth-first order: parents first, q in MuJoCo's order
        std::vector<Link> links;
        links.reserve(order.size());
        for (int old : order) {
            Link l      = std::move(raw_links[static_cast<std::size_t>(old)]);
            const int p = parent_of[static_cast<std::size_t>(old)];
            l.parent    = p >= 0 ? new_index[static_cast<std::size_t>(p)] : -1;
            links.push_back(std::move(l));
        }
        return RobotModel(name, std::move(links), source);
    }

    RobotModel parse_urdf_file(const std::filesystem::path& path) {
        // the configuration rules: a regular file of bounded size, never a directory read as an empty document
        std::error_code error;
        const auto type = std::filesystem::status(path, error).type();
        if (type == std::filesystem::file_type::not_found) {
            throw ModelError(path.string() + ": no such file, expected a URDF file");
        }
        if (type == std::filesystem::file_type::directory) {
            throw ModelError(path.string() + ": is a directory, expected a URDF file");
        }
        if (type != std::filesystem::file_type::regular) {
            throw ModelError(path.string() + ": is not a regular file, expected a URDF file");
        }
        const auto size = std::filesystem::file_size(path, error);
        if (error || size > MAX_URDF_BYTES) {
            throw ModelError(path.string() + ": is " + std::to_string(size) + " bytes, more than the " +
                             std::to_string(MAX_URDF_BYTES) + " a URDF file may hold");
        }
        std::ifstream in(path, std::ios::binary);
        if (!in) {
            throw ModelError(path.string() + ": cannot open URDF file");
        }
        std::string text(static_cast<std::size_t>(size), '\0');
        in.read(text.data(), static_cast<std::streamsize>(text.size()));
        text.resize(static_cast<std::size_t>(in.gcount()));
        try {
            return parse_urdf_string(text, path.string());
        } catch (const std::bad_alloc&) {
            throw ModelError(path.string() + ": too large to load (out of memory)");
        }
    }

}  // namespace kestrel::kinematics
