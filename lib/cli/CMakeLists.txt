# SPDX-License-Identifier: MIT
# The strict command-line parser every Kestrel tool and role uses: declared options with type, unit and bounds,
# usage text and exit codes (README.md).
kestrel_add_library(cli SOURCES src/Parser.cpp)

kestrel_add_test(cli_Parser SOURCES tests/Parser_test.cpp DEPS kestrel::cli)
# ./b's own argument checks, run against stand-ins for cmake and apt so that nothing is built or installed
kestrel_add_test(cli_b SOURCES tests/b_test.cpp DEPS kestrel::process)
