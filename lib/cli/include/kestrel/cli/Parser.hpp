// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The one strict command-line parser of every Kestrel tool and role (rules and exit codes: lib/cli/README.md).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace kestrel::cli {

    /// Exit status of a tool that did what was asked.
    inline constexpr int EXIT_OK = 0;
    /// Exit status of a tool whose run failed (an input file it could not use, an output it could not write, a
    /// measured result that is a failure); the message says which.
    inline constexpr int EXIT_FAILED = 1;
    /// Exit status of a bad command line (sysexits.h EX_USAGE): nothing was run.
    inline constexpr int EXIT_USAGE = 64;

    /// A bad command line; what() names the option (or argument) and what was expected, without the tool's name.
    class UsageError : public std::runtime_error {
    public:
        using std::runtime_error::runtime_error;
    };

    /// Bounds of a real number; either end may be open.
    struct Range {
        double min    = -std::numeric_limits<double>::max();
        double max    = std::numeric_limits<double>::max();
        bool min_open = false;  ///< min itself is outside the range
        bool max_open = false;  ///< max itself is outside the range

        [[nodiscard]] bool contains(double v) const;
        /// "(0, 3600]" style text.
        [[nodiscard]] std::string describe() const;
    };

    /// Parses all of `text` as a finite real number (std::from_chars: decimal or scientific, an optional leading
    /// '-', no '+', no spaces, no hex, no inf or nan) inside `range`; `unit` (may be empty) is named in the error.
    /// Throws UsageError "expected a number of <unit> in <range>, got '<text>'".
    double parse_real(std::string_view text, const Range& range, std::string_view unit = {});

    /// Parses all of `text` as a decimal integer in [min, max] (an optional leading '-', no '+', no leading zeros,
    /// which elsewhere would mean octal). Throws UsageError "expected an integer in min..max, got '<text>'".
    std::int64_t parse_integer(std::string_view text, std::int64_t min, std::int64_t max);

    /// What a path argument must be; checked while parsing so that a run never starts on a path it cannot use.
    enum class PathKind {
        INPUT_FILE,     ///< an existing regular file
        INPUT_FOLDER,   ///< an existing folder
        OUTPUT_FILE,    ///< not a folder, in a folder that exists (the file is created or replaced)
        OUTPUT_FOLDER,  ///< a folder, or nothing yet (the tool creates it); not an existing file
    };

    /// The declared options and positional arguments of one tool, parsed strictly:
    /// - an option is `--name VALUE` or `--name=VALUE`; a flag is `--name` alone;
    /// - a value starting with `--` counts as missing (write `--name=--x` to mean it);
    /// - unknown options, missing values, a value for a flag, an option given twice, missing required options or
    ///   arguments and extra arguments are errors;
    /// - `--` ends the options: everything after it is a positional argument;
    /// - `--help` or `-h` (anywhere before `--`) asks for the help text;
    /// - names starting with `--` declare options, other names declare positional arguments in order.
    class Parser {
    public:
        /// `tool` names the program in messages; `summary` is the help text's first line.
        Parser(std::string tool, std::string summary);

        /// A real number in `range`, in `unit` (SI, named in the help and in errors).
        Parser& real(std::string name, double& target, Range range, const std::string& unit, std::string help);
        /// A real number that may be left out (then `target` stays empty).
        Parser& real(
            std::string name, std::optional<double>& target, Range range, const std::string& unit, std::string help);

        /// An integer in [min, max].
        template <typename T>
        Parser& integer(const std::string& name, T& target, T min, T max, const std::string& help) {
            static_assert(std::is_integral_v<T>);
            const std::string expected = "an integer in " + std::to_string(min) + ".." + std::to_string(max);
            const std::string bounds   = ", " + std::to_string(min) + ".." + std::to_string(max);
            return add(name, "N", help + bounds, expected, true, [&target, min, max](std::string_view v) {
                target = static_cast<T>(parse_integer(v, min, max));
            });
        }

        /// One of `choices`, given by its word.
        template <typename T>
        Parser& choice(const std::string& name,
                       T& target,
                       std::vector<std::pair<std::string, T>> choices,
                       const std::string& help) {
            std::string words;
            for (const auto& c : choices) {
                words += (words.empty() ? "" : "|") + c.first;
            }
            return add(name,
                       words,
                       help,
                       "one of " + words,
                       true,
                       [&target, choices = std::move(choices), words](std::string_view v) {
                           for (const auto& c : choices) {
                               if (c.first == v) {
                                   target = c.second;
                                   return;
                               }
                           }
                           throw UsageError("expected one of " + words + ", got '" + std::string(v) + "'");
                       });
        }

        /// Non-empty text.
        Parser& text(std::string name, std::string& target, const std::string& metavar, std::string help);
        /// A path of the given kind (checked now, against the file system).
        Parser& path(std::string name, std::filesystem::path& target, PathKind kind, std::string help);
        /// A flag: true when given.
        Parser& flag(std::string name, bool& target, std::string help);

        /// The last declared option must be given; a positional argument must be given unless optional().
        Parser& required();
        /// The last declared positional argument may be left out.
        Parser& optional();
        /// Text shown as the last declared option's default in the help.
        Parser& default_text(std::string text);

        /// Parses argv[1..argc). Returns false when help was asked for (nothing else is checked then); throws
        /// UsageError naming the option and what was expected.
        bool parse(int argc, const char* const* argv);
        /// Parses a list of arguments (without the program's name).
        bool parse(const std::vector<std::string>& args);

        /// Whether the option or argument was given on the command line.
        [[nodiscard]] bool given(std::string_view name) const;
        [[nodiscard]] const std::string& tool() const { return tool_; }
        /// "usage: tool [--a X] --b Y ARG".
        [[nodiscard]] std::string usage_line() const;
        /// The usage line, the summary and one line per option and argument.
        [[nodiscard]] std::string help() const;

    private:
        struct Option {
            std::string name;
            std::string metavar;
            std::string help;
            std::string expected;  ///< "a number of s in (0, 3600]", shown in errors of a missing value
            bool takes_value = true;
            bool positional  = false;
            bool required    = false;
            std::string default_text;
            std::function<void(std::string_view)> set;
            bool seen = false;
        };
        Parser& add(std::string name,
                    std::string metavar,
                    std::string help,
                    std::string expected,
                    bool takes_value,
                    std::function<void(std::string_view)> set);
        /// A real option whose parsed value goes to `store` (both real() overloads).
        Parser& real_into(std::string name,
                          Range range,
                          const std::string& unit,
                          std::string help,
                          std::function<void(double)> store);
        void assign(Option& o, std::string_view value);
        Option* find(std::string_view name);

        std::string tool_;
        std::string summary_;
        std::vector<Option> options_;
    };

    /// The `main` of a tool: parses (help to stdout and EXIT_OK; a UsageError to stderr as "<tool>: <message>" and
    /// the usage line, EXIT_USAGE), then runs `body`, whose result is the exit status. A UsageError from `body` (an
    /// option that only a loaded file shows to be wrong) is reported the same way; any other exception is printed
    /// as "<tool>: <what>" with EXIT_FAILED.
    int run_main(Parser& parser, int argc, const char* const* argv, const std::function<int()>& body);

}  // namespace kestrel::cli
