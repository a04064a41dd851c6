// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// A child process started from an argument vector (no shell), fed through a pipe to its stdin.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/types.h>

namespace kestrel::process {

    /// A child that could not be started; what() names the program and the reason.
    class Error : public std::runtime_error {
    public:
        using std::runtime_error::runtime_error;
    };

    /// How a child ended.
    struct Status {
        bool exited = false;  ///< it returned from main or called exit; `code` holds the status
        int code    = 0;      ///< exit status when `exited`
        int signal  = 0;      ///< the signal that ended it when not `exited`

        [[nodiscard]] bool success() const { return exited && code == 0; }
        /// "exited with status 1", "was killed by signal 9 (Killed)".
        [[nodiscard]] std::string describe() const;
    };

    /// What to start and how to connect it.
    struct Command {
        std::vector<std::string> argv;      ///< argv[0] is looked up on this process's PATH unless it has a '/'
        bool stdin_pipe = false;            ///< give the child a pipe as stdin (write()), else /dev/null
        std::filesystem::path stdout_file;  ///< empty: this process's stdout; else created or truncated
        std::filesystem::path stderr_file;  ///< empty: this process's stderr; else created or truncated
        /// the child's environment ("NAME=value"); empty optional: this process's
        std::optional<std::vector<std::string>> environment;
        std::filesystem::path working_directory;  ///< empty: this process's
    };

    /// A Command from its parts (the fields left out keep their defaults).
    Command make_command(std::vector<std::string> argv,
                         bool stdin_pipe                                     = false,
                         std::filesystem::path stdout_file                   = {},
                         std::filesystem::path stderr_file                   = {},
                         std::optional<std::vector<std::string>> environment = {});

    /// A running child process. It is started by posix_spawnp from an argument vector, so no shell ever reads its
    /// arguments; a program that cannot be started (missing, not executable) throws Error at construction. Writes
    /// to its stdin never raise SIGPIPE: a child that closed its stdin (or died) makes write() return false. The
    /// child starts with default signal handling and an empty signal mask whatever this process uses. Not copyable;
    /// the destructor of a child not yet waited for closes its stdin, stops it with SIGTERM and reaps it.
    class Child {
    public:
        /// Starts `command`; throws Error "<program>: cannot start: <reason>".
        explicit Child(const Command& command);
        ~Child();
        Child(const Child&)            = delete;
        Child& operator=(const Child&) = delete;
        Child(Child&& other) noexcept;
        Child& operator=(Child&& other) = delete;

        /// Writes all `size` bytes to the child's stdin. False, and nothing more is written ever after, when the
        /// child has closed its stdin or ended (EPIPE) or the pipe failed otherwise; input_error() says which.
        bool write(const void* data, std::size_t size);
        /// The reason the last write() failed, empty while every write succeeded.
        [[nodiscard]] const std::string& input_error() const { return input_error_; }
        /// Closes the child's stdin (it sees end of file); idempotent.
        void close_input();
        /// Closes its stdin and waits for the child to end; repeated calls return the same status.
        Status wait();

        [[nodiscard]] pid_t pid() const { return pid_; }
        /// argv[0], for messages.
        [[nodiscard]] const std::string& program() const { return program_; }

    private:
        std::string program_;
        pid_t pid_ = -1;
        int input_ = -1;  ///< write end of the stdin pipe, -1 when closed or never opened
        std::optional<Status> status_;
        std::string input_error_;
    };

    /// Runs `command` to its end (stdin /dev/null unless given `input` through a pipe) and returns how it ended.
    Status run(Command command, const std::string& input = {});

    /// What a finished program printed and how it ended.
    struct Captured {
        Status status;
        std::string out;  ///< its stdout
        std::string err;  ///< its stderr
    };
    /// Runs `command` to its end with its stdout and stderr captured (through temporary files; the command's own
    /// stdout_file and stderr_file are replaced). For tests and tools that read another program's answer.
    Captured capture(Command command);

}  // namespace kestrel::process
