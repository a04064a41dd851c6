// SPDX-License-Identifier: MIT
// getup_trial: runs the get-up scenario of skill_GetUp (GetUp through the Director on the simulated NUgus) for one
// lying case over a range of seeds with the scripts of a given folder, and prints each outcome and the count that
// stood. The tool behind the scripts' seeded searches: a search writes candidate scripts into a folder and asks.
//   getup_trial <scripts folder> <front|back|left|right> <first seed> <last seed> [--trace]
// Exit status: 0 the trials ran (whatever they measured), 1 a script could not be used, 64 a bad command line.
#include <cstdint>
#include <iostream>
#include <string>

#include "GetUpScenario.hpp"
#include "kestrel/cli/Parser.hpp"

namespace {

    namespace t   = kestrel::module::skill::test;
    namespace cli = kestrel::cli;

    /// the most seeds one call runs (each is a few seconds of simulation)
    constexpr std::int64_t MAX_SEEDS = 10000;
    constexpr std::int64_t MAX_SEED  = 1000000000;

    struct Options {
        std::filesystem::path scripts;
        t::Lying lying     = t::Lying::FRONT;
        std::int64_t first = 0;
        std::int64_t last  = 0;
        bool trace         = false;
    };

    int run(const Options& o) {
        if (o.last < o.first || o.last - o.first + 1 > MAX_SEEDS) {
            throw cli::UsageError("seeds " + std::to_string(o.first) + ".." + std::to_string(o.last) +
                                  ": expected first <= last and at most " + std::to_string(MAX_SEEDS) + " seeds");
        }
        // every script this case plays must load before any trial runs (the error names the file and key)
        for (const std::string& s : t::scripts_for(o.lying)) {
            const std::filesystem::path file = o.scripts / (s + ".yaml");
            if (!std::filesystem::is_regular_file(file)) {
                throw std::runtime_error(file.string() + ": missing (the " + std::string(t::name(o.lying)) +
                                         " case plays it)");
            }
            t::script_length(s, o.scripts);
        }
        // each seed, then the count
        int stood = 0;
        for (std::int64_t seed = o.first; seed <= o.last; ++seed) {
            const t::Outcome out = t::get_up(o.lying, static_cast<std::uint64_t>(seed), o.scripts);
            stood += out.stood ? 1 : 0;
            if (o.trace) {
                // describe() adds the trace of a robot that did not stand; show it for one that did too
                std::cout << t::describe(o.lying, static_cast<std::uint64_t>(seed), out) << "\n";
                for (std::size_t i = 0; out.stood && i < out.trace.size(); ++i) {
                    std::cout << "    " << out.trace[i] << "\n";
                }
            } else {
                std::cout << t::name(o.lying) << " seed " << seed << ": " << (out.stood ? "stood" : "fell") << " z "
                          << out.z_after << " up " << out.zz_after << "\n";
            }
        }
        std::cout << "stood " << stood << " of " << (o.last - o.first + 1) << "\n";
        return cli::EXIT_OK;
    }

}  // namespace

int main(int argc, char** argv) {
    Options o;
    cli::Parser p("getup_trial",
                  "Runs the get-up scenario for one lying case over a range of seeds with the scripts of a folder.");
    p.path("SCRIPTS", o.scripts, cli::PathKind::INPUT_FOLDER, "folder of the keyframe scripts to try");
    p.choice("CASE",
             o.lying,
             {{"front", t::Lying::FRONT},
              {"back", t::Lying::BACK},
              {"left", t::Lying::LEFT_SIDE},
              {"right", t::Lying::RIGHT_SIDE}},
             "how the robot lies");
    p.integer<std::int64_t>("FIRST", o.first, 0, MAX_SEED, "first seed");
    p.integer<std::int64_t>("LAST", o.last, 0, MAX_SEED, "last seed (at most 10000 seeds)");
    p.flag("--trace", o.trace, "print every trial's trace");
    return cli::run_main(p, argc, argv, [&] { return run(o); });
}
