# SPDX-License-Identifier: MIT
# The robot demo: a simulated NUgus stands, walks to a ball 3 m away, turns to face the goal, kicks, and prints what
# happened, with the play (strategy/WalkToBallAndKick) driving the skills through the Director. `./b run demo`
# (`./b run demo -- --video out.mp4` records the overview camera through ffmpeg).
kestrel_add_role(demo SOURCES main.cpp
    DEPS kestrel::framework kestrel::framework_config kestrel::director kestrel::module_platform_Simulator
         kestrel::module_input_SensorFilter kestrel::module_actuation_Servos kestrel::module_actuation_HeadIK kestrel::module_skill_Walk
         kestrel::module_skill_Kick kestrel::module_skill_Look kestrel::module_strategy_WalkToBallAndKick
         kestrel::walk_ik kestrel::walk_config kestrel::kinematics kestrel::nugus kestrel::nugus_sim kestrel::sim_render
         kestrel::config kestrel::math)
