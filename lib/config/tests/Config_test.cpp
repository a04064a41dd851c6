// SPDX-License-Identifier: MIT
#include "kestrel/config/Config.hpp"

#include <fstream>

#include <gtest/gtest.h>

namespace kestrel::config::test {

    enum class Gait { WALK, RUN };

    struct Step {
        double height = 0.05;  // m
        std::chrono::milliseconds period{500};
        Eigen::Vector3d limits{0.1, 0.05, 0.4};  // (m, m, rad)
    };

    struct Servo {
        int id      = 0;
        double gain = 1.0;
    };

    struct Walk {
        bool enabled = true;
        std::string name{"walk"};
        Gait gait = Gait::WALK;
        Step step;
        std::vector<Servo> servos;
        std::array<double, 2> offsets{0.0, 0.0};
        Eigen::Matrix2d gain_matrix = Eigen::Matrix2d::Identity();
    };

    void read(Reader& r, Step& s) {
        r.field("height", s.height, Range{0.0, 0.2}, "m")
            .field("period", s.period, Range{std::chrono::milliseconds(100), std::chrono::milliseconds(2000)})
            .field("limits", s.limits, Range{0.0, 1.0});
    }

    void read(Reader& r, Servo& s) {
        r.field("id", s.id, Range{0, 19}).field("gain", s.gain);
    }

    void read(Reader& r, Walk& w) {
        r.field("enabled", w.enabled)
            .field("name", w.name)
            .field("gait", w.gait, {{"walk", Gait::WALK}, {"run", Gait::RUN}})
            .object("step", w.step)
            .list("servos", w.servos)
            .field("offsets", w.offsets)
            .field("gain_matrix", w.gain_matrix);
    }

    // a fresh temporary folder per test, removed afterwards
    class ConfigFiles : public ::testing::Test {
    protected:
        void SetUp() override {
            dir_ = std::filesystem::temp_directory_path() /
                   ("kestrel_config_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
            std::filesystem::create_directories(dir_);
        }
        void TearDown() override { std::filesystem::remove_all(dir_); }

        std::filesystem::path write(const std::string& name, const std::string& text) {
            const auto path = dir_ / name;
            std::ofstream(path) << text;
            return path;
        }

        std::filesystem::path dir_;
    };

    std::string error_of(const std::function<void()>& f) {
        try {
            f();
        } catch (const Error& e) {
            return e.what();
        }
        return "no error";
    }

    TEST(Config, DefaultsStayWhenKeysAreAbsent) {
        const Walk w = read<Walk>(Document::from_string("{}", "empty.yaml"));
        EXPECT_TRUE(w.enabled);
        EXPECT_EQ(w.name, "walk");
        EXPECT_DOUBLE_EQ(w.step.height, 0.05);
        EXPECT_EQ(w.step.period, std::chrono::milliseconds(500));
        EXPECT_TRUE(w.servos.empty());
    }

    TEST(Config, ReadsEveryFieldType) {
        const Walk w = read<Walk>(Document::from_string(R"(
enabled: false
name: fast
gait: run
step: {height: 0.07, period: 0.25, limits: [0.2, 0.1, 0.5]}
servos: [{id: 3, gain: 2.5}, {id: 4}]
offsets: [1.5, -2]
gain_matrix: [[1, 2], [3, 4]]
)",
                                                        "walk.yaml"));
        EXPECT_FALSE(w.enabled);
        EXPECT_EQ(w.name, "fast");
        EXPECT_EQ(w.gait, Gait::RUN);
        EXPECT_DOUBLE_EQ(w.step.height, 0.07);
        EXPECT_EQ(w.step.period, std::chrono::milliseconds(250));
        EXPECT_EQ(w.step.limits, Eigen::Vector3d(0.2, 0.1, 0.5));
        ASSERT_EQ(w.servos.size(), 2U);
        EXPECT_EQ(w.servos[0].id, 3);
        EXPECT_DOUBLE_EQ(w.servos[0].gain, 2.5);
        EXPECT_DOUBLE_EQ(w.servos[1].gain, 1.0);
        EXPECT_DOUBLE_EQ(w.offsets[1], -2.0);
        EXPECT_DOUBLE_EQ(w.gain_matrix(1, 0), 3.0);
    }

    TEST(Config, OutOfRangeNamesFileKeyAndExpectation) {
        EXPECT_EQ(error_of([] { read<Walk>(Document::from_string("step: {height: 1.5}", "config/Walk.yaml")); }),
                  "config/Walk.yaml: step.height: expected 0 .. 0.2 m, got 1.5");
        EXPECT_EQ(error_of([] { read<Walk>(Document::from_string("servos: [{id: 1}, {id: 25}]", "w.yaml")); }),
                  "w.yaml: servos[1].id: expected 0 .. 19, got 25");
        EXPECT_EQ(error_of([] { read<Walk>(Document::from_string("step: {limits: [0.1, 2, 0]}", "w.yaml")); }),
                  "w.yaml: step.limits[1]: expected 0 .. 1, got 2");
    }

    TEST(Config, TypoIsAnUnknownKey) {
        const std::string e = error_of([] { read<Walk>(Document::from_string("step: {heigth: 0.1}", "w.yaml")); });
        EXPECT_EQ(e.rfind("w.yaml: step.heigth: unknown key 'heigth' (known keys: ", 0), 0U) << e;
        EXPECT_NE(e.find("height"), std::string::npos) << e;
    }

    TEST(Config, WrongTypesAreErrors) {
        EXPECT_EQ(error_of([] { read<Walk>(Document::from_string("step: {height: high}", "w.yaml")); }),
                  "w.yaml: step.height: expected a finite number (m), got 'high'");
        EXPECT_EQ(error_of([] { read<Walk>(Document::from_string("enabled: maybe", "w.yaml")); }),
                  "w.yaml: enabled: expected true or false, got 'maybe'");
        EXPECT_EQ(error_of([] { read<Walk>(Document::from_string("servos: [{id: 2.5}]", "w.yaml")); }),
                  "w.yaml: servos[0].id: expected an integer, got '2.5'");
        EXPECT_EQ(error_of([] { read<Walk>(Document::from_string("gait: fly", "w.yaml")); }),
                  "w.yaml: gait: expected one of walk, run, got 'fly'");
        EXPECT_EQ(error_of([] { read<Walk>(Document::from_string("step: [1, 2]", "w.yaml")); }),
                  "w.yaml: step: expected a mapping of keys, got a sequence of 2");
        EXPECT_EQ(error_of([] { read<Walk>(Document::from_string("step: {limits: [1, 2]}", "w.yaml")); }),
                  "w.yaml: step.limits: expected 3 numbers, got 2");
        EXPECT_EQ(error_of([] { read<Walk>(Document::from_string("step: {height: .nan}", "w.yaml")); }),
                  "w.yaml: step.height: expected a finite number (m), got '.nan'");
    }

    TEST(Config, ParseErrorsNameTheFileAndLine) {
        const std::string e = error_of([] { Document::from_string("a: [1, 2\nb: 3", "bad.yaml"); });
        EXPECT_EQ(e.rfind("bad.yaml: YAML parse error at line ", 0), 0U) << e;
        EXPECT_EQ(error_of([] { Document::from_string("- 1\n- 2", "list.yaml"); }),
                  "list.yaml: expected a mapping of keys at the top level");
    }

    TEST_F(ConfigFiles, LayersMergeMapsAndReplaceScalarsAndSequences) {
        const auto base     = write("Walk.yaml",
                                "name: base\nstep: {height: 0.05, limits: [0.1, 0.1, 0.1]}\n"
                                    "servos: [{id: 1}, {id: 2}]\n");
        const auto platform = write("sim.yaml", "step: {height: 0.06}\nservos: [{id: 7}]\n");
        const auto robot    = dir_ / "absent_robot.yaml";
        const auto role     = write("role.yaml", "name: role\n");
        const Walk w        = read<Walk>(Document::layered({base, platform, robot, role}));
        EXPECT_EQ(w.name, "role");
        EXPECT_DOUBLE_EQ(w.step.height, 0.06);
        EXPECT_EQ(w.step.limits, Eigen::Vector3d(0.1, 0.1, 0.1));
        ASSERT_EQ(w.servos.size(), 1U);
        EXPECT_EQ(w.servos[0].id, 7);
    }

    TEST_F(ConfigFiles, ErrorsNameTheLayerThatSetTheKey) {
        const auto base     = write("Walk.yaml", "step: {height: 0.05}\n");
        const auto platform = write("sim.yaml", "step: {height: 0.5}\n");
        const auto doc      = Document::layered({base, platform});
        EXPECT_EQ(doc.files().size(), 2U);
        EXPECT_EQ(error_of([&] { read<Walk>(doc); }),
                  platform.string() + ": step.height: expected 0 .. 0.2 m, got 0.5");
        const auto typo = write("robot.yaml", "stepp: 1\n");
        EXPECT_EQ(error_of([&] {
                      read<Walk>(Document::layered({base, typo}));
                  }).rfind(typo.string() + ": stepp: unknown key", 0),
                  0U);
    }

    TEST_F(ConfigFiles, MissingFirstLayerIsAnError) {
        const auto absent = dir_ / "nope.yaml";
        EXPECT_EQ(error_of([&] { Document::layered({absent}); }), absent.string() + ": cannot open the file");
    }

    TEST(Config, ReaderFailNamesTheKey) {
        const Document doc = Document::from_string("a: {b: 1}", "x.yaml");
        Reader top(doc, doc.root(), "");
        EXPECT_EQ(error_of([&] { top.section("a", [](Reader& r) { r.fail("b", "must be even"); }); }),
                  "x.yaml: a.b: must be even");
        EXPECT_TRUE(top.has("a"));
        EXPECT_FALSE(top.has("c"));
    }

}  // namespace kestrel::config::test
