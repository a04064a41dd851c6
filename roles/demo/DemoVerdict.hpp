// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The demo's headline and exit status, from what DemoJudge measured and what the play reported.

#include <cstdio>
#include <string>

#include "DemoJudge.hpp"
#include "kestrel/cli/Parser.hpp"

namespace kestrel::demo {

    /// m, the least ball travel that counts as a kick (the judge's strike is the ball passing 0.3 m/s)
    constexpr double MIN_KICK_TRAVEL = 0.1;

    /// How the play ended, as it reported it (the judge's Outcome says what really happened).
    struct PlayReport {
        bool over   = false;  ///< the play reported Done or Failed
        bool failed = false;  ///< it reported Failed
        std::string failure;  ///< its reason
    };

    /// The headline and the exit status of a run, from what the judge measured and what the play reported.
    struct Verdict {
        std::string headline;
        int status = cli::EXIT_FAILED;
    };

    /// What the run shows: "kicked" and EXIT_OK only when the ball was struck, travelled MIN_KICK_TRAVEL and the
    /// robot never fell; otherwise a headline starting "failed:" that says what went wrong, and EXIT_FAILED.
    inline Verdict judge(const Outcome& o, const PlayReport& play, double time_limit) {
        const bool moved = o.struck && o.ball_travel >= MIN_KICK_TRAVEL;
        char buffer[256];
        if (moved && o.falls == 0) {
            return {"stood, walked to the ball, faced the goal and kicked", cli::EXIT_OK};
        }
        if (moved) {
            std::snprintf(buffer,
                          sizeof(buffer),
                          "failed: kicked, but the robot fell %d time%s",
                          o.falls,
                          o.falls == 1 ? "" : "s");
        } else if (play.failed) {
            std::snprintf(buffer,
                          sizeof(buffer),
                          "failed: the play could not kick (%s); the ball moved %.2f m",
                          play.failure.c_str(),
                          o.ball_travel);
        } else if (play.over) {
            std::snprintf(buffer,
                          sizeof(buffer),
                          "failed: the play reported its kick done but the ball moved %.2f m",
                          o.ball_travel);
        } else {
            std::snprintf(buffer, sizeof(buffer), "failed: did not get to kick within %g s", time_limit);
        }
        return {buffer, cli::EXIT_FAILED};
    }

}  // namespace kestrel::demo
