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
                config::read<FieldDescription>(config::Document::from_string(yaml, "test.yaml"));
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
            EXPECT_EQ(m.description().goal.depth, 0.6);  // default kept
            EXPECT_TRUE(m.on_line({3.0, 0.0}));          // goal line at x = 3
        }

        TEST(FieldDescriptionConfig, ImpossibleFieldNamesFileAndKey) {
            EXPECT_EQ(rejection("width: 6\ngoal:\n  width: 7\n"),
                      "test.yaml: goal.width: 7 m goal (7.2 m with its posts) is not narrower than the 6 m field");
            EXPECT_EQ(rejection("length: -2\n"), "test.yaml: length: expected a positive size, got -2 m");
        }

        TEST(FieldDescriptionConfig, UnknownKeyIsAnError) {
            const auto text = rejection("lenght: 9\n");
            EXPECT_NE(text.find("lenght"), std::string::npos) << text;
        }

        TEST(FieldDescriptionConfig, MissingFileIsAnError) {
            EXPECT_THROW(load_field(DATA / "no_such_field.yaml"), config::Error);
        }

    }  // namespace
}  // namespace kestrel::field
