// SPDX-License-Identifier: MIT
// getup_trial: runs the get-up scenario of skill_GetUp (GetUp through the Director on the simulated NUgus) for one
// lying case over a range of seeds with the scripts of a given folder, and prints each outcome and the count that
// stood. The tool behind the scripts' seeded searches: a search writes candidate scripts into a folder and asks.
//   getup_trial <scripts folder> <front|back|left|right> <first seed> <last seed> [--trace]
#include <cstdlib>
#include <iostream>
#include <string>

#include "GetUpScenario.hpp"

namespace {

    using kestrel::module::skill::test::Lying;

    int usage() {
        std::cerr << "usage: getup_trial <scripts folder> <front|back|left|right> <first seed> <last seed> [--trace]\n";
        return 2;
    }

}  // namespace

int main(int argc, char** argv) {
    namespace t = kestrel::module::skill::test;
    if (argc < 5 || argc > 6) {
        return usage();
    }
    const std::filesystem::path scripts = argv[1];
    const std::string which             = argv[2];
    Lying lying{};
    if (which == "front") {
        lying = Lying::FRONT;
    } else if (which == "back") {
        lying = Lying::BACK;
    } else if (which == "left") {
        lying = Lying::LEFT_SIDE;
    } else if (which == "right") {
        lying = Lying::RIGHT_SIDE;
    } else {
        std::cerr << "getup_trial: case '" << which << "': expected front, back, left or right\n";
        return usage();
    }
    const bool trace = argc == 6 && std::string(argv[5]) == "--trace";
    if (argc == 6 && !trace) {
        return usage();
    }
    if (!std::filesystem::is_directory(scripts)) {
        std::cerr << "getup_trial: " << scripts << ": not a folder\n";
        return 2;
    }

    // each seed, then the count
    const long first = std::strtol(argv[3], nullptr, 10);
    const long last  = std::strtol(argv[4], nullptr, 10);
    if (first < 0 || last < first) {
        std::cerr << "getup_trial: seeds " << argv[3] << ".." << argv[4] << ": expected 0 <= first <= last\n";
        return 2;
    }
    int stood = 0;
    for (long seed = first; seed <= last; ++seed) {
        const t::Outcome out = t::get_up(lying, static_cast<std::uint64_t>(seed), scripts);
        stood += out.stood ? 1 : 0;
        if (trace) {
            // describe() adds the trace of a robot that did not stand; show it for one that did too
            std::cout << t::describe(lying, static_cast<std::uint64_t>(seed), out) << "\n";
            for (std::size_t i = 0; out.stood && i < out.trace.size(); ++i) {
                std::cout << "    " << out.trace[i] << "\n";
            }
        } else {
            std::cout << t::name(lying) << " seed " << seed << ": " << (out.stood ? "stood" : "fell") << " z "
                      << out.z_after << " up " << out.zz_after << "\n";
        }
    }
    std::cout << "stood " << stood << " of " << (last - first + 1) << "\n";
    return 0;
}
