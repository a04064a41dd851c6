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

    // every key of Walk but step (which tests add), as a default layer must give them
    constexpr const char* FULL =
        "enabled: true\nname: walk\ngait: walk\nservos: []\noffsets: [0, 0]\n"
        "gain_matrix: [[1, 0], [0, 1]]\n";
    constexpr const char* STEP = "step: {height: 0.05, period: 0.5, limits: [0.1, 0.05, 0.4]}\n";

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
            auto path = dir_ / name;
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
        const Walk w = read<Walk>(Document::partial_from_string("{}", "empty.yaml"));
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
servos: [{id: 3, gain: 2.5}, {id: 4, gain: 1.0}]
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
        EXPECT_EQ(
            error_of([] { read<Walk>(Document::partial_from_string("step: {height: 1.5}", "config/Walk.yaml")); }),
            "config/Walk.yaml: step.height: expected 0 .. 0.2 m, got 1.5");
        EXPECT_EQ(error_of([] { read<Walk>(Document::partial_from_string("servos: [{id: 1}, {id: 25}]", "w.yaml")); }),
                  "w.yaml: servos[1].id: expected 0 .. 19, got 25");
        EXPECT_EQ(error_of([] { read<Walk>(Document::partial_from_string("step: {limits: [0.1, 2, 0]}", "w.yaml")); }),
                  "w.yaml: step.limits[1]: expected 0 .. 1, got 2");
    }

    TEST(Config, TypoIsAnUnknownKey) {
        const std::string e =
            error_of([] { read<Walk>(Document::partial_from_string("step: {heigth: 0.1}", "w.yaml")); });
        EXPECT_EQ(e.rfind("w.yaml: step.heigth: unknown key 'heigth' (known keys: ", 0), 0U) << e;
        EXPECT_NE(e.find("height"), std::string::npos) << e;
    }

    TEST(Config, WrongTypesAreErrors) {
        EXPECT_EQ(error_of([] { read<Walk>(Document::partial_from_string("step: {height: high}", "w.yaml")); }),
                  "w.yaml: step.height: expected a finite decimal number (m), got 'high'");
        EXPECT_EQ(error_of([] { read<Walk>(Document::partial_from_string("enabled: maybe", "w.yaml")); }),
                  "w.yaml: enabled: expected true or false, got 'maybe'");
        EXPECT_EQ(error_of([] { read<Walk>(Document::partial_from_string("servos: [{id: 2.5}]", "w.yaml")); }),
                  "w.yaml: servos[0].id: expected a decimal integer (digits with an optional '-', no leading zero, '+' "
                  "or base "
                  "prefix), got '2.5'");
        EXPECT_EQ(error_of([] { read<Walk>(Document::partial_from_string("gait: fly", "w.yaml")); }),
                  "w.yaml: gait: expected one of walk, run, got 'fly'");
        EXPECT_EQ(error_of([] { read<Walk>(Document::partial_from_string("step: [1, 2]", "w.yaml")); }),
                  "w.yaml: step: expected a mapping of keys, got a sequence of 2");
        EXPECT_EQ(error_of([] { read<Walk>(Document::partial_from_string("step: {limits: [1, 2]}", "w.yaml")); }),
                  "w.yaml: step.limits: expected 3 numbers, got 2");
        EXPECT_EQ(error_of([] { read<Walk>(Document::partial_from_string("step: {height: .nan}", "w.yaml")); }),
                  "w.yaml: step.height: expected a finite decimal number (m), got '.nan'");
    }

    TEST(Config, ParseErrorsNameTheFileAndLine) {
        const std::string e = error_of([] { Document::partial_from_string("a: [1, 2\nb: 3", "bad.yaml"); });
        EXPECT_EQ(e.rfind("bad.yaml: YAML parse error at line ", 0), 0U) << e;
        EXPECT_EQ(error_of([] { Document::partial_from_string("- 1\n- 2", "list.yaml"); }),
                  "list.yaml: expected a mapping of keys at the top level");
    }

    TEST_F(ConfigFiles, LayersMergeMapsAndReplaceScalarsAndSequences) {
        const auto base =
            write("Walk.yaml",
                  "enabled: true\nname: base\ngait: walk\noffsets: [0, 0]\ngain_matrix: [[1, 0], [0, 1]]\n"
                  "step: {height: 0.05, period: 0.5, limits: [0.1, 0.1, 0.1]}\n"
                  "servos: [{id: 1, gain: 1}, {id: 2, gain: 1}]\n");
        const auto platform = write("sim.yaml", "step: {height: 0.06}\nservos: [{id: 7, gain: 1}]\n");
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
        const auto base     = write("Walk.yaml", std::string(FULL) + STEP);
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
        EXPECT_EQ(error_of([&] { Document::layered({absent}); }), absent.string() + ": no such file");
    }

    TEST(Config, ReaderFailNamesTheKey) {
        const Document doc = Document::partial_from_string("a: {b: 1}", "x.yaml");
        Reader top(doc, doc.root(), "");
        EXPECT_EQ(error_of([&] { top.section("a", [](Reader& r) { r.fail("b", "must be even"); }); }),
                  "x.yaml: a.b: must be even");
        EXPECT_TRUE(top.has("a"));
        EXPECT_FALSE(top.has("c"));
    }

    // the rules of Config.hpp, one test each

    TEST(ConfigRules, DefaultLayerMustGiveEveryKey) {
        EXPECT_EQ(error_of([] { read<Walk>(Document::from_string("", "Walk.yaml")); }),
                  "Walk.yaml: enabled: missing; expected true or false");
        EXPECT_EQ(error_of([] { read<Walk>(Document::from_string(FULL, "Walk.yaml")); }),
                  "Walk.yaml: step: missing; expected a mapping");
        EXPECT_EQ(
            error_of([] {
                read<Walk>(Document::from_string(std::string(FULL) + "step: {height: 0.05, period: 0.5}", "Walk.yaml"));
            }),
            "Walk.yaml: step.limits: missing; expected a sequence of 3 numbers");
        EXPECT_EQ(error_of([] {
                      read<Walk>(Document::from_string(std::string(FULL) + STEP + "servos: [{id: 1}]", "W.yaml"));
                  }),
                  "W.yaml: servos: given twice (lines 4 and 8); each key may appear once");
        EXPECT_EQ(
            error_of([] {
                read<Walk>(Document::from_string(std::string(FULL) + "step: {heigth: 0.05, period: 0.5}", "Walk.yaml"));
            }),
            "Walk.yaml: step.height: missing; expected a number (m) ('heigth' is given: a misspelling?)");
        const std::string text = std::string(FULL) + STEP;
        EXPECT_NO_THROW(read<Walk>(Document::from_string(text, "Walk.yaml")));
    }

    TEST(ConfigRules, KeyWithoutValueIsAnError) {
        EXPECT_EQ(error_of([] { read<Walk>(Document::partial_from_string("name:", "w.yaml")); }),
                  "w.yaml: name: no value; expected a string");
        EXPECT_EQ(error_of([] { read<Walk>(Document::partial_from_string("step: {height: ~}", "w.yaml")); }),
                  "w.yaml: step.height: no value; expected a number (m)");
        EXPECT_EQ(error_of([] { read<Walk>(Document::partial_from_string("step:\n", "w.yaml")); }),
                  "w.yaml: step: no value; expected a mapping");
        EXPECT_EQ(error_of([] { read<Walk>(Document::partial_from_string("servos: [~]", "w.yaml")); }),
                  "w.yaml: servos[0]: no value; expected a mapping");
    }

    TEST(ConfigRules, DuplicateKeysAtAnyDepthAreErrors) {
        EXPECT_EQ(error_of([] { Document::from_string("a: 1\nb: 2\na: 3\n", "d.yaml"); }),
                  "d.yaml: a: given twice (lines 1 and 3); each key may appear once");
        EXPECT_EQ(error_of([] { Document::from_string("a:\n  b: 1\n  b: 1\n", "d.yaml"); }),
                  "d.yaml: a.b: given twice (lines 2 and 3); each key may appear once");
        EXPECT_EQ(error_of([] { Document::from_string("s: [{x: 1, x: 2}]", "d.yaml"); }),
                  "d.yaml: s[0].x: given twice (lines 1 and 1); each key may appear once");
    }

    TEST(ConfigRules, NonScalarKeysAreErrorsNamingTheFile) {
        EXPECT_EQ(error_of([] { Document::from_string("? [a, b]\n: 1\n", "k.yaml"); }),
                  "k.yaml: at line 1, column 3: a key must be a plain name, got a sequence");
        EXPECT_EQ(error_of([] { Document::from_string("s: {{a: 1}: 2}", "k.yaml"); }),
                  "k.yaml: s: at line 1, column 5: a key must be a plain name, got a mapping");
    }

    TEST(ConfigRules, IntegersAreDecimalOnly) {
        const auto id = [](const std::string& text) {
            return error_of(
                [&] { read<Walk>(Document::partial_from_string("servos: [{id: " + text + "}]", "i.yaml")); });
        };
        for (const char* bad : {"0640", "0480", "00", "+3", "0x10", "0o7", "1e1", "1_0", "--1", "-", "1.0"}) {
            EXPECT_NE(id(bad).find("expected a decimal integer"), std::string::npos) << bad << ": " << id(bad);
        }
        EXPECT_EQ(id("0"), "no error");
        EXPECT_EQ(id("19"), "no error");
        EXPECT_EQ(id("-1"), "i.yaml: servos[0].id: expected 0 .. 19, got -1");
        EXPECT_EQ(id("99999999999999999999"),
                  "i.yaml: servos[0].id: expected an integer that fits its type, got "
                  "99999999999999999999");
        EXPECT_TRUE(is_decimal_integer("-12"));
        EXPECT_FALSE(is_decimal_integer("012"));
    }

    TEST(ConfigRules, RealNumbersAreDecimalAndFinite) {
        for (const char* good : {"0", "-0.5", "0.25", ".5", "1.", "2e-3", "1E3", "10", "-7.25e+2"}) {
            EXPECT_TRUE(is_decimal_number(good)) << good;
        }
        for (const char* bad : {"0640",
                                "007.5",
                                "0x1p3",
                                ".inf",
                                "-.inf",
                                ".nan",
                                "nan",
                                "inf",
                                "+1",
                                "1e",
                                ".",
                                "e3",
                                "1.2.3",
                                "1,5",
                                ""}) {
            EXPECT_FALSE(is_decimal_number(bad)) << bad;
        }
        EXPECT_EQ(error_of([] { read<Walk>(Document::partial_from_string("step: {height: 1e999}", "w.yaml")); }),
                  "w.yaml: step.height: expected a finite decimal number (m), got '1e999'");
    }

    TEST_F(ConfigFiles, DirectoryIsNotAFile) {
        std::filesystem::create_directories(dir_ / "Walk.yaml");
        EXPECT_EQ(error_of([&] { Document::from_file(dir_ / "Walk.yaml"); }),
                  (dir_ / "Walk.yaml").string() + ": is a directory, expected a YAML file");
        const auto base = write("base.yaml", std::string(FULL) + STEP);
        EXPECT_EQ(error_of([&] {
                      Document::layered({base, dir_ / "Walk.yaml"});
                  }),
                  (dir_ / "Walk.yaml").string() + ": is a directory, expected a YAML file");
        EXPECT_EQ(error_of([] { Document::from_file("/dev/null"); }), "/dev/null: is not a regular file");
    }

    TEST_F(ConfigFiles, OversizedFileIsRefusedBeforeReading) {
        const auto big = write("big.yaml", "a: " + std::string(MAX_FILE_BYTES, '1') + "\n");
        EXPECT_NE(error_of([&] { Document::from_file(big); }).find("more than the"), std::string::npos);
        EXPECT_EQ(read_text(write("t.yaml", "abc"), 3), "abc");
        EXPECT_NE(error_of([&] { read_text(write("t4.yaml", "abcd"), 3); }).find("4 bytes, more than the 3"),
                  std::string::npos);
    }

    TEST(ConfigRules, NestingAndAliasExpansionAreBounded) {
        EXPECT_NE(error_of([] {
                      Document::from_string("a: " + std::string(40, '[') + std::string(40, ']'), "n.yaml");
                  }).find("n.yaml: a"),
                  std::string::npos);
        EXPECT_NE(error_of([] {
                      Document::from_string("a: " + std::string(5000, '[') + std::string(5000, ']'), "n.yaml");
                  }).rfind("n.yaml: ", 0),
                  std::string::npos);
        // "billion laughs": each level repeats the one below ten times
        std::string bomb = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
        for (int i = 1; i < 9; ++i) {
            const std::string level = std::to_string(i);
            const std::string below = std::to_string(i - 1);
            bomb.append("l").append(level).append(": &l").append(level).append(" [");
            for (int j = 0; j < 10; ++j) {
                bomb.append(j == 0 ? "*l" : ", *l").append(below);
            }
            bomb += "]\n";
        }
        EXPECT_NE(error_of([&] { Document::from_string(bomb, "bomb.yaml"); }).find("expands to more than"),
                  std::string::npos);
    }

    TEST(ConfigRules, ListLengthsAreBounded) {
        struct Reads {
            static void go(Reader& r, std::vector<int>& v) { r.list("values", v, 3); }
        };
        const Document doc = Document::from_string("values: [1, 2, 3, 4]", "l.yaml");
        Reader top(doc, doc.root(), "");
        std::vector<int> v;
        EXPECT_EQ(error_of([&] { Reads::go(top, v); }), "l.yaml: values: expected at most 3 elements, got 4");
    }

    struct WithOptional {
        double gain = 1.0;
        std::optional<Servo> spare;
    };
    void read(Reader& r, WithOptional& w) {
        r.optional("gain", w.gain, Range{0.0, 2.0}).optional("spare", w.spare);
    }

    TEST(ConfigRules, OptionalKeysAreDeclaredInRead) {
        const auto none = read<WithOptional>(Document::from_string("{}", "o.yaml"));
        EXPECT_DOUBLE_EQ(none.gain, 1.0);
        EXPECT_FALSE(none.spare);
        const auto some = read<WithOptional>(Document::from_string("gain: 0.5\nspare: {id: 2, gain: 3}", "o.yaml"));
        EXPECT_DOUBLE_EQ(some.gain, 0.5);
        ASSERT_TRUE(some.spare);
        EXPECT_EQ(some.spare->id, 2);
        EXPECT_EQ(error_of([] { read<WithOptional>(Document::from_string("gain:", "o.yaml")); }),
                  "o.yaml: gain: no value; expected a number");
        EXPECT_EQ(error_of([] { read<WithOptional>(Document::from_string("gain: 3", "o.yaml")); }),
                  "o.yaml: gain: expected 0 .. 2, got 3");
        EXPECT_EQ(error_of([] { read<WithOptional>(Document::from_string("spare: {id: 2}", "o.yaml")); }),
                  "o.yaml: spare.gain: missing; expected a number");
    }

}  // namespace kestrel::config::test
