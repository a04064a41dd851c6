// SPDX-License-Identifier: MIT
#include "kestrel/cli/Parser.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <system_error>

namespace kestrel::cli {

    namespace {

        std::string quoted(std::string_view v) {
            return "'" + std::string(v) + "'";
        }

        // shortest text that reads back as the same double
        std::string number_text(double v) {
            std::array<char, 32> buffer{};
            const auto r = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
            return {buffer.data(), r.ptr};
        }

        std::string item_of(bool positional, const std::string& name, bool takes_value, const std::string& metavar) {
            if (positional) {
                return metavar;
            }
            return takes_value ? name + " " + metavar : name;
        }

        std::string expected_real(const Range& range, const std::string& unit) {
            return "a number" + (unit.empty() ? std::string() : " of " + unit) + " in " + range.describe();
        }

    }  // namespace

    bool Range::contains(double v) const {
        const bool above = min_open ? v > min : v >= min;
        const bool below = max_open ? v < max : v <= max;
        return above && below;
    }

    std::string Range::describe() const {
        // appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) about "(" + std::string
        std::string out(min_open ? "(" : "[");
        out.append(number_text(min)).append(", ").append(number_text(max)).append(max_open ? ")" : "]");
        return out;
    }

    double parse_real(std::string_view text, const Range& range, std::string_view unit) {
        const std::string expected = "expected a number" + (unit.empty() ? std::string() : " of " + std::string(unit)) +
                                     " in " + range.describe();
        double v         = 0.0;
        const char* last = text.data() + text.size();
        // from_chars takes no '+', no spaces and (with general) no hex; it does take inf and nan, refused below
        const auto [ptr, ec] = std::from_chars(text.data(), last, v, std::chars_format::general);
        if (text.empty() || ec == std::errc::invalid_argument || ptr != last) {
            throw UsageError(expected + ", got " + quoted(text));
        }
        if (ec == std::errc::result_out_of_range) {
            throw UsageError(expected + ", got " + quoted(text) + " (beyond what a double holds)");
        }
        if (!std::isfinite(v)) {
            throw UsageError(expected + ", got " + quoted(text) + " (not a finite number)");
        }
        if (!range.contains(v)) {
            throw UsageError(expected + ", got " + quoted(text));
        }
        return v;
    }

    std::int64_t parse_integer(std::string_view text, std::int64_t min, std::int64_t max) {
        const std::string expected    = "expected an integer in " + std::to_string(min) + ".." + std::to_string(max);
        const std::string_view digits = !text.empty() && text.front() == '-' ? text.substr(1) : text;
        if (digits.size() > 1 && digits.front() == '0') {
            throw UsageError(expected + ", got " + quoted(text) + " (a leading zero; write it in decimal)");
        }
        std::int64_t v       = 0;
        const char* last     = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), last, v, 10);
        if (text.empty() || ec == std::errc::invalid_argument || ptr != last) {
            throw UsageError(expected + ", got " + quoted(text));
        }
        if (ec == std::errc::result_out_of_range || v < min || v > max) {
            throw UsageError(expected + ", got " + quoted(text));
        }
        return v;
    }

    Parser::Parser(std::string tool, std::string summary) : tool_(std::move(tool)), summary_(std::move(summary)) {}

    Parser& Parser::add(std::string name,
                        std::string metavar,
                        std::string help,
                        std::string expected,
                        bool takes_value,
                        std::function<void(std::string_view)> set) {
        if (find(name) != nullptr || name == "--help" || name == "-h" || name.empty()) {
            throw std::logic_error(tool_ + ": option '" + name + "' is declared twice or reserved");
        }
        Option o;
        o.positional  = name.rfind("--", 0) != 0;
        o.required    = o.positional;
        o.metavar     = o.positional ? name : std::move(metavar);
        o.name        = std::move(name);
        o.help        = std::move(help);
        o.expected    = std::move(expected);
        o.takes_value = takes_value;
        o.set         = std::move(set);
        options_.push_back(std::move(o));
        return *this;
    }

    Parser& Parser::real(std::string name, double& target, Range range, const std::string& unit, std::string help) {
        return real_into(std::move(name), range, unit, std::move(help), [&target](double v) { target = v; });
    }

    Parser& Parser::real(
        std::string name, std::optional<double>& target, Range range, const std::string& unit, std::string help) {
        return real_into(std::move(name), range, unit, std::move(help), [&target](double v) { target = v; });
    }

    Parser& Parser::real_into(
        std::string name, Range range, const std::string& unit, std::string help, std::function<void(double)> store) {
        const std::string expected = expected_real(range, unit);
        return add(std::move(name),
                   "X",
                   std::move(help) + ", " + range.describe() + " " + unit,
                   expected,
                   true,
                   [store = std::move(store), range, unit](std::string_view v) { store(parse_real(v, range, unit)); });
    }

    Parser& Parser::text(std::string name, std::string& target, const std::string& metavar, std::string help) {
        const std::string expected = "a non-empty " + metavar;
        return add(std::move(name), metavar, std::move(help), expected, true, [&target, expected](std::string_view v) {
            if (v.empty()) {
                throw UsageError("expected " + expected + ", got ''");
            }
            target = v;
        });
    }

    Parser& Parser::path(std::string name, std::filesystem::path& target, PathKind kind, std::string help) {
        std::string expected;
        std::string metavar;
        switch (kind) {
            case PathKind::INPUT_FILE:
                expected = "an existing file", metavar = "FILE";
                break;
            case PathKind::INPUT_FOLDER:
                expected = "an existing folder", metavar = "DIR";
                break;
            case PathKind::OUTPUT_FILE:
                expected = "a file in an existing folder", metavar = "FILE";
                break;
            case PathKind::OUTPUT_FOLDER:
                expected = "a folder", metavar = "DIR";
                break;
        }
        return add(
            std::move(name), metavar, std::move(help), expected, true, [&target, kind, expected](std::string_view v) {
                namespace fs = std::filesystem;
                const fs::path p(v);
                std::error_code ec;
                const auto status = fs::status(p, ec);
                std::string why;
                if (kind == PathKind::INPUT_FILE && !fs::is_regular_file(status)) {
                    why = fs::exists(status) ? " (not a regular file)" : " (no such file)";
                } else if (kind == PathKind::INPUT_FOLDER && !fs::is_directory(status)) {
                    why = fs::exists(status) ? " (not a folder)" : " (no such folder)";
                } else if (kind == PathKind::OUTPUT_FILE) {
                    const fs::path folder = p.parent_path().empty() ? fs::path(".") : p.parent_path();
                    if (fs::is_directory(status) || p.filename().empty() || p.filename() == "." ||
                        p.filename() == "..") {
                        why = " (a folder, not a file name)";
                    } else if (!fs::is_directory(folder, ec)) {
                        why = " (the folder '" + folder.string() + "' does not exist)";
                    }
                } else if (kind == PathKind::OUTPUT_FOLDER && fs::exists(status) && !fs::is_directory(status)) {
                    why = " (an existing file, not a folder)";
                }
                if (v.empty() || !why.empty()) {
                    throw UsageError("expected " + expected + ", got " + quoted(v) + why);
                }
                target = p;
            });
    }

    Parser& Parser::flag(std::string name, bool& target, std::string help) {
        return add(
            std::move(name), "", std::move(help), "no value", false, [&target](std::string_view) { target = true; });
    }

    Parser& Parser::required() {
        options_.back().required = true;
        return *this;
    }

    Parser& Parser::optional() {
        options_.back().required = false;
        return *this;
    }

    Parser& Parser::default_text(std::string text) {
        options_.back().default_text = std::move(text);
        return *this;
    }

    Parser::Option* Parser::find(std::string_view name) {
        for (auto& o : options_) {
            if (o.name == name) {
                return &o;
            }
        }
        return nullptr;
    }

    bool Parser::given(std::string_view name) const {
        for (const auto& o : options_) {
            if (o.name == name) {
                return o.seen;
            }
        }
        throw std::logic_error(tool_ + ": " + std::string(name) + " is not declared");
    }

    void Parser::assign(Option& o, std::string_view value) {
        if (o.seen) {
            throw UsageError(o.name + ": given twice");
        }
        o.seen = true;
        try {
            o.set(value);
        } catch (const UsageError& e) {
            throw UsageError(o.name + ": " + e.what());
        }
    }

    bool Parser::parse(int argc, const char* const* argv) {
        std::vector<std::string> args;
        for (int i = 1; i < argc; ++i) {
            args.emplace_back(argv[i]);
        }
        return parse(args);
    }

    bool Parser::parse(const std::vector<std::string>& args) {
        // help wins over every other error, so that a broken command line can still ask for it
        for (const std::string& a : args) {
            if (a == "--") {
                break;
            }
            if (a == "--help" || a == "-h") {
                return false;
            }
        }
        std::vector<Option*> positionals;
        for (auto& o : options_) {
            if (o.positional) {
                positionals.push_back(&o);
            }
        }
        std::size_t next_positional = 0;
        bool options_end            = false;
        for (std::size_t i = 0; i < args.size(); ++i) {
            const std::string& a = args[i];
            if (!options_end && a == "--") {
                options_end = true;
                continue;
            }
            // an option: --name, --name=value or --name value (a negative number is a positional argument)
            if (!options_end && a.size() > 1 && a.front() == '-' &&
                std::isdigit(static_cast<unsigned char>(a[1])) == 0) {
                const auto eq         = a.find('=');
                const std::string key = a.substr(0, eq);
                Option* o             = key.rfind("--", 0) == 0 ? find(key) : nullptr;
                if (o == nullptr || o->positional) {
                    throw UsageError(key + ": unknown option");
                }
                if (!o->takes_value) {
                    if (eq != std::string::npos) {
                        throw UsageError(key + ": takes no value, got '" + a.substr(eq + 1) + "'");
                    }
                    assign(*o, "");
                } else if (eq != std::string::npos) {
                    assign(*o, std::string_view(a).substr(eq + 1));
                } else if (i + 1 >= args.size()) {
                    throw UsageError(key + ": needs a value (" + o->expected + ")");
                } else if (args[i + 1].rfind("--", 0) == 0) {
                    std::string message = key + ": needs a value (" + o->expected + "), got option '";
                    message.append(args[i + 1]).append("' (write ").append(key).append("=").append(args[i + 1]);
                    throw UsageError(message.append(" for a value that starts with --)"));
                } else {
                    assign(*o, args[++i]);
                }
                continue;
            }
            if (next_positional >= positionals.size()) {
                throw UsageError("unexpected argument '" + a + "'");
            }
            assign(*positionals[next_positional++], a);
        }
        for (const auto& o : options_) {
            if (o.required && !o.seen) {
                throw UsageError(o.name + ": " + (o.positional ? "missing (" : "required (") + o.expected + ")");
            }
        }
        return true;
    }

    std::string Parser::usage_line() const {
        std::string line = "usage: " + tool_;
        for (const auto& o : options_) {
            const std::string item = item_of(o.positional, o.name, o.takes_value, o.metavar);
            line += " " + (o.required ? item : "[" + item + "]");
        }
        return line;
    }

    std::string Parser::help() const {
        std::ostringstream out;
        out << usage_line() << "\n\n" << summary_ << "\n\n";
        std::size_t width = std::string_view("--help").size();
        for (const auto& o : options_) {
            width = std::max(width, item_of(o.positional, o.name, o.takes_value, o.metavar).size());
        }
        for (const auto& o : options_) {
            const std::string item = item_of(o.positional, o.name, o.takes_value, o.metavar);
            out << "  " << item << std::string(width - item.size() + 2, ' ') << o.help;
            if (!o.default_text.empty()) {
                out << " (default " << o.default_text << ")";
            }
            out << "\n";
        }
        out << "  --help" << std::string(width - 6 + 2, ' ') << "print this help and exit\n";
        out << "\nexit status: 0 done, 1 the run failed (the message says why), 64 a bad command line\n";
        return out.str();
    }

    int run_main(Parser& parser, int argc, const char* const* argv, const std::function<int()>& body) {
        try {
            if (!parser.parse(argc, argv)) {
                std::cout << parser.help();
                return EXIT_OK;
            }
        } catch (const UsageError& e) {
            std::cerr << parser.tool() << ": " << e.what() << "\n" << parser.usage_line() << "\n";
            return EXIT_USAGE;
        }
        try {
            const int status = body();
            // results that never reached stdout (a full disk, a closed file) are not a success
            std::cout.flush();
            if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout) != 0) {
                std::cerr << parser.tool() << ": cannot write the results to stdout\n";
                return EXIT_FAILED;
            }
            return status;
        } catch (const UsageError& e) {
            std::cerr << parser.tool() << ": " << e.what() << "\n" << parser.usage_line() << "\n";
            return EXIT_USAGE;
        } catch (const std::exception& e) {
            std::cerr << parser.tool() << ": " << e.what() << "\n";
            return EXIT_FAILED;
        }
    }

}  // namespace kestrel::cli
