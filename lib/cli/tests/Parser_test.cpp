// SPDX-License-Identifier: MIT
#include "kestrel/cli/Parser.hpp"

#include <fstream>
#include <optional>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace kestrel::cli {
    namespace {

        using ::testing::HasSubstr;

        /// The UsageError message of parsing `args`, or "<no error>".
        std::string error_of(Parser& p, const std::vector<std::string>& args) {
            try {
                p.parse(args);
            } catch (const UsageError& e) {
                return e.what();
            }
            return "<no error>";
        }

        std::string real_error(std::string_view text, const Range& range, std::string_view unit = "s") {
            try {
                parse_real(text, range, unit);
            } catch (const UsageError& e) {
                return e.what();
            }
            return "<no error>";
        }

        std::string integer_error(std::string_view text, std::int64_t min, std::int64_t max) {
            try {
                parse_integer(text, min, max);
            } catch (const UsageError& e) {
                return e.what();
            }
            return "<no error>";
        }

        /// A tool with one option of each kind.
        struct Tool {
            double seconds = 1.0;
            std::optional<double> fps;
            int seed                             = 0;
            enum class Side { FRONT, BACK } side = Side::FRONT;
            std::string name;
            bool trace = false;
            std::filesystem::path in;
            Parser p{"tool", "does a thing"};
            Tool() {
                p.real("--seconds", seconds, Range{0.0, 3600.0, true, false}, "s", "run time")
                    .default_text("1")
                    .real("--fps", fps, Range{1.0, 120.0}, "Hz", "frame rate")
                    .integer("--seed", seed, 0, 1000, "seed")
                    .choice("--side", side, {{"front", Side::FRONT}, {"back", Side::BACK}}, "side")
                    .text("--name", name, "NAME", "a name")
                    .flag("--trace", trace, "trace");
            }
        };

        TEST(ParseReal, ReadsTheWholeTextInsideTheRange) {
            const Range r{0.0, 3600.0, true, false};
            EXPECT_DOUBLE_EQ(parse_real("2.5", r), 2.5);
            EXPECT_DOUBLE_EQ(parse_real("1e3", r), 1000.0);
            EXPECT_DOUBLE_EQ(parse_real(".5", r), 0.5);
            EXPECT_DOUBLE_EQ(parse_real("3600", r), 3600.0);
            EXPECT_DOUBLE_EQ(parse_real("-3", Range{-5.0, 5.0}), -3.0);
        }

        TEST(ParseReal, RefusesTrailingGarbageEmptySignsSpacesAndHex) {
            const Range r{0.0, 3600.0, true, false};
            EXPECT_EQ(real_error("1x", r), "expected a number of s in (0, 3600], got '1x'");
            EXPECT_EQ(real_error("abc", r), "expected a number of s in (0, 3600], got 'abc'");
            EXPECT_EQ(real_error("", r), "expected a number of s in (0, 3600], got ''");
            for (const char* bad : {"+1", " 1", "1 ", "0x10", "1,5", "1.2.3", "--1", "1e", "e3", "-", "."}) {
                EXPECT_THAT(real_error(bad, r), HasSubstr("got '" + std::string(bad) + "'")) << bad;
            }
        }

        TEST(ParseReal, RefusesNanInfinityAndOverflow) {
            const Range any;
            for (const char* bad : {"nan", "NaN", "-nan", "inf", "-inf", "infinity", "INF", "nan(1)"}) {
                EXPECT_THAT(real_error(bad, any), HasSubstr("got '" + std::string(bad) + "'")) << bad;
            }
            EXPECT_THAT(real_error("1e400", any), HasSubstr("beyond what a double holds"));
        }

        TEST(ParseReal, RefusesValuesOutsideTheBoundsWithOpenAndClosedEnds) {
            const Range r{0.0, 3600.0, true, false};
            EXPECT_EQ(real_error("0", r), "expected a number of s in (0, 3600], got '0'");
            EXPECT_EQ(real_error("-1", r), "expected a number of s in (0, 3600], got '-1'");
            EXPECT_EQ(real_error("3600.001", r), "expected a number of s in (0, 3600], got '3600.001'");
            EXPECT_EQ(real_error("5", Range{0.0, 5.0, false, true}, ""), "expected a number in [0, 5), got '5'");
            EXPECT_EQ(real_error("0", Range{0.0, 5.0, false, true}, ""), "<no error>");
        }

        TEST(ParseInteger, ReadsDecimalIntegersInsideTheRange) {
            EXPECT_EQ(parse_integer("0", 0, 10), 0);
            EXPECT_EQ(parse_integer("10", 0, 10), 10);
            EXPECT_EQ(parse_integer("-7", -10, 10), -7);
        }

        TEST(ParseInteger, RefusesGarbageLeadingZerosFractionsAndOutOfRange) {
            EXPECT_EQ(integer_error("1x", 0, 10), "expected an integer in 0..10, got '1x'");
            EXPECT_EQ(integer_error("0640", 0, 1000),
                      "expected an integer in 0..1000, got '0640' (a leading zero; "
                      "write it in decimal)");
            EXPECT_THAT(integer_error("-01", -10, 10), HasSubstr("leading zero"));
            for (const char* bad : {"", "1.0", "+1", " 1", "1e3", "0x10", "-", "nan", "99999999999999999999"}) {
                EXPECT_THAT(integer_error(bad, 0, 1000000), HasSubstr("got '" + std::string(bad) + "'")) << bad;
            }
            EXPECT_EQ(integer_error("-1", 0, 10), "expected an integer in 0..10, got '-1'");
            EXPECT_EQ(integer_error("11", 0, 10), "expected an integer in 0..10, got '11'");
        }

        TEST(Parser, SetsEveryKindOfOptionBothSpellings) {
            Tool t;
            ASSERT_TRUE(
                t.p.parse({"--seconds", "2", "--fps=30", "--seed", "7", "--side", "back", "--name=x", "--trace"}));
            EXPECT_DOUBLE_EQ(t.seconds, 2.0);
            ASSERT_TRUE(t.fps.has_value());
            EXPECT_DOUBLE_EQ(*t.fps, 30.0);
            EXPECT_EQ(t.seed, 7);
            EXPECT_EQ(t.side, Tool::Side::BACK);
            EXPECT_EQ(t.name, "x");
            EXPECT_TRUE(t.trace);
            EXPECT_TRUE(t.p.given("--fps"));
        }

        TEST(Parser, LeavesOptionsNotGivenAtTheirDefaults) {
            Tool t;
            ASSERT_TRUE(t.p.parse(std::vector<std::string>{}));
            EXPECT_DOUBLE_EQ(t.seconds, 1.0);
            EXPECT_FALSE(t.fps.has_value());
            EXPECT_FALSE(t.trace);
            EXPECT_FALSE(t.p.given("--seconds"));
        }

        TEST(Parser, NamesTheOptionAndWhatWasExpected) {
            Tool t;
            EXPECT_EQ(error_of(t.p, {"--seconds", "1x"}), "--seconds: expected a number of s in (0, 3600], got '1x'");
            Tool u;
            EXPECT_EQ(error_of(u.p, {"--seconds=inf"}),
                      "--seconds: expected a number of s in (0, 3600], got 'inf' (not a finite number)");
            Tool v;
            EXPECT_EQ(error_of(v.p, {"--side", "left"}), "--side: expected one of front|back, got 'left'");
            Tool w;
            EXPECT_EQ(error_of(w.p, {"--seed", "-1"}), "--seed: expected an integer in 0..1000, got '-1'");
            Tool x;
            EXPECT_EQ(error_of(x.p, {"--name", ""}), "--name: expected a non-empty NAME, got ''");
        }

        TEST(Parser, RefusesUnknownOptionsAndSingleDashOnes) {
            for (const char* bad : {"--bogus", "--seconds2", "-s", "--Seconds", "---seconds"}) {
                Tool t;
                EXPECT_THAT(error_of(t.p, {bad, "1"}), HasSubstr(": unknown option")) << bad;
            }
        }

        TEST(Parser, RefusesAMissingValue) {
            Tool t;
            EXPECT_EQ(error_of(t.p, {"--seconds"}), "--seconds: needs a value (a number of s in (0, 3600])");
            Tool u;
            EXPECT_THAT(error_of(u.p, {"--name", "--trace"}),
                        HasSubstr("--name: needs a value (a non-empty NAME), got option '--trace'"));
            Tool v;
            EXPECT_EQ(error_of(v.p, {"--name=--trace"}), "<no error>");
            EXPECT_EQ(v.name, "--trace");
            Tool w;
            EXPECT_EQ(error_of(w.p, {"--seconds="}), "--seconds: expected a number of s in (0, 3600], got ''");
        }

        TEST(Parser, RefusesAValueForAFlag) {
            Tool t;
            EXPECT_EQ(error_of(t.p, {"--trace=yes"}), "--trace: takes no value, got 'yes'");
        }

        TEST(Parser, RefusesAnOptionGivenTwice) {
            Tool t;
            EXPECT_EQ(error_of(t.p, {"--seconds", "1", "--seconds=2"}), "--seconds: given twice");
            Tool u;
            EXPECT_EQ(error_of(u.p, {"--trace", "--trace"}), "--trace: given twice");
        }

        TEST(Parser, RefusesStrayArgumentsWhenNoneAreDeclared) {
            Tool t;
            EXPECT_EQ(error_of(t.p, {"abc"}), "unexpected argument 'abc'");
            Tool u;
            EXPECT_EQ(error_of(u.p, {"--", "--trace"}), "unexpected argument '--trace'");
        }

        TEST(Parser, HelpWinsAnywhereBeforeTheEndOfOptions) {
            Tool t;
            EXPECT_FALSE(t.p.parse({"--seconds", "bad", "--help"}));
            Tool u;
            EXPECT_FALSE(u.p.parse({"-h"}));
            Tool v;
            EXPECT_EQ(error_of(v.p, {"--", "--help"}), "unexpected argument '--help'");
        }

        TEST(Parser, PositionalArgumentsInOrderRequiredUnlessOptional) {
            std::string a;
            int b = 0;
            std::string c;
            bool flag = false;
            auto make = [&] {
                Parser p("tool", "x");
                p.text("A", a, "A", "first").integer("B", b, -5, 5, "second").text("C", c, "C", "third").optional();
                p.flag("--flag", flag, "a flag");
                return p;
            };
            Parser p = make();
            ASSERT_TRUE(p.parse({"x", "--flag", "-3"}));
            EXPECT_EQ(a, "x");
            EXPECT_EQ(b, -3);  // a negative number is an argument, not an option
            EXPECT_TRUE(c.empty());
            Parser q = make();
            EXPECT_EQ(error_of(q, {"x"}), "B: missing (an integer in -5..5)");
            Parser r = make();
            EXPECT_EQ(error_of(r, {"x", "1", "y", "z"}), "unexpected argument 'z'");
            Parser s = make();
            ASSERT_TRUE(s.parse({"--", "--x", "2"}));
            EXPECT_EQ(a, "--x");
            Parser t = make();
            EXPECT_EQ(error_of(t, {"x", "1.5"}), "B: expected an integer in -5..5, got '1.5'");
        }

        TEST(Parser, RefusesAMissingRequiredOption) {
            std::string out;
            Parser p("tool", "x");
            p.text("--out", out, "FILE", "output").required();
            EXPECT_EQ(error_of(p, {}), "--out: required (a non-empty FILE)");
        }

        TEST(Parser, ChecksPathsAgainstTheFileSystem) {
            const std::filesystem::path dir =
                std::filesystem::temp_directory_path() / ("kestrel_cli_" + std::to_string(::getpid()));
            std::filesystem::create_directories(dir);
            std::ofstream(dir / "file.txt") << "x";
            auto check = [&](PathKind kind, const std::filesystem::path& value) {
                std::filesystem::path target;
                Parser p("tool", "x");
                p.path("--p", target, kind, "a path");
                return error_of(p, {"--p", value.string()});
            };
            EXPECT_EQ(check(PathKind::INPUT_FILE, dir / "file.txt"), "<no error>");
            EXPECT_THAT(check(PathKind::INPUT_FILE, dir / "none.txt"), HasSubstr("expected an existing file, got"));
            EXPECT_THAT(check(PathKind::INPUT_FILE, dir), HasSubstr("(not a regular file)"));
            EXPECT_EQ(check(PathKind::INPUT_FOLDER, dir), "<no error>");
            EXPECT_THAT(check(PathKind::INPUT_FOLDER, dir / "file.txt"), HasSubstr("(not a folder)"));
            EXPECT_EQ(check(PathKind::OUTPUT_FILE, dir / "new.mp4"), "<no error>");
            EXPECT_EQ(check(PathKind::OUTPUT_FILE, "relative.mp4"), "<no error>");
            EXPECT_THAT(check(PathKind::OUTPUT_FILE, dir / "missing/x.mp4"), HasSubstr("does not exist)"));
            EXPECT_THAT(check(PathKind::OUTPUT_FILE, dir), HasSubstr("(a folder, not a file name)"));
            EXPECT_THAT(check(PathKind::OUTPUT_FILE, dir / "x" / ".."), HasSubstr("(a folder, not a file name)"));
            EXPECT_EQ(check(PathKind::OUTPUT_FOLDER, dir / "new/deeper"), "<no error>");
            EXPECT_THAT(check(PathKind::OUTPUT_FOLDER, dir / "file.txt"), HasSubstr("an existing file, not a folder"));
            EXPECT_THAT(check(PathKind::OUTPUT_FILE, ""), HasSubstr("got ''"));
            std::filesystem::remove_all(dir);
        }

        TEST(Parser, UsageAndHelpListEveryOption) {
            Tool t;
            EXPECT_EQ(t.p.usage_line(),
                      "usage: tool [--seconds X] [--fps X] [--seed N] [--side front|back] [--name NAME] [--trace]");
            const std::string help = t.p.help();
            EXPECT_THAT(help, HasSubstr("does a thing"));
            EXPECT_THAT(help, HasSubstr("  --seconds X        run time, (0, 3600] s (default 1)\n"));
            EXPECT_THAT(help, HasSubstr("--help"));
            EXPECT_THAT(help, HasSubstr("64 a bad command line"));
        }

        TEST(RunMain, HelpGoesToStdoutWithStatusZero) {
            Tool t;
            const char* argv[] = {"tool", "--help"};
            bool ran           = false;
            testing::internal::CaptureStdout();
            const int rc = run_main(t.p, 2, argv, [&] {
                ran = true;
                return 0;
            });
            EXPECT_THAT(testing::internal::GetCapturedStdout(), HasSubstr("usage: tool"));
            EXPECT_EQ(rc, EXIT_OK);
            EXPECT_FALSE(ran);
        }

        TEST(RunMain, ABadCommandLineGoesToStderrWithUsageAndStatus64) {
            Tool t;
            const char* argv[] = {"tool", "--seconds", "abc"};
            bool ran           = false;
            testing::internal::CaptureStderr();
            const int rc = run_main(t.p, 3, argv, [&] {
                ran = true;
                return 0;
            });
            EXPECT_EQ(testing::internal::GetCapturedStderr(),
                      "tool: --seconds: expected a number of s in (0, 3600], got 'abc'\n" + t.p.usage_line() + "\n");
            EXPECT_EQ(rc, EXIT_USAGE);
            EXPECT_FALSE(ran);
        }

        TEST(RunMain, TheBodysFailuresHaveTheirOwnStatus) {
            const char* argv[] = {"tool"};
            Tool t;
            testing::internal::CaptureStderr();
            EXPECT_EQ(run_main(t.p, 1, argv, []() -> int { throw std::runtime_error("world.yaml: bad"); }),
                      EXIT_FAILED);
            EXPECT_EQ(testing::internal::GetCapturedStderr(), "tool: world.yaml: bad\n");
            Tool u;
            testing::internal::CaptureStderr();
            EXPECT_EQ(run_main(u.p, 1, argv, []() -> int { throw UsageError("--height: outside the model"); }),
                      EXIT_USAGE);
            EXPECT_THAT(testing::internal::GetCapturedStderr(), HasSubstr("tool: --height: outside the model\nusage:"));
            Tool v;
            EXPECT_EQ(run_main(v.p, 1, argv, [] { return 3; }), 3);
        }

    }  // namespace
}  // namespace kestrel::cli
