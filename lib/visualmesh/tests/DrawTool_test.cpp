// SPDX-License-Identifier: MIT
#include "DrawTool.hpp"

#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "kestrel/visualmesh/ReferenceEngine.hpp"

namespace kestrel::visualmesh::tool {
    namespace {

        std::string error_of(const std::string& yaml) {
            try {
                parse_lens(yaml, "lens.yaml");
            } catch (const std::runtime_error& e) {
                return e.what();
            }
            return "";
        }

        TEST(DrawTool, ParsesLensFiles) {
            const Lens rect = parse_lens(
                "projection: rectilinear\nwidth: 640\nheight: 480\nhorizontal_fov: 1.5707963267948966\n", "x");
            EXPECT_DOUBLE_EQ(rect.focal_length, 320.0);
            EXPECT_DOUBLE_EQ(rect.fov, rectilinear_lens(640, 480, std::numbers::pi / 2).fov);
            const Lens fish = parse_lens(
                "projection: equisolid\nwidth: 1280\nheight: 1024\nfocal_length: 420\nfov: 3.0\ncentre: [1, -2]\nk: "
                "[1e-7, 0]\n",
                "x");
            EXPECT_EQ(fish.projection, Projection::EQUISOLID);
            EXPECT_EQ(fish.centre[1], -2.0);
            EXPECT_EQ(fish.k[0], 1e-7);
        }

        TEST(DrawTool, LensErrorsNameTheKey) {
            EXPECT_EQ(error_of("projection: fisheye\nwidth: 1\nheight: 1\n"),
                      "lens.yaml: projection: expected one of rectilinear, equidistant, equisolid, got 'fisheye'");
            EXPECT_NE(error_of("projection: equisolid\nwidth: 10\nheight: 10\nfocal: 3\nfov: 1\nfocal_length: 3\n")
                          .find("lens.yaml: focal: unknown key"),
                      std::string::npos);
            EXPECT_NE(error_of("projection: equisolid\nwidth: 10\nheight: 10\nfocal: 3\n")
                          .find("lens.yaml: focal_length: missing"),
                      std::string::npos);
            EXPECT_EQ(error_of("projection: equisolid\nwidth: 10\nheight: 10\nfocal_length: 3\n"),
                      "lens.yaml: fov: missing; expected a number (rad)");
            EXPECT_EQ(error_of("projection: equisolid\nwidth: 10\nheight: 10\nfocal_length: abc\nfov: 1\n"),
                      "lens.yaml: focal_length: expected a finite decimal number (px), got 'abc'");
            EXPECT_NE(error_of("projection: rectilinear\nwidth: 10\nheight: 10\nfocal_length: 3\nfov: 3.5\n")
                          .find("fov must be"),
                      std::string::npos);
            EXPECT_NE(error_of("projection: rectilinear\nwidth: 10\nheight: 10\nfocal_length: 3\nfov: 1\ncentre: 4\n")
                          .find("centre: expected a sequence of 2 values"),
                      std::string::npos);
        }

        TEST(DrawTool, LensFilesFollowTheConfigurationRules) {
            // sizes are range-checked before any cast: no -2147483648 in the message
            EXPECT_EQ(
                error_of("projection: equisolid\nwidth: 1e10\nheight: 10\nfocal_length: 3\nfov: 1\n"),
                "lens.yaml: width: expected a decimal integer (px) (digits with an optional '-', no leading zero, "
                "'+' or base prefix), got '1e10'");
            EXPECT_EQ(error_of("projection: equisolid\nwidth: 99999999\nheight: 10\nfocal_length: 3\nfov: 1\n"),
                      "lens.yaml: width: expected 1 .. 16384 px, got 99999999");
            EXPECT_EQ(error_of("projection: equisolid\nwidth: 10\nwidth: 20\nheight: 10\nfocal_length: 3\nfov: 1\n"),
                      "lens.yaml: width: given twice (lines 2 and 3); each key may appear once");
            EXPECT_EQ(
                error_of("projection: equisolid\nwidth: 0640\nheight: 10\nfocal_length: 3\nfov: 1\n").find("0640"),
                std::string("lens.yaml: width: expected a decimal integer (px) (digits with an optional '-', no "
                            "leading zero, '+' or base prefix), got '")
                    .size());
            EXPECT_EQ(error_of("projection: equisolid\nwidth:\nheight: 10\nfocal_length: 3\nfov: 1\n"),
                      "lens.yaml: width: no value; expected an integer (px)");
            const auto dir = std::filesystem::temp_directory_path() / "kestrel_lens_dir.yaml";
            std::filesystem::create_directories(dir);
            try {
                (void)load_lens(dir.string());
                ADD_FAILURE() << "a directory loaded as a lens";
            } catch (const std::runtime_error& e) {
                EXPECT_EQ(std::string(e.what()), dir.string() + ": is a directory, expected a YAML file");
            }
            std::filesystem::remove_all(dir);
        }

        TEST(DrawTool, PoseFromMatrixRejectsNonRigid) {
            const Eigen::Matrix4d H = pose_from_angles(0.5, 0.1, 0.3, -0.2);
            std::vector<double> values;
            for (int i = 0; i < 16; ++i) {
                values.push_back(H(i / 4, i % 4));
            }
            EXPECT_TRUE(pose_from_matrix(values).isApprox(H));
            values[0] *= 2.0;
            EXPECT_THROW(pose_from_matrix(values), std::runtime_error);
            EXPECT_THROW(pose_from_matrix({1.0, 2.0}), std::runtime_error);
            // positive pitch looks down
            EXPECT_LT(H(2, 0), 0.0);
        }

        TEST(DrawTool, PngRoundTripAndDrawing) {
            RgbImage image;
            image.width  = 16;
            image.height = 8;
            image.pixels.assign(16 * 8 * 3, 200);
            OnScreen points;
            points.indices = {0};
            points.pixels  = {{{4.5F, 3.5F}}};
            points.neighbours.assign(12, 1);
            const float scores[2] = {0.2F, 0.8F};
            const std::vector<ClassInfo> classes{{"a", {1, 2, 3}}, {"b", {9, 8, 7}}};
            const RgbImage drawn = draw_classes(image, points, scores, classes, 1);
            EXPECT_EQ(drawn.pixels[(3 * 16 + 4) * 3 + 0], 9);
            EXPECT_EQ(drawn.pixels[(2 * 16 + 4) * 3 + 2], 7);
            EXPECT_EQ(drawn.pixels[0], 100);  // dimmed
            const auto path = std::filesystem::temp_directory_path() / "kestrel_visualmesh_drawtool_test.png";
            write_png(drawn, path.string());
            const RgbImage back = read_png(path.string());
            std::filesystem::remove(path);
            EXPECT_EQ(back.width, 16);
            EXPECT_EQ(back.pixels, drawn.pixels);
            EXPECT_THROW(read_png("/nonexistent.png"), std::runtime_error);
        }

        TEST(DrawTool, ColourPrototypeModelSeparatesGreenAndWhite) {
            const Model model = colour_prototype_model(
                MeshSetParams{Shape{ShapeKind::SPHERE, 0.095}, 0.3, 1.2, 6.0, 0.25, 15.0, MeshModel::RING6});
            // left half field green, right half white
            std::vector<uint8_t> px(8 * 4 * 3);
            for (int y = 0; y < 4; ++y) {
                for (int x = 0; x < 8; ++x) {
                    uint8_t* p = &px[(y * 8 + x) * 3];
                    if (x < 4) {
                        p[0] = 40, p[1] = 120, p[2] = 40;
                    } else {
                        p[0] = p[1] = p[2] = 235;
                    }
                }
            }
            OnScreen points;
            points.indices = {0, 1};
            points.pixels  = {{{1.5F, 1.5F}}, {{6.5F, 2.5F}}};
            points.neighbours.assign(18, 0);
            for (int s = 0; s < 6; ++s) {
                points.neighbours[s]      = 0;  // each point its own neighbourhood
                points.neighbours[6 + s]  = 1;
                points.neighbours[12 + s] = 2;
            }
            ReferenceEngine engine(model);
            const auto& out = engine.run(points, ImageView{px.data(), 8, 4, 0, PixelFormat::RGB});
            EXPECT_GT(out[0], 0.9F);      // field
            EXPECT_GT(out[3 + 1], 0.9F);  // line
        }

    }  // namespace
}  // namespace kestrel::visualmesh::tool
