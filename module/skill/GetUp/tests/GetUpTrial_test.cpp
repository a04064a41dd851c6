// SPDX-License-Identifier: MIT
// getup_trial run as a program: bad command lines are refused with status 64 before any trial; a scripts folder
// with a missing, empty or broken script is an error naming the file (status 1), never an abort.
#include <fstream>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kestrel/framework/TempFolder.hpp"
#include "kestrel/process/Child.hpp"

namespace {

    using ::testing::HasSubstr;
    namespace process = kestrel::process;

    const std::filesystem::path SCRIPTS = std::filesystem::path(KESTREL_SOURCE_DIR) / "robot/nugus/scripts";

    using kestrel::testing::TempFolder;

    process::Captured trial(std::vector<std::string> args) {
        args.insert(args.begin(), KESTREL_GETUP_TRIAL);
        return process::capture(process::make_command(std::move(args)));
    }

    TEST(GetUpTrial, RefusesBadCommandLinesWithStatus64) {
        const std::string s                                                       = SCRIPTS.string();
        const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
            {{}, "getup_trial: SCRIPTS: missing (an existing folder)"},
            {{s, "front", "0"}, "getup_trial: LAST: missing (an integer in 0..1000000000)"},
            {{s, "sideways", "0", "1"}, "getup_trial: CASE: expected one of front|back|left|right, got 'sideways'"},
            {{s, "front", "1x", "2"}, "getup_trial: FIRST: expected an integer in 0..1000000000, got '1x'"},
            {{s, "front", "-1", "2"}, "FIRST: expected an integer in 0..1000000000, got '-1'"},
            {{s, "front", "0", "abc"}, "LAST: expected an integer in 0..1000000000, got 'abc'"},
            {{s, "front", "0", "1.5"}, "got '1.5'"},
            {{s, "front", "007", "8"}, "got '007' (a leading zero"},
            {{s, "front", "0", "99999999999999999999"}, "got '99999999999999999999'"},
            {{s, "front", "5", "2"}, "getup_trial: seeds 5..2: expected first <= last and at most 10000 seeds"},
            {{s, "front", "0", "10000"}, "at most 10000 seeds"},
            {{s, "front", "0", "1", "--trace", "extra"}, "getup_trial: unexpected argument 'extra'"},
            {{s, "front", "0", "1", "--tracee"}, "getup_trial: --tracee: unknown option"},
            {{s, "front", "0", "1", "--trace=1"}, "getup_trial: --trace: takes no value, got '1'"},
            {{"/nonexistent/scripts", "front", "0", "1"},
             "SCRIPTS: expected an existing folder, got "
             "'/nonexistent/scripts' (no such folder)"},
            {{(SCRIPTS / "Stand.yaml").string(), "front", "0", "1"}, "(not a folder)"},
        };
        for (const auto& [args, message] : cases) {
            const auto r = trial(args);
            EXPECT_EQ(r.status.code, 64) << message << "\n" << r.err;
            EXPECT_THAT(r.err, HasSubstr(message));
            EXPECT_THAT(r.err, HasSubstr("usage: getup_trial SCRIPTS CASE FIRST LAST [--trace]"));
            EXPECT_TRUE(r.out.empty()) << r.out;
        }
    }

    TEST(GetUpTrial, ABadScriptIsAnErrorNamingTheFileNotAnAbort) {
        const TempFolder temp("getup_trial_bad");
        // each: what StandUpFront.yaml holds (nothing: missing), what the message must name
        const std::vector<std::pair<std::optional<std::string>, std::string>> cases = {
            {std::nullopt, "StandUpFront.yaml: missing (the Front case plays it)"},
            {"", "StandUpFront.yaml"},
            {"frames: [[[", "StandUpFront.yaml"},
            {"frames:\n  - {duration: -1, positions: {}}\n", "StandUpFront.yaml"},
            {"not: a script\n", "StandUpFront.yaml"},
        };
        for (const auto& [text, message] : cases) {
            std::filesystem::remove(temp.path / "StandUpFront.yaml");
            if (text) {
                std::ofstream(temp.path / "StandUpFront.yaml") << *text;
            }
            const auto r = trial({temp.path.string(), "front", "0", "0"});
            EXPECT_EQ(r.status.signal, 0) << "killed by a signal: " << r.err;
            EXPECT_EQ(r.status.code, 1) << r.err;
            EXPECT_THAT(r.err, HasSubstr(message));
            EXPECT_THAT(r.err, HasSubstr((temp.path / "StandUpFront.yaml").string()));
            EXPECT_THAT(r.out, testing::Not(HasSubstr("stood")));
        }
    }

    TEST(GetUpTrial, HelpPrintsTheArguments) {
        const auto r = trial({"--help"});
        EXPECT_EQ(r.status.code, 0);
        EXPECT_THAT(r.out, HasSubstr("CASE"));
    }

}  // namespace
