// SPDX-License-Identifier: MIT
#include "kestrel/framework/Harness.hpp"

#include <algorithm>
#include <sstream>

namespace kestrel::testing {

    namespace {

        /// One line of an edit script: kept (' '), only expected ('-') or only actual ('+').
        struct Edit {
            char op;
            const std::string* line;
        };

        /// The shortest edit script from expected to actual (longest common subsequence).
        std::vector<Edit> edit_script(const std::vector<std::string>& expected,
                                      const std::vector<std::string>& actual) {
            // lcs[i][j]: length of the longest common subsequence of expected[i..] and actual[j..]
            const std::size_t n = expected.size();
            const std::size_t m = actual.size();
            std::vector<std::vector<std::size_t>> lcs(n + 1, std::vector<std::size_t>(m + 1, 0));
            for (std::size_t i = n; i-- > 0;) {
                for (std::size_t j = m; j-- > 0;) {
                    lcs[i][j] =
                        expected[i] == actual[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
                }
            }
            // walk the table from the front; on a tie an actual-only line goes first
            std::vector<Edit> edits;
            std::size_t i = 0;
            std::size_t j = 0;
            while (i < n || j < m) {
                if (i < n && j < m && expected[i] == actual[j]) {
                    edits.push_back({' ', &expected[i++]});
                    ++j;
                } else if (j < m && (i == n || lcs[i][j + 1] >= lcs[i + 1][j])) {
                    edits.push_back({'+', &actual[j++]});
                } else {
                    edits.push_back({'-', &expected[i++]});
                }
            }
            return edits;
        }

        /// One line per edit: "  kept", "- only expected", "+ only actual".
        std::string lines_of(const std::vector<Edit>& edits) {
            std::ostringstream out;
            for (const Edit& e : edits) {
                out << e.op << ' ' << *e.line << '\n';
            }
            return out.str();
        }

        std::string quoted_or_end(const std::vector<std::string>& lines, std::size_t index) {
            return index < lines.size() ? '"' + lines[index] + '"' : std::string("nothing (the list ends)");
        }

    }  // namespace

    std::string diff(const std::vector<std::string>& expected, const std::vector<std::string>& actual) {
        return lines_of(edit_script(expected, actual));
    }

    ::testing::AssertionResult events_equal(const std::vector<std::string>& expected,
                                            const std::vector<std::string>& actual) {
        if (expected == actual) {
            return ::testing::AssertionSuccess();
        }
        // where the lists part, how many lines each side lacks, then the whole diff
        const auto first = static_cast<std::size_t>(
            std::mismatch(expected.begin(), expected.end(), actual.begin(), actual.end()).first - expected.begin());
        const std::vector<Edit> edits = edit_script(expected, actual);
        const auto missing = std::count_if(edits.begin(), edits.end(), [](const Edit& e) { return e.op == '-'; });
        const auto extra   = std::count_if(edits.begin(), edits.end(), [](const Edit& e) { return e.op == '+'; });
        return ::testing::AssertionFailure()
               << "event lists differ from line " << first + 1 << ": expected " << quoted_or_end(expected, first)
               << ", got " << quoted_or_end(actual, first) << "; " << missing << " missing, " << extra
               << " extra (- expected only, + actual only):\n"
               << lines_of(edits);
    }

    Harness::Harness(Clock::time_point start)
        : plant_(PowerPlant::stepped(start)), recorder_(&plant_.install<Recorder>()) {}

    std::vector<std::string> Harness::lines() const {
        std::vector<std::string> out;
        out.reserve(events().size());
        for (const auto& e : events()) {
            out.push_back(e.line());
        }
        return out;
    }

    ::testing::AssertionResult Harness::expect(const std::vector<std::string>& expected) const {
        return events_equal(expected, lines());
    }

    ::testing::AssertionResult Harness::expect_within(const std::vector<std::string>& expected,
                                                      Clock::duration timeout) {
        const Clock::time_point deadline = plant_.clock().now() + timeout;
        plant_.run_until_idle();
        // step from timer to timer so the check happens as soon as the events are there
        while (events().size() < expected.size() && plant_.running()) {
            const auto next = plant_.next_timer();
            if (!next || *next > deadline) {
                plant_.advance_to(deadline);
                break;
            }
            plant_.advance_to(*next);
        }
        if (events().size() < expected.size()) {
            return ::testing::AssertionFailure()
                   << "timed out after " << std::chrono::duration<double>(timeout).count() << " s of plant time with "
                   << events().size() << " of " << expected.size() << " expected events; "
                   << events_equal(expected, lines()).message();
        }
        return expect(expected);
    }

}  // namespace kestrel::testing
