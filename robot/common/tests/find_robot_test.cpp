// SPDX-License-Identifier: MIT
// kestrel_find_robot run as a program: a robot is found (status 0), an unknown one is status 1 with the places
// looked in, a bad command line is status 64.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kestrel/process/Child.hpp"

namespace {

    using ::testing::HasSubstr;
    namespace process = kestrel::process;

    process::Captured find_robot(std::vector<std::string> args) {
        args.insert(args.begin(), KESTREL_FIND_ROBOT);
        return process::capture(process::make_command(std::move(args)));
    }

    TEST(FindRobot, PrintsTheFolderOfAKnownRobot) {
        const auto r = find_robot({"nugus"});
        EXPECT_EQ(r.status.code, 0) << r.err;
        EXPECT_THAT(r.out, HasSubstr("nugus\n"));
    }

    TEST(FindRobot, AnUnknownRobotIsStatus1WithThePlacesLookedIn) {
        for (const char* name : {"no_such_robot", "..", "../nugus", "."}) {
            const auto r = find_robot({name});
            EXPECT_EQ(r.status.code, 1) << name << r.err;
            EXPECT_THAT(r.err, HasSubstr(std::string("robot '") + name + "'")) << name;
        }
    }

    TEST(FindRobot, AnAnswerThatCannotBeWrittenIsNotASuccess) {
        const auto r = process::run(process::make_command({KESTREL_FIND_ROBOT, "nugus"}, false, "/dev/full"));
        EXPECT_EQ(r.code, 1);
    }

    TEST(FindRobot, BadCommandLinesAreStatus64) {
        const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
            {{}, "kestrel_find_robot: ROBOT: missing (a non-empty robot name)"},
            {{"nugus", "other"}, "kestrel_find_robot: unexpected argument 'other'"},
            {{""}, "kestrel_find_robot: ROBOT: expected a non-empty robot name, got ''"},
            {{"--all"}, "kestrel_find_robot: --all: unknown option"},
            {{"-x", "nugus"}, "kestrel_find_robot: -x: unknown option"},
        };
        for (const auto& [args, message] : cases) {
            const auto r = find_robot(args);
            EXPECT_EQ(r.status.code, 64) << message << r.err;
            EXPECT_THAT(r.err, HasSubstr(message));
            EXPECT_THAT(r.err, HasSubstr("usage: kestrel_find_robot ROBOT"));
        }
        const auto help = find_robot({"--help"});
        EXPECT_EQ(help.status.code, 0);
        EXPECT_THAT(help.out, HasSubstr("usage: kestrel_find_robot ROBOT"));
    }

}  // namespace
