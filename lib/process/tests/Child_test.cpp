// SPDX-License-Identifier: MIT
#include "kestrel/process/Child.hpp"

#include <csignal>
#include <fstream>
#include <iterator>

#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kestrel/framework/TempFolder.hpp"

namespace kestrel::process {
    namespace {

        using ::testing::HasSubstr;

        using kestrel::testing::TempFolder;

        std::string contents(const std::filesystem::path& file) {
            std::ifstream in(file, std::ios::binary);
            return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        }

        TEST(Child, AMissingProgramIsReportedWithItsName) {
            try {
                Child child(make_command({"kestrel-no-such-program", "-x"}, true, {}, {}, {}));
                FAIL() << "a missing program started";
            } catch (const Error& e) {
                EXPECT_THAT(e.what(), HasSubstr("kestrel-no-such-program: cannot start: No such file or directory"));
                EXPECT_THAT(e.what(), HasSubstr("PATH"));
            }
            EXPECT_THROW(Child(make_command({"/nonexistent/ffmpeg"}, false, {}, {}, {})), Error);
            EXPECT_THROW(Child(make_command({""}, false, {}, {}, {})), Error);
            EXPECT_THROW(Child(Command{}), Error);
        }

        TEST(Child, AFileThatIsNotAProgramDoesNotStart) {
            const TempFolder temp("process_noexec");
            std::ofstream(temp.path / "data.txt") << "not a program";
            EXPECT_THROW(Child(make_command({(temp.path / "data.txt").string()}, false, {}, {}, {})), Error);
        }

        TEST(Child, ReportsTheExitStatusOfAProgramThatFails) {
            Child child(make_command({"false"}, false, {}, {}, {}));
            const Status s = child.wait();
            EXPECT_TRUE(s.exited);
            EXPECT_EQ(s.code, 1);
            EXPECT_FALSE(s.success());
            EXPECT_EQ(s.describe(), "exited with status 1");
            EXPECT_EQ(child.wait().code, 1);  // the same status again
            EXPECT_TRUE(run(make_command({"true"}, false, {}, {}, {})).success());
        }

        TEST(Child, ReportsASignalThatEndedIt) {
            Child child(make_command({"sleep", "30"}, false, {}, {}, {}));
            ::kill(child.pid(), SIGKILL);
            const Status s = child.wait();
            EXPECT_FALSE(s.exited);
            EXPECT_EQ(s.signal, SIGKILL);
            EXPECT_THAT(s.describe(), HasSubstr("killed by signal 9"));
        }

        TEST(Child, WritingToAProgramThatExitedAtOnceFailsWithoutSigpipe) {
            // `false` never reads: the writes fail with EPIPE once it has ended, and this process lives on
            Child child(make_command({"false"}, true, {}, {}, {}));
            const std::vector<char> block(1 << 16, 'x');
            bool ok = true;
            for (int i = 0; i < 64 && ok; ++i) {
                ok = child.write(block.data(), block.size());
            }
            EXPECT_FALSE(ok);
            EXPECT_EQ(child.input_error(), "stopped reading its input");
            EXPECT_FALSE(child.write(block.data(), 1));  // and stays failed
            EXPECT_EQ(child.wait().code, 1);
            sigset_t pending;
            sigpending(&pending);
            EXPECT_EQ(sigismember(&pending, SIGPIPE), 0) << "a SIGPIPE was left pending";
        }

        TEST(Child, AProgramThatClosesItsInputEarlyEndsTheWritesCleanly) {
            const TempFolder temp("process_head");
            Child child(make_command({"head", "-c", "1"}, true, temp.path / "out.txt", {}, {}));
            const std::vector<char> block(1 << 16, 'y');
            bool ok = true;
            for (int i = 0; i < 256 && ok; ++i) {
                ok = child.write(block.data(), block.size());
            }
            EXPECT_FALSE(ok) << "head -c 1 took 16 MiB";
            const Status s = child.wait();
            EXPECT_TRUE(s.success()) << s.describe();
            EXPECT_EQ(contents(temp.path / "out.txt"), "y");
        }

        TEST(Child, DeliversEveryByteToCat) {
            const TempFolder temp("process_cat");
            Child child(make_command({"cat"}, true, temp.path / "out.bin", {}, {}));
            std::string sent;
            for (int i = 0; i < 300000; ++i) {
                sent.push_back(static_cast<char>(i * 7 % 256));
            }
            ASSERT_TRUE(child.write(sent.data(), sent.size()));
            EXPECT_TRUE(child.wait().success());
            EXPECT_EQ(contents(temp.path / "out.bin"), sent);
        }

        TEST(Child, ArgumentsReachTheProgramUnchangedWithNoShell) {
            // a shell would run the touch hidden in a name; the argument vector hands each over as one file name
            const TempFolder temp("process_inject");
            const std::vector<std::string> names = {
                "x.mp4'; touch INJECTED; echo '",
                "a\"b`touch INJECTED`$(touch INJECTED).mp4",
                "semi;colon && touch INJECTED | cat > x",
                "it's a * file?.mp4",
                "-rf",
                " leading space",
                "new\nline",
            };
            for (const std::string& name : names) {
                Command touch           = make_command({"touch", "--", name});
                touch.working_directory = temp.path;
                const Status s          = run(touch);
                EXPECT_TRUE(s.success()) << name;
                EXPECT_TRUE(std::filesystem::exists(temp.path / name)) << name;
            }
            EXPECT_FALSE(std::filesystem::exists(temp.path / "INJECTED")) << "a shell ran";
            EXPECT_EQ(std::distance(std::filesystem::directory_iterator(temp.path), {}), names.size());
        }

        TEST(Child, StartsWithDefaultSigpipeEvenWhenThisProcessIgnoresIt) {
            // an ignored SIGPIPE would be inherited through exec; the child gets the default back
            const TempFolder temp("process_sigdef");
            const auto before = std::signal(SIGPIPE, SIG_IGN);
            const Status s =
                run(make_command({"grep", "SigIgn", "/proc/self/status"}, false, temp.path / "o.txt", {}, {}));
            std::signal(SIGPIPE, before);
            ASSERT_TRUE(s.success());
            const std::string line = contents(temp.path / "o.txt");
            // SigIgn is a hex mask; SIGPIPE (13) is bit 12, i.e. 0x1000
            const auto mask = std::stoull(line.substr(line.find(':') + 1), nullptr, 16);
            EXPECT_EQ(mask & (1ULL << (SIGPIPE - 1)), 0U) << line;
        }

        TEST(Child, RunsWithTheGivenEnvironmentAndOutputFiles) {
            const TempFolder temp("process_env");
            const Status s = run(make_command({"/usr/bin/env"},
                                              false,
                                              temp.path / "o.txt",
                                              temp.path / "e.txt",
                                              std::vector<std::string>{"KESTREL_X=1"}));
            EXPECT_TRUE(s.success());
            EXPECT_EQ(contents(temp.path / "o.txt"), "KESTREL_X=1\n");
            const Status bad =
                run(make_command({"ls", (temp.path / "none").string()}, false, {}, temp.path / "e.txt", {}));
            EXPECT_FALSE(bad.success());
            EXPECT_THAT(contents(temp.path / "e.txt"), HasSubstr("none"));
        }

        TEST(Child, ADestroyedUnfinishedChildIsStoppedAndReaped) {
            pid_t pid = -1;
            {
                Child child(make_command({"sleep", "30"}, true, {}, {}, {}));
                pid = child.pid();
            }
            // reaped: the pid is no child of ours any more
            EXPECT_EQ(::waitpid(pid, nullptr, WNOHANG), -1);
        }

    }  // namespace
}  // namespace kestrel::process
