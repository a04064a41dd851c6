// SPDX-License-Identifier: MIT
// kestrel_find_robot <name>: prints the folder robot <name> is read from (kestrel::robot::find_robot), or the
// places looked in and exit status 1; a bad command line is status 64 (lib/cli/README.md).
#include <cstdio>
#include <string>

#include "kestrel/cli/Parser.hpp"
#include "kestrel/robot/RobotFolder.hpp"

int main(int argc, char** argv) {
    namespace cli = kestrel::cli;
    std::string name;
    cli::Parser p("kestrel_find_robot", "Prints the folder a robot is read from, or every place looked in.");
    p.text("ROBOT", name, "robot name", "the robot's folder name, e.g. nugus");
    return cli::run_main(p, argc, argv, [&] {
        std::printf("%s\n", kestrel::robot::find_robot(name).c_str());
        return cli::EXIT_OK;
    });
}
