// SPDX-License-Identifier: MIT
// kestrel_find_robot <name>: prints the folder robot <name> is read from (kestrel::robot::find_robot), or the
// places looked in and exit status 1.
#include <cstdio>
#include <exception>

#include "kestrel/robot/RobotFolder.hpp"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s <robot name>\n", argv[0]);
        return 2;
    }
    try {
        std::printf("%s\n", kestrel::robot::find_robot(argv[1]).c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
}
