# SPDX-License-Identifier: MIT
# `./b run sim`: the simulated world with its robots, each in its own stepped plant with the Simulator platform,
# run in lock-step with physics; writes pictures and videos.
kestrel_add_role(sim SOURCES src/main.cpp
    DEPS kestrel::module_platform_Simulator kestrel::sim_config kestrel::sim_render kestrel::config kestrel::nugus_sim)
