// SPDX-License-Identifier: MIT
#include "kestrel/field/FieldDescription.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace kestrel::field {
    namespace {

        // the message of the InvalidField that validate() throws, or "" when it accepts
        std::string rejection(const FieldDescription& f) {
            try {
                validate(f);
            } catch (const InvalidField& e) {
                return e.what();
            }
            return "";
        }

        TEST(FieldDescription, LeagueDefaultsAreValid) {
            EXPECT_TRUE(problems(FieldDescription{}).empty());
            EXPECT_NO_THROW(validate(FieldDescription{}));
        }

        TEST(FieldDescription, LabSizedFieldIsValid) {
            // the NUbots lab: 1.8 m goal, 2.9 x 0.9 m goal area, 3.9 x 1.9 m penalty area on a small field
            FieldDescription lab;
            lab.length                 = 6.0;
            lab.width                  = 4.5;
            lab.goal.width             = 1.8;
            lab.goal_area_width        = 2.9;
            lab.goal_area_length       = 0.9;
            lab.penalty_area_width     = 3.9;
            lab.penalty_area_length    = 1.9;
            lab.centre_circle_diameter = 1.2;
            lab.penalty_mark_distance  = 1.3;
            lab.border_strip_width     = 0.7;
            EXPECT_EQ(rejection(lab), "");
        }

        TEST(FieldDescription, NegativeSizeNamesTheKey) {
            FieldDescription f;
            f.length = -9.0;
            EXPECT_EQ(rejection(f), "field.length: expected a positive size, got -9 m");
        }

        TEST(FieldDescription, NonFiniteSizeIsRejected) {
            FieldDescription f;
            f.goal.depth = std::numeric_limits<double>::quiet_NaN();
            EXPECT_NE(rejection(f).find("field.goal.depth: expected a positive size"), std::string::npos);
        }

        TEST(FieldDescription, GoalWiderThanFieldNamesTheGoal) {
            FieldDescription f;
            f.goal.width    = 7.0;
            const auto text = rejection(f);
            EXPECT_NE(text.find("field.goal.width: 7 m goal (7.2 m with its posts) is not narrower than the 6 m field"),
                      std::string::npos)
                << text;
        }

        TEST(FieldDescription, EveryProblemIsReported) {
            FieldDescription f;
            f.width          = 1.4;  // narrower than goal, both areas and the circle
            const auto found = problems(f);
            std::vector<std::string> keys;
            for (const auto& p : found) {
                keys.push_back(p.key);
            }
            for (const char* key : {"goal.width", "goal_area_width", "penalty_area_width", "centre_circle_diameter"}) {
                EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
            }
            EXPECT_EQ(InvalidField(found).problems().size(), found.size());
        }

        TEST(FieldDescription, AreasMustNest) {
            FieldDescription f;
            f.goal_area_length = 2.5;  // deeper than the 2 m penalty area
            EXPECT_NE(rejection(f).find("larger than the penalty area"), std::string::npos);
            FieldDescription g;
            g.penalty_area_length = 5.0;  // beyond the halfway line
            EXPECT_NE(rejection(g).find("field.penalty_area_length: 5 m does not fit in a 4.5 m half"),
                      std::string::npos);
        }

        TEST(FieldDescription, LinesMustBeThin) {
            FieldDescription f;
            f.line_width = 0.6;
            EXPECT_NE(rejection(f).find("field.line_width"), std::string::npos);
        }

        TEST(FieldDescription, GoalMustFitTheBorder) {
            FieldDescription f;
            f.border_strip_width = 0.3;
            EXPECT_NE(rejection(f).find("field.goal.depth: 0.6 m goal does not fit in the 0.3 m border strip"),
                      std::string::npos);
        }

    }  // namespace
}  // namespace kestrel::field
