// SPDX-License-Identifier: MIT
#include "kestrel/robot/RobotLoader.hpp"

#include <cmath>
#include <map>
#include <new>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include <Eigen/Geometry>

#include "kestrel/config/Config.hpp"
#include "kestrel/kinematics/ForwardKinematics.hpp"
#include "kestrel/kinematics/KinematicsData.hpp"
#include "kestrel/kinematics/UrdfParser.hpp"

namespace kestrel::robot {

    namespace {

        constexpr double POSE_TOLERANCE  = 1e-6;  ///< m and rad: camera.yaml's pose numbers against the URDF
        constexpr int MAX_IMAGE_SIDE     = 4096;  ///< px: a lens's width and height (rendered images grow with both)
        constexpr std::size_t MAX_SERVOS = 64;    ///< rows of servos.yaml

        // robot.yaml: the other files and the links the simulator needs
        struct Manifest {
            std::string urdf;
            std::string servos = "servos.yaml";
            std::string camera = "camera.yaml";
            std::string imu_link;
            std::array<std::string, 2> foot_links;
            std::array<std::string, 2> sole_links;
            double foot_friction = 1.0;
        };

        void read(config::Reader& r, Manifest& m) {
            r.field("urdf", m.urdf)
                .field("servos", m.servos)
                .field("camera", m.camera)
                .field("imu_link", m.imu_link)
                .field("foot_links", m.foot_links)
                .field("sole_links", m.sole_links)
                .field("foot_friction", m.foot_friction, config::Range{0.0, 5.0});
            if (m.urdf.empty()) {
                r.fail("urdf", "missing: the robot's URDF file, relative to this folder");
            }
            if (m.imu_link.empty()) {
                r.fail("imu_link", "missing: the URDF link the IMU sits at");
            }
        }

        // servos.yaml
        struct Encoder {
            int counts_per_revolution = 0;
            double resolution         = 0.0;  // rad per count
            int zero_count            = 0;
        };

        void read(config::Reader& r, Encoder& e) {
            // one of counts_per_revolution and resolution is enough: each follows from the other (both must agree)
            r.optional("counts_per_revolution", e.counts_per_revolution, config::Range{2, 1 << 24})
                .optional("resolution", e.resolution, config::Range{1e-9, 1.0}, "rad")
                .field("zero_count", e.zero_count, config::Range{0, 1 << 24});
            const double from_counts = 2.0 * std::numbers::pi / std::max(e.counts_per_revolution, 1);
            if (e.resolution == 0.0 && e.counts_per_revolution == 0) {
                r.fail("missing: resolution (rad per count) or counts_per_revolution");
            }
            if (e.resolution == 0.0) {
                e.resolution = from_counts;
            } else if (e.counts_per_revolution != 0 && std::abs(e.resolution - from_counts) > 1e-12) {
                std::ostringstream s;
                s.precision(17);
                s << "expected 2 pi / counts_per_revolution = " << from_counts << " rad, got " << e.resolution;
                r.fail("resolution", s.str());
            }
        }

        struct Calibration {
            int direction = 1;
            double offset = 0.0;  // rad
        };

        void read(config::Reader& r, Calibration& c) {
            r.field("direction", c.direction, config::Range{-1, 1})
                .field("offset", c.offset, config::Range{-std::numbers::pi, std::numbers::pi}, "rad");
            if (c.direction == 0) {
                r.fail("direction", "expected -1 or 1, got 0");
            }
        }

        struct SimulatedServo {
            sim::ServoParameters parameters;
        };

        void read(config::Reader& r, SimulatedServo& s) {
            auto& p = s.parameters;
            r.field("kp", p.kp, config::Range{0.0, 1e4}, "N m/rad")
                .field("kd", p.kd, config::Range{0.0, 1e3}, "N m s/rad")
                .field("force_limit", p.force_limit, config::Range{0.0, 1e3}, "N m")
                .field("armature", p.armature, config::Range{0.0, 10.0}, "kg m^2")
                .field("damping", p.damping, config::Range{0.0, 100.0}, "N m s/rad")
                .field("frictionloss", p.frictionloss, config::Range{0.0, 100.0}, "N m");
            if (!(p.kp > 0.0 && p.force_limit > 0.0)) {
                r.fail("the simulated servo needs kp > 0 and force_limit > 0");
            }
        }

        struct ServoModel {
            double stall_torque = 0.0;  // N m
            double max_velocity = 0.0;  // rad/s
            std::optional<SimulatedServo> sim;
        };

        void read(config::Reader& r, ServoModel& m) {
            r.field("stall_torque", m.stall_torque, config::Range{0.0, 1e3}, "N m")
                .field("max_velocity", m.max_velocity, config::Range{0.0, 1e3}, "rad/s");
            // optional: a model the simulator never drives needs no simulated servo
            r.optional("sim", m.sim);
        }

        struct ServoRow {
            int id = -1;
            std::string name;
            std::string joint;
            std::string model;
            double lower = 0.0;  // rad
            double upper = 0.0;  // rad
            std::string mirror;
            int mirror_sign = 1;
            int bus_id      = 0;
        };

        void read(config::Reader& r, ServoRow& s) {
            r.field("id", s.id, config::Range{0, 1 << 16})
                .field("name", s.name)
                .field("joint", s.joint)
                .field("model", s.model)
                .field("lower", s.lower, "rad")
                .field("upper", s.upper, "rad")
                .optional("mirror", s.mirror)  // a servo without a mirror partner (a neck) leaves it out
                .field("mirror_sign", s.mirror_sign, config::Range{-1, 1})
                .field("bus_id", s.bus_id, config::Range{0, 253});
            for (const auto& [key, value] : {std::pair{"name", &s.name}, {"joint", &s.joint}, {"model", &s.model}}) {
                if (value->empty()) {
                    r.fail(key, "missing");
                }
            }
            if (!(std::isfinite(s.lower) && std::isfinite(s.upper) && s.lower < s.upper)) {
                r.fail("expected finite lower < upper, got " + std::to_string(s.lower) + " .. " +
                       std::to_string(s.upper) + " rad");
            }
            if (s.mirror_sign == 0) {
                r.fail("mirror_sign", "expected -1 or 1, got 0");
            }
        }

        struct ServoTable {
            Encoder encoder;
            Calibration calibration_defaults;
            std::map<std::string, ServoModel> models;
            std::vector<ServoRow> servos;
        };

        void read(config::Reader& r, ServoTable& t) {
            r.object("encoder", t.encoder)
                .object("calibration_defaults", t.calibration_defaults)
                .section("models",
                         [&t](config::Reader& models) {
                             for (const std::string& key : models.keys()) {
                                 models.object(key, t.models[key]);
                             }
                         })
                .list("servos", t.servos, MAX_SERVOS);
            if (t.encoder.resolution == 0.0) {
                r.fail("encoder", "missing: the encoder's resolution");
            }
            if (t.servos.empty()) {
                r.fail("servos", "missing: one row per servo, in servo order");
            }

            // rows in servo order, names and joints unique, every model and mirror known
            std::set<std::string> names, joints;
            for (std::size_t i = 0; i < t.servos.size(); ++i) {
                const ServoRow& s       = t.servos[i];
                const std::string where = "servos[" + std::to_string(i) + "]";
                if (s.id >= 0 && static_cast<std::size_t>(s.id) != i) {
                    r.fail(where + ".id",
                           "expected " + std::to_string(i) + " (rows are in servo order), got " + std::to_string(s.id));
                }
                if (!names.insert(s.name).second) {
                    r.fail(where + ".name", "'" + s.name + "' is used by more than one servo");
                }
                if (!joints.insert(s.joint).second) {
                    r.fail(where + ".joint", "'" + s.joint + "' is driven by more than one servo");
                }
                const auto model = t.models.find(s.model);
                if (model == t.models.end()) {
                    std::string known;
                    for (const auto& [name, m] : t.models) {
                        known += (known.empty() ? "" : ", ") + name;
                    }
                    r.fail(where + ".model", "unknown servo model '" + s.model + "' (models: " + known + ")");
                }
                if (!model->second.sim) {
                    r.fail("models." + s.model + ".sim",
                           "missing: the simulated servo of a model in use (kp, kd, force_limit, ...)");
                }
            }
            for (std::size_t i = 0; i < t.servos.size(); ++i) {
                const std::string& mirror = t.servos[i].mirror;
                if (!mirror.empty() && !names.contains(mirror)) {
                    r.fail("servos[" + std::to_string(i) + "].mirror", "'" + mirror + "' is not a servo of this table");
                }
            }
        }

        // camera.yaml
        struct Pose {
            std::array<double, 3> xyz{};  // m
            std::array<double, 3> rpy{};  // rad, URDF fixed-axis roll-pitch-yaw
        };

        void read(config::Reader& r, Pose& p) {
            r.field("xyz", p.xyz, "m").field("rpy", p.rpy, "rad");
        }

        struct ZeroPose {
            std::array<double, 3> xyz{};  // m, in the root link frame
            double pitch = 0.0;           // rad, about the root link's +y
        };

        void read(config::Reader& r, ZeroPose& p) {
            r.field("xyz", p.xyz, "m").field("pitch", p.pitch, "rad");
        }

        struct LensFile {
            visualmesh::Projection projection = visualmesh::Projection::RECTILINEAR;
            int width                         = 0;     // px
            int height                        = 0;     // px
            double horizontal_fov             = 0.0;   // rad
            double focal_length_px            = 0.0;   // px
            std::array<double, 2> centre_offset_px{};  // px, principal point minus image centre (x right, y down)
            std::array<double, 2> k{};
            visualmesh::Lens lens;  // the above as the lens model vision and the simulator use
        };

        void read(config::Reader& r, LensFile& l) {
            using visualmesh::Projection;
            r.field("projection",
                    l.projection,
                    {{"rectilinear", Projection::RECTILINEAR},
                     {"equidistant", Projection::EQUIDISTANT},
                     {"equisolid", Projection::EQUISOLID}})
                .field("width", l.width, config::Range{16, MAX_IMAGE_SIDE}, "px")
                .field("height", l.height, config::Range{16, MAX_IMAGE_SIDE}, "px")
                .field("horizontal_fov", l.horizontal_fov, config::Range{1e-3, 2.0 * std::numbers::pi}, "rad")
                .field("focal_length_px", l.focal_length_px, config::Range{0.0, 1e6}, "px")
                .field("centre_offset_px", l.centre_offset_px, config::Range{-1e4, 1e4}, "px")
                .field("k", l.k, config::Range{-1e3, 1e3});
            if (l.width == 0 || l.height == 0 || l.horizontal_fov == 0.0) {
                r.fail("missing: width, height and horizontal_fov");
            }

            // a rectilinear lens follows from its field of view; the focal length, when given, must agree
            if (l.projection == Projection::RECTILINEAR) {
                if (!(l.horizontal_fov < std::numbers::pi)) {
                    r.fail("horizontal_fov", "a rectilinear lens sees less than pi rad");
                }
                l.lens = visualmesh::rectilinear_lens(l.width, l.height, l.horizontal_fov);
                if (l.focal_length_px != 0.0 && std::abs(l.focal_length_px - l.lens.focal_length) > 1e-6) {
                    r.fail("focal_length_px",
                           "expected (width / 2) / tan(horizontal_fov / 2) = " + std::to_string(l.lens.focal_length) +
                               " px, got " + std::to_string(l.focal_length_px));
                }
            } else {
                if (l.focal_length_px == 0.0) {
                    r.fail("focal_length_px", "missing: a fisheye lens needs its focal length");
                }
                l.lens.projection   = l.projection;
                l.lens.width        = l.width;
                l.lens.height       = l.height;
                l.lens.focal_length = l.focal_length_px;
                l.lens.fov          = l.horizontal_fov;
            }
            l.lens.centre = {-l.centre_offset_px[0], -l.centre_offset_px[1]};  // screen axes: left, up
            l.lens.k      = l.k;
            if (const std::string err = visualmesh::validate(l.lens); !err.empty()) {
                r.fail(err);
            }
        }

        struct Camera {
            std::string frame;
            std::string parent;
            std::optional<Pose> pose_in_parent;
            std::optional<ZeroPose> zero_pose_in_torso;
            LensFile lens;
            std::optional<LensFile> fisheye;
        };

        void read(config::Reader& r, Camera& c) {
            r.field("frame", c.frame).field("parent", c.parent);
            // the poses are optional checks against the URDF; the fisheye an optional second lens
            r.optional("pose_in_parent", c.pose_in_parent)
                .optional("zero_pose_in_torso", c.zero_pose_in_torso)
                .object("lens", c.lens)
                .optional("fisheye", c.fisheye);
            if (c.frame.empty()) {
                r.fail("frame", "missing: the URDF link of the camera frame {c}");
            }
        }

        [[noreturn]] void fail(const std::filesystem::path& file, const std::string& key, const std::string& problem) {
            throw config::Error(file.string(), key, problem);
        }

        Eigen::Matrix3d from_rpy(const std::array<double, 3>& rpy) {
            return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                .toRotationMatrix();
        }

        std::string vec(const Eigen::Vector3d& v) {
            std::ostringstream s;
            s.precision(9);
            s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
            return s.str();
        }

    }  // namespace

    namespace {
        sim::RobotSpec load_robot_files(const std::filesystem::path& folder);
    }  // namespace

    sim::RobotSpec load_robot(const std::filesystem::path& folder) {
        // the bounds on every file keep allocations small; a failed one still names the robot's files
        try {
            return load_robot_files(folder);
        } catch (const std::bad_alloc&) {
            throw config::Error((folder / "robot.yaml").string(), "", "too large to load (out of memory)");
        }
    }

    namespace {
        sim::RobotSpec load_robot_files(const std::filesystem::path& folder) {
            // robot.yaml names the other files
            const std::filesystem::path manifest_file = folder / "robot.yaml";
            const auto manifest                       = config::read_file<Manifest>(manifest_file);

            // the URDF through the project's one URDF reader; its message (file:line, element) names the problem
            sim::RobotSpec spec;
            try {
                spec.model =
                    std::make_shared<const kinematics::RobotModel>(kinematics::parse_urdf_file(folder / manifest.urdf));
            } catch (const kinematics::ModelError& e) {
                fail(manifest_file, "urdf", e.what());
            }
            const kinematics::RobotModel& model = *spec.model;
            const std::string urdf_name         = manifest.urdf;

            // the links robot.yaml names
            const auto link_of = [&](const std::string& key, const std::string& link) {
                if (!model.find_link(link)) {
                    fail(manifest_file, key, "'" + link + "' is not a link of " + urdf_name);
                }
            };
            link_of("imu_link", manifest.imu_link);
            for (std::size_t side = 0; side < 2; ++side) {
                link_of("foot_links[" + std::to_string(side) + "]", manifest.foot_links[side]);
                link_of("sole_links[" + std::to_string(side) + "]", manifest.sole_links[side]);
            }
            spec.imu_link      = manifest.imu_link;
            spec.foot_links    = manifest.foot_links;
            spec.sole_links    = manifest.sole_links;
            spec.foot_friction = manifest.foot_friction;

            // the servos in servo order: each drives a hinge of the URDF within that joint's limits
            const std::filesystem::path servos_file = folder / manifest.servos;
            const auto table                        = config::read_file<ServoTable>(servos_file);
            for (std::size_t i = 0; i < table.servos.size(); ++i) {
                const ServoRow& s       = table.servos[i];
                const std::string where = "servos[" + std::to_string(i) + "]";
                const auto link         = model.find_joint_link(s.joint);
                if (!link || model.link(*link).joint_type == kinematics::JointType::FIXED) {
                    fail(servos_file, where + ".joint", "'" + s.joint + "' is not a moving joint of " + urdf_name);
                }
                const kinematics::JointLimits& limits = model.link(*link).limits;
                if (s.lower < limits.lower - 1e-9 || s.upper > limits.upper + 1e-9) {
                    fail(servos_file,
                         where,
                         "range " + std::to_string(s.lower) + " .. " + std::to_string(s.upper) +
                             " rad lies outside the URDF limits of '" + s.joint + "' (" + std::to_string(limits.lower) +
                             " .. " + std::to_string(limits.upper) + ")");
                }
                spec.servos.push_back({s.name, s.joint, table.models.at(s.model).sim->parameters, s.lower, s.upper});
            }
            spec.encoder_resolution = table.encoder.resolution;

            // the camera: its link, where camera.yaml says it is (the URDF is the truth), and its lens
            const std::filesystem::path camera_file = folder / manifest.camera;
            const auto camera                       = config::read_file<Camera>(camera_file);
            const auto camera_link                  = model.find_link(camera.frame);
            if (!camera_link) {
                fail(camera_file, "frame", "'" + camera.frame + "' is not a link of " + urdf_name);
            }
            const kinematics::Link& c = model.link(*camera_link);
            if (!camera.parent.empty() && (c.parent < 0 || model.link(c.parent).name != camera.parent)) {
                fail(camera_file,
                     "parent",
                     "'" + camera.frame + "' is fixed to '" +
                         (c.parent < 0 ? std::string() : model.link(c.parent).name) + "' in " + urdf_name +
                         ", not to '" + camera.parent + "'");
            }
            if (camera.pose_in_parent) {
                const Eigen::Vector3d xyz(camera.pose_in_parent->xyz.data());
                if ((c.rJPp - xyz).norm() > POSE_TOLERANCE) {
                    fail(camera_file,
                         "pose_in_parent.xyz",
                         urdf_name + " has " + vec(c.rJPp) + " m, this file " + vec(xyz));
                }
                if ((c.Rpj - from_rpy(camera.pose_in_parent->rpy)).norm() > POSE_TOLERANCE) {
                    fail(camera_file,
                         "pose_in_parent.rpy",
                         "is not the orientation of joint '" + c.joint_name + "' in " + urdf_name);
                }
            }
            if (camera.zero_pose_in_torso) {
                kinematics::KinematicsData data(model);
                kinematics::forward_kinematics(model, data, model.neutral_configuration());
                const Eigen::Isometry3d Htc = kinematics::link_pose(data, *camera_link);
                const Eigen::Vector3d xyz(camera.zero_pose_in_torso->xyz.data());
                if ((Htc.translation() - xyz).norm() > POSE_TOLERANCE) {
                    fail(camera_file,
                         "zero_pose_in_torso.xyz",
                         urdf_name + " puts the camera at " + vec(Htc.translation()) + " m, this file at " + vec(xyz));
                }
                const Eigen::Matrix3d Rtc =
                    Eigen::AngleAxisd(camera.zero_pose_in_torso->pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
                if ((Htc.linear() - Rtc).norm() > POSE_TOLERANCE) {
                    fail(camera_file, "zero_pose_in_torso.pitch", "is not the camera's orientation in " + urdf_name);
                }
            }
            spec.camera_link = camera.frame;
            spec.lens        = camera.lens.lens;
            return spec;
        }

    }  // namespace

}  // namespace kestrel::robot
