// SPDX-License-Identifier: MIT
#include "kestrel/process/Child.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iterator>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;  // NOLINT(readability-identifier-naming): POSIX names it

namespace kestrel::process {

    namespace {

        std::string errno_text(int e) {
            return std::strerror(e);  // NOLINT(concurrency-mt-unsafe): messages only, after the failing call
        }

        // owns posix_spawn's attribute and file-action objects for one spawn
        struct SpawnSetup {
            posix_spawn_file_actions_t actions{};
            posix_spawnattr_t attributes{};
            SpawnSetup() {
                posix_spawn_file_actions_init(&actions);
                posix_spawnattr_init(&attributes);
            }
            ~SpawnSetup() {
                posix_spawn_file_actions_destroy(&actions);
                posix_spawnattr_destroy(&attributes);
            }
            SpawnSetup(const SpawnSetup&)            = delete;
            SpawnSetup& operator=(const SpawnSetup&) = delete;
        };

        std::vector<char*> pointers(std::vector<std::string>& strings) {
            std::vector<char*> out;
            out.reserve(strings.size() + 1);
            for (std::string& s : strings) {
                out.push_back(s.data());
            }
            out.push_back(nullptr);
            return out;
        }

    }  // namespace

    std::string Status::describe() const {
        if (exited) {
            return "exited with status " + std::to_string(code);
        }
        const char* name = ::strsignal(signal);  // NOLINT(concurrency-mt-unsafe): messages only
        return "was killed by signal " + std::to_string(signal) + " (" + (name != nullptr ? name : "?") + ")";
    }

    Command make_command(std::vector<std::string> argv,
                         bool stdin_pipe,
                         std::filesystem::path stdout_file,
                         std::filesystem::path stderr_file,
                         std::optional<std::vector<std::string>> environment) {
        Command c;
        c.argv        = std::move(argv);
        c.stdin_pipe  = stdin_pipe;
        c.stdout_file = std::move(stdout_file);
        c.stderr_file = std::move(stderr_file);
        c.environment = std::move(environment);
        return c;
    }

    Child::Child(const Command& command) {
        if (command.argv.empty() || command.argv.front().empty()) {
            throw Error("cannot start a child process without a program name");
        }
        program_ = command.argv.front();
        SpawnSetup setup;

        // stdin: the read end of a pipe whose write end (close-on-exec, so no other child inherits it) stays here
        int pipe_ends[2] = {-1, -1};
        if (command.stdin_pipe) {
            if (::pipe2(pipe_ends, O_CLOEXEC) != 0) {
                throw Error(program_ + ": cannot start: pipe: " + errno_text(errno));
            }
            posix_spawn_file_actions_adddup2(&setup.actions, pipe_ends[0], STDIN_FILENO);
        } else {
            posix_spawn_file_actions_addopen(&setup.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
        }
        if (!command.working_directory.empty()) {
            posix_spawn_file_actions_addchdir_np(&setup.actions, command.working_directory.c_str());
        }
        if (!command.stdout_file.empty()) {
            posix_spawn_file_actions_addopen(
                &setup.actions, STDOUT_FILENO, command.stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        }
        if (!command.stderr_file.empty()) {
            posix_spawn_file_actions_addopen(
                &setup.actions, STDERR_FILENO, command.stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        }

        // the child gets default signal handling and no blocked signals, whatever this process uses (an ignored
        // SIGPIPE would otherwise be inherited through exec)
        sigset_t none;
        sigemptyset(&none);
        sigset_t defaults;
        sigemptyset(&defaults);
        sigaddset(&defaults, SIGPIPE);
        sigaddset(&defaults, SIGINT);
        sigaddset(&defaults, SIGTERM);
        posix_spawnattr_setsigmask(&setup.attributes, &none);
        posix_spawnattr_setsigdefault(&setup.attributes, &defaults);
        posix_spawnattr_setflags(&setup.attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

        std::vector<std::string> args = command.argv;
        std::vector<char*> argv       = pointers(args);
        std::vector<std::string> env;
        std::vector<char*> envp;
        if (command.environment) {
            env  = *command.environment;
            envp = pointers(env);
        }
        // glibc's posix_spawnp reports a failed exec (no such program, not executable) as its result
        const int result = ::posix_spawnp(&pid_,
                                          program_.c_str(),
                                          &setup.actions,
                                          &setup.attributes,
                                          argv.data(),
                                          command.environment ? envp.data() : environ);
        if (command.stdin_pipe) {
            ::close(pipe_ends[0]);
        }
        if (result != 0) {
            if (command.stdin_pipe) {
                ::close(pipe_ends[1]);
            }
            pid_ = -1;
            std::string hint;
            if (result == ENOENT && program_.find('/') == std::string::npos) {
                hint = " (is it installed and on PATH?)";
            }
            throw Error(program_ + ": cannot start: " + errno_text(result) + hint);
        }
        input_ = command.stdin_pipe ? pipe_ends[1] : -1;
    }

    Child::Child(Child&& other) noexcept
        : program_(std::move(other.program_)),
          pid_(other.pid_),
          input_(other.input_),
          status_(other.status_),
          input_error_(std::move(other.input_error_)) {
        other.pid_   = -1;
        other.input_ = -1;
    }

    Child::~Child() {
        if (pid_ > 0 && !status_) {
            close_input();
            // an unfinished child (an exception left its owner early) is stopped rather than waited for forever
            ::kill(pid_, SIGTERM);
            wait();
        }
        close_input();
    }

    bool Child::write(const void* data, std::size_t size) {
        if (input_ < 0 || !input_error_.empty()) {
            if (input_error_.empty()) {
                input_error_ = "its input is closed";
            }
            return false;
        }
        // SIGPIPE is blocked in this thread while writing; one raised by a closed pipe is taken back before the
        // mask is restored, so it neither kills the process nor reaches a handler
        sigset_t pipe_signal;
        sigemptyset(&pipe_signal);
        sigaddset(&pipe_signal, SIGPIPE);
        sigset_t before;
        pthread_sigmask(SIG_BLOCK, &pipe_signal, &before);
        sigset_t pending;
        sigpending(&pending);
        const bool was_pending = sigismember(&pending, SIGPIPE) == 1;

        const auto* bytes = static_cast<const char*>(data);
        int error         = 0;
        while (size > 0) {
            const ssize_t n = ::write(input_, bytes, size);
            if (n < 0) {
                if (errno == EINTR) {
                    continue;
                }
                error = errno;
                break;
            }
            bytes += n;
            size -= static_cast<std::size_t>(n);
        }
        if (error == EPIPE && !was_pending) {
            const timespec no_wait{0, 0};
            while (sigtimedwait(&pipe_signal, nullptr, &no_wait) < 0 && errno == EINTR) {
            }
        }
        pthread_sigmask(SIG_SETMASK, &before, nullptr);

        if (error != 0) {
            input_error_ = error == EPIPE ? "stopped reading its input" : "writing its input: " + errno_text(error);
            return false;
        }
        return true;
    }

    void Child::close_input() {
        if (input_ >= 0) {
            ::close(input_);
            input_ = -1;
        }
    }

    Status Child::wait() {
        if (status_) {
            return *status_;
        }
        close_input();
        Status s;
        if (pid_ <= 0) {
            s.exited = true;
            s.code   = -1;
            status_  = s;
            return s;
        }
        int raw = 0;
        while (::waitpid(pid_, &raw, 0) < 0) {
            if (errno != EINTR) {
                // not our child any more (someone else reaped it): say so rather than invent a status
                s.exited = true;
                s.code   = -1;
                status_  = s;
                return s;
            }
        }
        if (WIFEXITED(raw)) {
            s.exited = true;
            s.code   = WEXITSTATUS(raw);
        } else if (WIFSIGNALED(raw)) {
            s.signal = WTERMSIG(raw);
        }
        status_ = s;
        return s;
    }

    Status run(Command command, const std::string& input) {
        command.stdin_pipe = !input.empty();
        Child child(command);
        if (!input.empty()) {
            child.write(input.data(), input.size());
        }
        return child.wait();
    }

    Captured capture(Command command) {
        // two temporary files, removed whatever happens
        struct Temp {
            std::filesystem::path path;
            Temp() {
                std::string name = (std::filesystem::temp_directory_path() / "kestrel_capture_XXXXXX").string();
                const int fd     = ::mkstemp(name.data());
                if (fd < 0) {
                    throw Error("cannot create a temporary file: " + errno_text(errno));
                }
                ::close(fd);
                path = name;
            }
            ~Temp() {
                std::error_code ec;
                std::filesystem::remove(path, ec);
            }
            Temp(const Temp&)            = delete;
            Temp& operator=(const Temp&) = delete;
            [[nodiscard]] std::string read() const {
                std::ifstream in(path, std::ios::binary);
                return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
            }
        };
        const Temp out;
        const Temp err;
        command.stdout_file = out.path;
        command.stderr_file = err.path;
        Captured c;
        c.status = run(std::move(command));
        c.out    = out.read();
        c.err    = err.read();
        return c;
    }

}  // namespace kestrel::process
