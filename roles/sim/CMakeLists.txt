# SPDX-License-Identifier: MIT
# `./b run sim`: the simulated world with its robots, each in its own stepped plant with the Simulator platform,
# run in lock-step with physics; writes pictures and videos.
kestrel_add_role(sim SOURCES src/main.cpp
    DEPS kestrel::module_platform_Simulator kestrel::sim_config kestrel::sim_render kestrel::config kestrel::nugus_sim
         kestrel::cli kestrel::process)

# the role run as a program: hostile command lines, --render's report, the video's failures
kestrel_add_test(role_sim SOURCES tests/main_test.cpp DEPS kestrel::process kestrel::framework_testing)
target_compile_definitions(test_role_sim PRIVATE KESTREL_ROLE_SIM="$<TARGET_FILE:role_sim>")
add_dependencies(test_role_sim role_sim)
set_tests_properties(role_sim PROPERTIES ENVIRONMENT "${KESTREL_SIM_LSAN}")
