// SPDX-License-Identifier: MIT
#include "kestrel/field/FieldDescription_config.hpp"

#include <gtest/gtest.h>

#include "kestrel/config/Config.hpp"
#include "kestrel/field/FieldModel.hpp"

namespace kestrel::field {
    namespace {

        const std::filesystem::path DATA = std::filesystem::path(KESTREL_SOURCE_DIR) / "lib/field/data";

        std::string rejection(const std::string& yaml) {
            try {
                config::read<FieldDescription>(config::Document::partial_from_string(yaml, "test.yaml"));
            } catch (const config::Error& e) {
                return e.what();
            }
            return "";
        }

        TEST(FieldDescriptionConfig, KidSizeFileEqualsDefaults) {
            const auto f = load_field(DATA / "kidsize.yaml");
            const FieldDescription d;
            EXPECT_EQ(f.length, d.length);
            EXPECT_EQ(f.width, d.width);
            EXPECT_EQ(f.goal.width, d.goal.width);
            EXPECT_EQ(f.goal.crossbar_height, d.goal.crossbar_height);
            EXPECT_EQ(f.penalty_mark_distance, d.penalty_mark_distance);
        }

        TEST(FieldDescriptionConfig, LabFileOverridesSomeKeys) {
            const FieldModel m{load_field(DATA / "lab.yaml")};
            EXPECT_EQ(m.description().length, 6.0);
            EXPECT_EQ(m.description().goal.width, 1.8);
            EXPECT_EQ(m.description().goal.depth, 0.6);
            EXPECT_TRUE(m.on_line({3.0, 0.0}));  // goal line at x = 3
        }

        TEST(FieldDescriptionConfig, ImpossibleFieldNamesFileAndKey) {
            EXPECT_EQ(rejection("width: 6\ngoal:\n  width: 7\n"),
                      "test.yaml: goal.width: 7 m goal (7.2 m with its posts) is not narrower than the 6 m field");
            EXPECT_EQ(rejection("length: -2\n"), "test.yaml: length: expected 1 .. 30 m, got -2");
        }

        TEST(FieldDescriptionConfig, UnknownKeyIsAnError) {
            const auto text = rejection("lenght: 9\n");
            EXPECT_NE(text.find("lenght"), std::string::npos) << text;
        }

        TEST(FieldDescriptionConfig, SizesAreBoundedByTheLeaguesLargestFieldWithAMargin) {
            EXPECT_EQ(rejection("length: 1000\n"), "test.yaml: length: expected 1 .. 30 m, got 1000");
            EXPECT_EQ(rejection("width: 600\n"), "test.yaml: width: expected 1 .. 20 m, got 600");
            EXPECT_EQ(rejection("border_strip_width: 100\n"),
                      "test.yaml: border_strip_width: expected 0 .. 5 m, got 100");
            EXPECT_EQ(rejection("line_width: 0.0001\n"), "test.yaml: line_width: expected 0.01 .. 0.5 m, got 0.0001");
        }

        TEST(FieldDescriptionConfig, AFieldFileGivesEveryKey) {
            try {
                (void)config::read<FieldDescription>(config::Document::from_string("length: 9\n", "f.yaml"));
                FAIL() << "a partial field file loaded";
            } catch (const config::Error& e) {
                EXPECT_EQ(std::string(e.what()), "f.yaml: width: missing; expected a number (m)");
            }
            EXPECT_THROW(load_field(DATA), config::Error);  // a directory
        }

        TEST(FieldDescriptionConfig, MissingFileIsAnError) {
            EXPECT_THROW(load_field(DATA / "no_such_field.yaml"), config::Error);
        }

    }  // namespace
}  // namespace kestrel::field
