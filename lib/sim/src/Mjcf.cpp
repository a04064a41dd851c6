// SPDX-License-Identifier: MIT
#include "kestrel/sim/Mjcf.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <set>
#include <sstream>
#include <string_view>

#include <Eigen/Geometry>

#include "Convention.hpp"
#include "kestrel/sim/Error.hpp"

namespace kestrel::sim {

    namespace {

        // numbers in full precision so the compiled model equals the description exactly
        struct Writer {
            std::ostringstream out;
            Writer() { out.precision(17); }
            template <typename T>
            Writer& operator<<(const T& v) {
                out << v;
                return *this;
            }
        };

        // a string as an XML attribute value: every character that could end or change it escaped
        std::string esc(std::string_view text) {
            std::string out;
            out.reserve(text.size());
            for (const char c : text) {
                switch (c) {
                    case '&':
                        out += "&amp;";
                        break;
                    case '<':
                        out += "&lt;";
                        break;
                    case '>':
                        out += "&gt;";
                        break;
                    case '"':
                        out += "&quot;";
                        break;
                    case '\'':
                        out += "&apos;";
                        break;
                    default:
                        out += c;
                }
            }
            return out;
        }

        // names reach MuJoCo through XML, which turns control characters into spaces (or refuses them), so a
        // lookup by the name would fail later; refuse them here, naming where the name came from
        void check_name(const std::string& name, const std::string& where) {
            for (const char c : name) {
                const auto u = static_cast<unsigned char>(c);
                if (u < 0x20 || u == 0x7f) {
                    std::string shown;
                    for (const char d : name) {
                        const auto v = static_cast<unsigned char>(d);
                        shown += (v < 0x20 || v == 0x7f)
                                     ? std::string("\\x") + "0123456789abcdef"[v >> 4] + "0123456789abcdef"[v & 15]
                                     : std::string(1, d);
                    }
                    std::string what = where;
                    what.append(" '").append(shown).append("': names must not hold control characters");
                    throw Error(what);
                }
            }
        }

        // depth of a link in the tree (the root is 0)
        int depth_of(const kinematics::RobotModel& model, int link) {
            int depth = 0;
            for (int l = link; model.link(l).parent >= 0; l = model.link(l).parent) {
                ++depth;
            }
            return depth;
        }

        std::string vec(const Eigen::Vector3d& v) {
            std::ostringstream o;
            o.precision(17);
            o << v.x() << ' ' << v.y() << ' ' << v.z();
            return o.str();
        }

        std::string quat(const Eigen::Matrix3d& R) {
            const Eigen::Quaterniond q(R);
            std::ostringstream o;
            o.precision(17);
            o << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z();
            return o.str();
        }

        struct RobotWriter {
            const WorldDescription& world;
            const RobotSpec& spec;
            const RobotPlacement& placement;
            int index;
            Writer& xml;
            std::set<std::string> servo_joints;

            int contype() const { return 1 << (FIRST_ROBOT_BIT + index); }
            int conaffinity() const {
                int others = 0;
                for (int i = 0; i < static_cast<int>(world.robots.size()); ++i) {
                    if (i != index) {
                        others |= 1 << (FIRST_ROBOT_BIT + i);
                    }
                }
                return CONTACT_FLOOR | CONTACT_BALL | CONTACT_GOAL | others;
            }
            /// the prefixed name, escaped for an attribute value
            std::string name(const std::string& n) const { return esc(placement.prefix + n); }

            const ServoSpec* servo(const std::string& joint) const {
                for (const auto& s : spec.servos) {
                    if (s.joint == joint) {
                        return &s;
                    }
                }
                return nullptr;
            }

            const kinematics::RobotModel& model() const { return *spec.model; }

            void link(int index, int depth) {
                const kinematics::Link& l = model().link(index);
                const std::string indent(static_cast<std::size_t>(depth * 2), ' ');

                // mass properties; the URDF's massless frames (soles, cameras) get none
                if (l.mass > 1e-9) {
                    const Eigen::Matrix3d& I = l.inertia;
                    xml << indent << "<inertial pos=\"" << vec(l.rCLl) << "\" mass=\"" << l.mass << "\" fullinertia=\""
                        << I(0, 0) << ' ' << I(1, 1) << ' ' << I(2, 2) << ' ' << I(0, 1) << ' ' << I(0, 2) << ' '
                        << I(1, 2) << "\"/>\n";
                }

                // collision boxes, which are also what is drawn; the torso and head carry the team colour
                const bool foot       = l.name == spec.foot_links[0] || l.name == spec.foot_links[1];
                const bool team_part  = index == 0 || l.name.find("head") != std::string::npos;
                const char* team_rgba = placement.team == Team::RED ? "0.85 0.15 0.15 1" : "0.15 0.3 0.9 1";
                int box_index         = 0;
                for (const auto& b : l.collision_boxes) {
                    if (b.size.minCoeff() < 1e-3) {
                        continue;  // placeholder boxes of massless frames
                    }
                    xml << indent << "<geom name=\"" << name(l.name) << "_box" << box_index++
                        << "\" type=\"box\" size=\"" << vec(b.size / 2.0) << "\" pos=\"" << vec(b.rBLl) << "\" quat=\""
                        << quat(b.Rlb) << "\" contype=\"" << contype() << "\" conaffinity=\"" << conaffinity()
                        << "\" condim=\"3\" friction=\"" << (foot ? spec.foot_friction : 0.8)
                        << " 0.005 0.0001\" rgba=\"" << (team_part ? team_rgba : "0.25 0.25 0.27 1") << "\"/>\n";
                }

                // sensors' sites: the IMU at its link's origin, touch zones at the sole corners of each foot box
                if (l.name == spec.imu_link) {
                    xml << indent << "<site name=\"" << name("imu") << "\" size=\"0.01\"/>\n";
                }
                for (int side = 0; side < 2; ++side) {
                    if (l.name == spec.foot_links[side]) {
                        foot_sites(index, side, indent);
                    }
                }

                // the head camera sits in its own link's frame
                if (l.name == spec.camera_link) {
                    const double fovy = 2.0 * std::atan(0.5 * spec.lens.height / spec.lens.focal_length);
                    xml << indent << "<camera name=\"" << name("camera") << "\" pos=\"0 0 0\" quat=\""
                        << quat(detail::mujoco_camera_in_c()) << "\" fovy=\"" << fovy * 180.0 / std::numbers::pi
                        << "\"/>\n";
                }

                // children, each in the frame of its joint
                for (const int c : l.children) {
                    const kinematics::Link& child = model().link(c);  // holds its joint to l
                    xml << indent << "<body name=\"" << name(child.name) << "\" pos=\"" << vec(child.rJPp)
                        << "\" quat=\"" << quat(child.Rpj) << "\">\n";
                    if (child.joint_type != kinematics::JointType::FIXED) {
                        xml << indent << "  <joint name=\"" << name(child.joint_name) << "\" type=\"hinge\" axis=\""
                            << vec(child.axis) << "\"";
                        if (const ServoSpec* s = servo(child.joint_name)) {
                            const auto& p = s->parameters;
                            xml << " range=\"" << s->lower << ' ' << s->upper << "\" armature=\"" << p.armature
                                << "\" damping=\"" << p.damping << "\" frictionloss=\"" << p.frictionloss << "\"";
                        } else if (child.joint_type == kinematics::JointType::REVOLUTE &&
                                   std::isfinite(child.limits.lower) && std::isfinite(child.limits.upper)) {
                            xml << " range=\"" << child.limits.lower << ' ' << child.limits.upper << "\"";
                        }
                        xml << "/>\n";
                    }
                    link(c, depth + 1);
                    xml << indent << "</body>\n";
                }
            }

            // four touch zones at the bottom corners of the foot box, named in the sole frame
            void foot_sites(int index, int side, const std::string& indent) {
                const kinematics::Link& l = model().link(index);
                const auto sole_index     = model().find_link(spec.sole_links[side]);
                if (!sole_index || model().link(*sole_index).parent != index ||
                    model().link(*sole_index).joint_type != kinematics::JointType::FIXED) {
                    throw Error(model().source() + ": sole link '" + spec.sole_links[side] +
                                "' must be fixed to foot link '" + l.name + "'");
                }
                const kinematics::CollisionBox* box = nullptr;
                for (const auto& b : l.collision_boxes) {
                    if (box == nullptr || b.size.prod() > box->size.prod()) {
                        box = &b;
                    }
                }
                if (box == nullptr) {
                    throw Error(model().source() + ": foot link '" + l.name + "' has no collision box");
                }
                // corners in the sole frame; the four lowest are the sole's
                const kinematics::Link& sole = model().link(*sole_index);
                Eigen::Isometry3d Hls        = Eigen::Isometry3d::Identity();
                Hls.linear()                 = sole.Rpj;
                Hls.translation()            = sole.rJPp;
                const Eigen::Isometry3d Hsl  = Hls.inverse();
                Eigen::Isometry3d Hlb        = Eigen::Isometry3d::Identity();
                Hlb.linear()                 = box->Rlb;
                Hlb.translation()            = box->rBLl;
                std::vector<Eigen::Vector3d> corners;
                for (int c = 0; c < 8; ++c) {
                    const Eigen::Vector3d sign((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1);
                    corners.push_back(Hlb * (0.5 * box->size.cwiseProduct(sign)));
                }
                std::sort(corners.begin(), corners.end(), [&](const auto& a, const auto& b) {
                    return (Hsl * a).z() < (Hsl * b).z();
                });
                const Eigen::Vector3d centre = Hsl * box->rBLl;
                const std::string foot       = side == 0 ? "left_foot_" : "right_foot_";
                for (int c = 0; c < 4; ++c) {
                    const Eigen::Vector3d rSs = Hsl * corners[static_cast<std::size_t>(c)];
                    const std::string corner =
                        std::string(rSs.x() > centre.x() ? "f" : "b") + (rSs.y() > centre.y() ? "l" : "r");
                    xml << indent << "<site name=\"" << name(foot + corner)
                        << "\" type=\"sphere\" size=\"0.015\" pos=\"" << vec(corners[static_cast<std::size_t>(c)])
                        << "\" rgba=\"1 1 0 0.3\" group=\"4\"/>\n";
                }
            }
        };

        void goals(Writer& xml, const field::FieldModel& model) {
            const auto& f    = model.description();
            const double d   = f.goal.post_diameter;
            const double top = f.goal.crossbar_height + d;  // top of the crossbar
            int index        = 0;
            for (const double sx : {1.0, -1.0}) {
                const std::string side = sx > 0 ? "own" : "opponent";
                const double x         = sx * f.length / 2.0;
                const double y         = f.goal.width / 2.0 + d / 2.0;
                const std::string attr =
                    "\" contype=\"" + std::to_string(CONTACT_GOAL) + "\" conaffinity=\"0\" rgba=\"1 1 1 1\"/>\n";
                // posts and crossbar, white cylinders
                for (const double sy : {-1.0, 1.0}) {
                    xml << "    <geom name=\"goal_post_" << side << (sy < 0 ? "_right" : "_left")
                        << "\" type=\"cylinder\" size=\"" << d / 2.0 << ' ' << top / 2.0 << "\" pos=\"" << x << ' '
                        << sy * y << ' ' << top / 2.0 << attr;
                }
                xml << "    <geom name=\"goal_bar_" << side << "\" type=\"cylinder\" fromto=\"" << x << ' ' << -y << ' '
                    << top - d / 2.0 << ' ' << x << ' ' << y << ' ' << top - d / 2.0 << "\" size=\"" << d / 2.0 << attr;
                // net: back, two sides and roof, thin translucent boxes that stop the ball
                const double depth    = f.goal.depth;
                const double back     = x + sx * (depth + d / 2.0);
                const std::string net = "\" contype=\"" + std::to_string(CONTACT_GOAL) +
                                        "\" conaffinity=\"0\" group=\"" + std::to_string(NET_GROUP) +
                                        "\" rgba=\"0.9 0.9 0.9 0.35\"/>\n";
                xml << "    <geom name=\"net_" << side << "_back\" type=\"box\" size=\"0.005 " << y << ' ' << top / 2.0
                    << "\" pos=\"" << back << " 0 " << top / 2.0 << net;
                for (const double sy : {-1.0, 1.0}) {
                    xml << "    <geom name=\"net_" << side << "_side" << index++ << "\" type=\"box\" size=\""
                        << (depth + d / 2.0) / 2.0 << " 0.005 " << top / 2.0 << "\" pos=\"" << (x + back) / 2.0 << ' '
                        << sy * y << ' ' << top / 2.0 << net;
                }
                xml << "    <geom name=\"net_" << side << "_roof\" type=\"box\" size=\"" << (depth + d / 2.0) / 2.0
                    << ' ' << y << " 0.005\" pos=\"" << (x + back) / 2.0 << " 0 " << top << net;
            }
        }

        // a camera at `pos` looking at `target`, as MJCF xyaxes (image right, image up)
        std::string look_at(const Eigen::Vector3d& pos, const Eigen::Vector3d& target) {
            const Eigen::Vector3d forward = (target - pos).normalized();
            const Eigen::Vector3d right   = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
            const Eigen::Vector3d up      = right.cross(forward);
            return vec(right) + ' ' + vec(up);
        }

    }  // namespace

    double field_texel(const field::FieldModel& model) {
        // FIELD_TEXEL, or coarser where the ground would need more texels than the bounds allow
        const Eigen::Vector2d half = model.ground_half_extents();
        const double side          = 2.0 * std::max(half.x(), half.y()) / MAX_FIELD_TEXTURE_SIDE;
        const double area          = std::sqrt(4.0 * half.x() * half.y() / static_cast<double>(MAX_FIELD_TEXELS));
        return std::max({FIELD_TEXEL, side * (1.0 + 1e-9), area * (1.0 + 1e-9)});
    }

    std::vector<std::uint8_t> field_texture(const field::FieldModel& model) {
        const Eigen::Vector2d half = model.ground_half_extents();
        const double texel         = field_texel(model);
        const int width            = std::max(1, static_cast<int>(std::lround(2.0 * half.x() / texel)));
        const int height           = std::max(1, static_cast<int>(std::lround(2.0 * half.y() / texel)));
        std::vector<std::uint8_t> tex(8 + 3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
        std::memcpy(tex.data(), &width, 4);
        std::memcpy(tex.data() + 4, &height, 4);

        // grass everywhere, then line coverage per texel from 4 x 4 samples, primitive by primitive near each line
        const std::uint8_t grass[3] = {34, 110, 38};
        const double half_line      = model.description().line_width / 2.0;
        std::vector<float> coverage(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0.0F);
        auto texel_centre = [&](int col, int row) {
            return Eigen::Vector2d(-half.x() + (col + 0.5) * texel, half.y() - (row + 0.5) * texel);
        };
        auto paint = [&](double x0, double y0, double x1, double y1, const auto& distance_to) {
            const int c0 = std::max(0, static_cast<int>(std::floor((x0 + half.x()) / texel)) - 1);
            const int c1 = std::min(width - 1, static_cast<int>(std::ceil((x1 + half.x()) / texel)) + 1);
            const int r0 = std::max(0, static_cast<int>(std::floor((half.y() - y1) / texel)) - 1);
            const int r1 = std::min(height - 1, static_cast<int>(std::ceil((half.y() - y0) / texel)) + 1);
            for (int r = r0; r <= r1; ++r) {
                for (int c = c0; c <= c1; ++c) {
                    auto& cov = coverage[static_cast<std::size_t>(r) * static_cast<std::size_t>(width) +
                                         static_cast<std::size_t>(c)];
                    if (cov >= 1.0F) {
                        continue;
                    }
                    const Eigen::Vector2d centre = texel_centre(c, r);
                    int inside                   = 0;
                    for (int sy = 0; sy < 4; ++sy) {
                        for (int sx = 0; sx < 4; ++sx) {
                            const Eigen::Vector2d p =
                                centre + texel * Eigen::Vector2d((sx - 1.5) / 4.0, (sy - 1.5) / 4.0);
                            inside += distance_to(p) <= half_line ? 1 : 0;
                        }
                    }
                    cov = std::max(cov, static_cast<float>(inside) / 16.0F);
                }
            }
        };
        for (const auto& s : model.segments()) {
            paint(std::min(s.rAFf.x(), s.rBFf.x()) - half_line,
                  std::min(s.rAFf.y(), s.rBFf.y()) - half_line,
                  std::max(s.rAFf.x(), s.rBFf.x()) + half_line,
                  std::max(s.rAFf.y(), s.rBFf.y()) + half_line,
                  [&s](const Eigen::Vector2d& p) { return field::distance(s, p); });
        }
        for (const auto& a : model.arcs()) {
            // the annulus only, in small angular pieces, so the circle's inside is not sampled
            const int pieces = 720;
            for (int k = 0; k < pieces; ++k) {
                const double t0 = a.start_angle + (a.end_angle - a.start_angle) * k / pieces;
                const double t1 = a.start_angle + (a.end_angle - a.start_angle) * (k + 1) / pieces;
                double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
                for (const double t : {t0, t1}) {
                    for (const double r : {a.radius - half_line, a.radius + half_line}) {
                        x0 = std::min(x0, a.rCFf.x() + r * std::cos(t));
                        x1 = std::max(x1, a.rCFf.x() + r * std::cos(t));
                        y0 = std::min(y0, a.rCFf.y() + r * std::sin(t));
                        y1 = std::max(y1, a.rCFf.y() + r * std::sin(t));
                    }
                }
                paint(x0, y0, x1, y1, [&a](const Eigen::Vector2d& p) { return field::distance(a, p); });
            }
        }
        for (std::size_t i = 0; i < coverage.size(); ++i) {
            for (int ch = 0; ch < 3; ++ch) {
                const double v                                = grass[ch] + (245.0 - grass[ch]) * coverage[i];
                tex[8 + 3 * i + static_cast<std::size_t>(ch)] = static_cast<std::uint8_t>(std::lround(v));
            }
        }
        return tex;
    }

    std::string build_mjcf(const WorldDescription& world) {
        const field::FieldModel model(world.field);
        const auto& f              = world.field;
        const Eigen::Vector2d half = model.ground_half_extents();

        // what cannot be simulated is refused before MuJoCo sees it
        if (!(world.timestep > 0.0 && world.timestep <= 0.02)) {
            throw Error("world.timestep: expected 0 < timestep <= 0.02 s, got " + std::to_string(world.timestep));
        }
        if (world.robots.size() > static_cast<std::size_t>(MAX_ROBOTS)) {
            throw Error("world.robots: at most " + std::to_string(MAX_ROBOTS) + " robots, got " +
                        std::to_string(world.robots.size()));
        }
        if (!(world.ball.radius > 0.0 && world.ball.mass > 0.0)) {
            throw Error("world.ball: radius and mass must be positive");
        }
        if (world.overview_width < 1 || world.overview_height < 1 || world.overview_width > MAX_IMAGE_SIDE ||
            world.overview_height > MAX_IMAGE_SIDE) {
            throw Error("world.overview_width x overview_height: expected 1 to " + std::to_string(MAX_IMAGE_SIDE) +
                        " px each, got " + std::to_string(world.overview_width) + " x " +
                        std::to_string(world.overview_height));
        }
        if (!world.ball_position.allFinite()) {
            throw Error("world.ball_position: expected finite coordinates");
        }
        if (!(world.solver_iterations >= 1 && world.solver_iterations <= 1000)) {
            throw Error("world.solver_iterations: expected 1 to 1000, got " + std::to_string(world.solver_iterations));
        }
        std::set<std::string> prefixes;
        for (std::size_t i = 0; i < world.robots.size(); ++i) {
            const auto& r = world.robots[i];
            check_name(r.prefix, "world.robots[" + std::to_string(i) + "].prefix");
            if (r.prefix.empty() || !prefixes.insert(r.prefix).second) {
                throw Error("world.robots: prefix '" + r.prefix + "' is empty or used twice");
            }
            if (!r.pose.allFinite()) {
                throw Error("world.robots[" + r.prefix + "].pose: expected finite x, y and yaw");
            }
            if (!r.joints.empty() && r.joints.size() != world.robot.servos.size()) {
                throw Error("world.robots[" + r.prefix + "].joints: expected " +
                            std::to_string(world.robot.servos.size()) + " angles, got " +
                            std::to_string(r.joints.size()));
            }
        }
        if (!world.robots.empty()) {
            if (world.robot.servos.empty()) {
                throw Error("world.robot: the robot has no servos (was a RobotSpec loaded?)");
            }
            const std::string err = visualmesh::validate(world.robot.lens);
            if (!err.empty()) {
                throw Error("world.robot.lens: " + err);
            }
            const auto& lens = world.robot.lens;
            if (lens.width > MAX_IMAGE_SIDE || lens.height > MAX_IMAGE_SIDE) {
                throw Error("world.robot.lens: at most " + std::to_string(MAX_IMAGE_SIDE) + " px a side, got " +
                            std::to_string(lens.width) + " x " + std::to_string(lens.height));
            }
            if (lens.projection != visualmesh::Projection::RECTILINEAR || lens.k[0] != 0.0 || lens.k[1] != 0.0 ||
                lens.centre[0] != 0.0 || lens.centre[1] != 0.0) {
                throw Error(
                    "world.robot.lens: MuJoCo 2.2.2 renders only rectilinear lenses without distortion or "
                    "centre offset");
            }
            if (world.robot.model == nullptr) {
                throw Error("world.robot: the robot has no model (was a RobotSpec loaded?)");
            }
            const kinematics::RobotModel& robot_model = *world.robot.model;
            // MuJoCo's XML reader nests at most 100 elements deep, and every link is a body inside its parent
            if (robot_model.n_links() > MAX_ROBOT_LINKS ||
                static_cast<int>(world.robot.servos.size()) > MAX_ROBOT_LINKS) {
                throw Error(robot_model.source() + ": " + std::to_string(robot_model.n_links()) + " links and " +
                            std::to_string(world.robot.servos.size()) + " servos; the simulator takes at most " +
                            std::to_string(MAX_ROBOT_LINKS) + " of each");
            }
            for (int l = 0; l < robot_model.n_links(); ++l) {
                const auto& link = robot_model.link(l);
                check_name(link.name, robot_model.source() + ": link");
                check_name(link.joint_name, robot_model.source() + ": joint");
                if (depth_of(robot_model, l) > MAX_ROBOT_DEPTH) {
                    throw Error(robot_model.source() + ": link '" + link.name + "' is " +
                                std::to_string(depth_of(robot_model, l)) +
                                " joints below the root; the simulator takes at most " +
                                std::to_string(MAX_ROBOT_DEPTH));
                }
            }
            for (const auto& s : world.robot.servos) {
                check_name(s.name, robot_model.source() + ": servo");
                if (!std::isfinite(s.lower) || !std::isfinite(s.upper) || !std::isfinite(s.parameters.kp) ||
                    !std::isfinite(s.parameters.kd) || !std::isfinite(s.parameters.force_limit) ||
                    !std::isfinite(s.parameters.armature) || !std::isfinite(s.parameters.damping) ||
                    !std::isfinite(s.parameters.frictionloss)) {
                    throw Error(robot_model.source() + ": servo " + s.name + ": range and parameters must be finite");
                }
            }
            for (const auto& s : world.robot.servos) {
                if (!robot_model.find_joint_link(s.joint)) {
                    throw Error(robot_model.source() + ": servo " + s.name + " drives joint '" + s.joint +
                                "', which the robot does not define");
                }
            }
            // MJCF hinges only: a prismatic or floating joint inside the robot has no simulated counterpart
            for (const auto& l : robot_model.links()) {
                if (l.joint_type == kinematics::JointType::PRISMATIC ||
                    l.joint_type == kinematics::JointType::FLOATING) {
                    throw Error(robot_model.source() + ": joint '" + l.joint_name + "' is " +
                                (l.joint_type == kinematics::JointType::PRISMATIC ? "prismatic" : "floating") +
                                "; the simulator builds revolute, continuous and fixed joints only");
                }
            }
            for (const auto& l : {world.robot.imu_link,
                                  world.robot.camera_link,
                                  world.robot.foot_links[0],
                                  world.robot.foot_links[1],
                                  world.robot.sole_links[0],
                                  world.robot.sole_links[1]}) {
                if (!robot_model.find_link(l)) {
                    throw Error(robot_model.source() + ": link '" + l + "' named by the robot spec is not defined");
                }
            }
        }

        const int n         = static_cast<int>(world.robots.size());
        const int offwidth  = std::max(world.overview_width, world.robots.empty() ? 1 : world.robot.lens.width);
        const int offheight = std::max(world.overview_height, world.robots.empty() ? 1 : world.robot.lens.height);
        Writer xml;
        xml << "<mujoco model=\"kestrel\">\n"
            << "  <compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"false\" balanceinertia=\"true\" "
               "boundmass=\"1e-6\" boundinertia=\"1e-10\"/>\n"
            << "  <option timestep=\"" << world.timestep << "\" iterations=\"" << world.solver_iterations
            << "\" solver=\"Newton\" integrator=\"Euler\" cone=\"pyramidal\"/>\n"
            << "  <size njmax=\"" << 500 + 400 * n << "\" nconmax=\"" << 100 + 100 * n << "\"/>\n"
            << "  <statistic extent=\"10\" center=\"0 0 0.5\"/>\n"
            << "  <visual>\n"
            << "    <global offwidth=\"" << offwidth << "\" offheight=\"" << offheight << "\"/>\n"
            << "    <quality offsamples=\"0\" shadowsize=\"0\"/>\n"
            << "    <map znear=\"0.001\" zfar=\"5\"/>\n"
            << "    <headlight ambient=\"0.35 0.35 0.35\" diffuse=\"0.45 0.45 0.45\" specular=\"0 0 0\"/>\n"
            << "  </visual>\n"
            << "  <asset>\n"
            << "    <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.85 0.9 0.97\" "
               "rgb2=\"0.45 0.6 0.85\" width=\"256\" height=\"256\"/>\n"
            << "    <texture name=\"field\" type=\"2d\" file=\"" << FIELD_TEXTURE_FILE << "\"/>\n"
            << "    <material name=\"field\" texture=\"field\" texrepeat=\"1 1\" specular=\"0\" shininess=\"0\" "
               "reflectance=\"0\"/>\n"
            << "  </asset>\n"
            << "  <worldbody>\n"
            << "    <light name=\"sun\" directional=\"true\" pos=\"0 0 10\" dir=\"0.3 0.2 -1\" diffuse=\"0.5 0.5 0.5\" "
               "specular=\"0 0 0\" castshadow=\"false\"/>\n"
            << "    <geom name=\"floor\" type=\"plane\" size=\"" << half.x() << ' ' << half.y()
            << " 0.1\" material=\"field\" contype=\"" << CONTACT_FLOOR
            << "\" conaffinity=\"0\" condim=\"3\" friction=\"0.5 0.005 0.0001\"/>\n";
        goals(xml, model);

        // the ball: a thin-shelled sphere that rolls (condim 6 gives rolling and spinning friction)
        const auto& b        = world.ball;
        const double inertia = 2.0 / 3.0 * b.mass * b.radius * b.radius;
        int ball_affinity    = CONTACT_FLOOR | CONTACT_GOAL;
        for (int i = 0; i < n; ++i) {
            ball_affinity |= 1 << (FIRST_ROBOT_BIT + i);
        }
        xml << "    <body name=\"ball\" pos=\"" << vec(world.ball_position) << "\">\n"
            << "      <freejoint name=\"ball\"/>\n"
            << "      <inertial pos=\"0 0 0\" mass=\"" << b.mass << "\" diaginertia=\"" << inertia << ' ' << inertia
            << ' ' << inertia << "\"/>\n"
            << "      <geom name=\"ball\" type=\"sphere\" size=\"" << b.radius << "\" contype=\"" << CONTACT_BALL
            << "\" conaffinity=\"" << ball_affinity << "\" condim=\"6\" friction=\"" << b.sliding_friction << ' '
            << b.spinning_friction << ' ' << b.rolling_friction << "\" rgba=\"0.95 0.95 0.95 1\"/>\n"
            << "    </body>\n";

        // robots: the URDF tree under a free joint, with the placement's prefix
        for (int i = 0; i < n; ++i) {
            const auto& p = world.robots[static_cast<std::size_t>(i)];
            RobotWriter robot{world, world.robot, p, i, xml, {}};
            const std::string& root = world.robot.model->link(0).name;
            const Eigen::Matrix3d R = Eigen::AngleAxisd(p.pose.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
            xml << "    <body name=\"" << robot.name(root) << "\" pos=\"" << p.pose.x() << ' ' << p.pose.y()
                << " 1\" quat=\"" << quat(R) << "\">\n"
                << "      <freejoint name=\"" << robot.name("root") << "\"/>\n";
            robot.link(0, 3);
            xml << "    </body>\n";
        }

        // overview camera beside the halfway line, looking at the centre
        const Eigen::Vector3d overview(0.0, -(half.y() + 2.5), 4.0);
        xml << "    <camera name=\"overview\" pos=\"" << vec(overview) << "\" xyaxes=\""
            << look_at(overview, Eigen::Vector3d(0, 0, 0)) << "\" fovy=\"60\"/>\n"
            << "  </worldbody>\n";

        // servos: PD actuators on the joints, force-clamped as a whole; ctrl is the target angle
        if (n > 0) {
            xml << "  <actuator>\n";
            for (const auto& p : world.robots) {
                for (const auto& s : world.robot.servos) {
                    const auto& q = s.parameters;
                    xml << "    <general name=\"" << esc(p.prefix + s.name) << "\" joint=\"" << esc(p.prefix + s.joint)
                        << "\" gainprm=\"" << q.kp << "\" biastype=\"affine\" biasprm=\"0 " << -q.kp << ' ' << -q.kd
                        << "\" forcerange=\"" << -q.force_limit << ' ' << q.force_limit << "\"/>\n";
                }
            }
            xml << "  </actuator>\n  <sensor>\n";
            for (const auto& p : world.robots) {
                const std::string prefix = esc(p.prefix);
                xml << "    <accelerometer name=\"" << prefix << "accelerometer\" site=\"" << prefix << "imu\"/>\n"
                    << "    <gyro name=\"" << prefix << "gyro\" site=\"" << prefix << "imu\"/>\n";
                for (const char* foot : {"left_foot_", "right_foot_"}) {
                    for (const char* corner : {"fl", "fr", "bl", "br"}) {
                        xml << "    <touch name=\"" << prefix << foot << corner << "\" site=\"" << prefix << foot
                            << corner << "\"/>\n";
                    }
                }
            }
            xml << "  </sensor>\n";
        }
        xml << "</mujoco>\n";
        (void)f;
        return xml.out.str();
    }

}  // namespace kestrel::sim
