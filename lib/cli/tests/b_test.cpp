// SPDX-License-Identifier: MIT
// ./b's argument checks: every option that needs a value checks it, unknown options, commands and roles are errors
// with status 64 and a message naming them. ./b runs with stand-ins for cmake, ctest, apt and dpkg first on PATH, so
// a check that let a command line through would reach a stand-in (which says so) instead of building anything.
#include <fstream>

#include <sys/stat.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kestrel/process/Child.hpp"

namespace {

    using ::testing::HasSubstr;
    using ::testing::Not;
    namespace process = kestrel::process;

    /// A folder of stand-in programs that print "STAND-IN <name>" and fail.
    struct StandIns {
        std::filesystem::path dir =
            std::filesystem::temp_directory_path() / ("kestrel_b_test_" + std::to_string(::getpid()));
        StandIns() {
            std::filesystem::remove_all(dir);
            std::filesystem::create_directories(dir);
            for (const char* name :
                 {"cmake", "ctest", "ninja", "apt-get", "dpkg-query", "clang-tidy", "clang-format", "sudo"}) {
                const auto file = dir / name;
                std::ofstream(file) << "#!/bin/sh\necho \"STAND-IN " << name << "\" >&2\nexit 99\n";
                std::filesystem::permissions(file, std::filesystem::perms::owner_all);
            }
        }
        ~StandIns() { std::filesystem::remove_all(dir); }
        StandIns(const StandIns&)            = delete;
        StandIns& operator=(const StandIns&) = delete;
    };

    process::Captured b(const StandIns& s, std::vector<std::string> args) {
        args.insert(args.begin(), (std::filesystem::path(KESTREL_SOURCE_DIR) / "b").string());
        return process::capture(process::make_command(
            std::move(args), false, {}, {}, std::vector<std::string>{"PATH=" + s.dir.string() + ":/usr/bin:/bin"}));
    }

    TEST(B, RefusesBadCommandLinesBeforeDoingAnything) {
        const StandIns stand_ins;
        const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
            {{"build", "--preset"}, "b: --preset needs a value (release|debug|asan|tsan)"},
            {{"build", "--preset", "--asan"}, "b: --preset needs a value (release|debug|asan|tsan)"},
            {{"build", "--preset="}, "b: --preset needs a value (release|debug|asan|tsan)"},
            {{"build", "--preset", "fast"}, "b: --preset: expected one of release|debug|asan|tsan, got 'fast'"},
            {{"build", "--preset=x;touch INJECTED"}, "got 'x;touch INJECTED'"},
            {{"build", "--bogus"}, "b: build: unknown option '--bogus'"},
            {{"build", "target", "-j"}, "b: build: unknown option '-j'"},
            {{"test", "--preset"}, "b: --preset needs a value"},
            {{"test", "--bogus"}, "b: test: unknown option '--bogus' (ctest's arguments go after --)"},
            {{"test", "-R", "x"}, "b: test: unknown option '-R'"},
            {{"run"}, "b: run: which role? (demo sim)"},
            {{"run", "--preset"}, "b: --preset needs a value"},
            {{"run", "--preset", "nope", "demo"}, "b: --preset: expected one of release|debug|asan|tsan, got 'nope'"},
            {{"run", "--bogus", "demo"}, "b: run: unknown option '--bogus'"},
            {{"run", "nosuch"}, "b: run: unknown role 'nosuch' (demo sim)"},
            {{"run", "../demo"}, "b: run: unknown role '../demo'"},
            {{"run", "demo;touch INJECTED"}, "b: run: unknown role 'demo;touch INJECTED'"},
            {{"bench", "--bogus"}, "b: bench: unknown option '--bogus'"},
            {{"bench", "sim", "extra"}, "b: bench: unexpected argument 'extra'"},
            {{"bench", "../x"}, "b: bench: expected an area name like 'sim', got '../x'"},
            {{"bench", "--preset"}, "b: --preset needs a value"},
            {{"format", "--fix"}, "b: format: expected nothing or --check, got '--fix'"},
            {{"format", "--check", "x"}, "b: format: expected nothing or --check"},
            {{"lint", "--build-dir"}, "b: --build-dir needs a value (a build folder)"},
            {{"lint", "--build-dir", "--preset", "debug"}, "b: --build-dir needs a value"},
            {{"lint", "--build-dir="}, "b: --build-dir needs a value"},
            {{"lint", "--preset"}, "b: --preset needs a value"},
            {{"lint", "--preset", "nope"}, "b: --preset: expected one of"},
            {{"lint", "--bogus"}, "b: lint: unknown option '--bogus'"},
            {{"module"}, "b: module: expected 'new <layer>/<Name>', got ''"},
            {{"module", "old"}, "b: module: expected 'new <layer>/<Name>', got 'old'"},
            {{"module", "new"}, "b: module new: expected <layer>/<Name> like skill/Walk, got ''"},
            {{"module", "new", "../../etc/X"}, "b: module new: expected <layer>/<Name>"},
            {{"module", "new", "skill/Walk2", "extra"}, "b: module new: unexpected argument 'extra'"},
            {{"setup", "--now"}, "b: setup: takes no arguments, got '--now'"},
            {{"help", "me"}, "b: help: takes no arguments, got 'me'"},
            {{"frobnicate"}, "b: unknown command 'frobnicate'"},
            {{"--preset", "debug"}, "b: unknown command '--preset'"},
        };
        for (const auto& [args, message] : cases) {
            const auto r     = b(stand_ins, args);
            std::string line = "./b";
            for (const auto& a : args) {
                line += " '" + a + "'";
            }
            EXPECT_EQ(r.status.code, 64) << line << "\n" << r.err;
            EXPECT_THAT(r.err, HasSubstr(message)) << line;
            EXPECT_THAT(r.err, Not(HasSubstr("STAND-IN"))) << line << ": reached a program";
            EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(KESTREL_SOURCE_DIR) / "INJECTED")) << line;
        }
    }

    TEST(B, WithoutACommandItPrintsTheUsageAndFails) {
        const StandIns stand_ins;
        const auto none = b(stand_ins, {});
        EXPECT_EQ(none.status.code, 64);
        EXPECT_THAT(none.err, HasSubstr("usage: ./b <command>"));
        const auto help = b(stand_ins, {"help"});
        EXPECT_EQ(help.status.code, 0);
        EXPECT_THAT(help.out, HasSubstr("usage: ./b <command>"));
    }

    TEST(B, AGoodCommandLineGoesOnToTheTools) {
        // the control: a correct command line gets past the checks and reaches a stand-in (dpkg-query first)
        const StandIns stand_ins;
        const auto r = b(stand_ins, {"build", "--preset", "debug"});
        EXPECT_NE(r.status.code, 64) << r.err;
        EXPECT_NE(r.status.code, 0) << r.err;
        EXPECT_THAT(r.err, HasSubstr("STAND-IN")) << r.err;
    }

}  // namespace
