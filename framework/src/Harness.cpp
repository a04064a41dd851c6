// SPDX-License-Identifier: MIT
#include "kestrel/framework/Harness.hpp"

#include <algorithm>
#include <sstream>

namespace kestrel::testing {

    std::string diff(const std::vector<std::string>& expected, const std::vector<std::string>& actual) {
        // longest common subsequence table, then walk it to print the edit script
        const std::size_t n = expected.size();
        const std::size_t m = actual.size();
        std::vector<std::vector<std::size_t>> lcs(n + 1, std::vector<std::size_t>(m + 1, 0));
        for (std::size_t i = n; i-- > 0;) {
            for (std::size_t j = m; j-- > 0;) {
                lcs[i][j] = expected[i] == actual[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
            }
        }
        std::ostringstream out;
        std::size_t i = 0;
        std::size_t j = 0;
        while (i < n || j < m) {
            if (i < n && j < m && expected[i] == actual[j]) {
                out << "  " << expected[i++] << '\n';
                ++j;
            } else if (j < m && (i == n || lcs[i][j + 1] >= lcs[i + 1][j])) {
                out << "+ " << actual[j++] << '\n';
            } else {
                out << "- " << expected[i++] << '\n';
            }
        }
        return out.str();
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
        const auto actual = lines();
        if (actual == expected) {
            return ::testing::AssertionSuccess();
        }
        return ::testing::AssertionFailure() << "recorded events differ from the expected ones "
                                             << "(- expected only, + recorded only):\n"
                                             << diff(expected, actual);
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
            const auto actual = lines();
            return ::testing::AssertionFailure()
                   << "timed out after " << std::chrono::duration<double>(timeout).count() << " s of plant time with "
                   << actual.size() << " of " << expected.size() << " expected events "
                   << "(- expected only, + recorded only):\n"
                   << diff(expected, actual);
        }
        return expect(expected);
    }

}  // namespace kestrel::testing
