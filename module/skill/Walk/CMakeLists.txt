# SPDX-License-Identifier: MIT
kestrel_add_library(module_skill_Walk
    SOURCES src/Walk.cpp
    PUBLIC kestrel::director kestrel::framework kestrel::framework_config kestrel::message kestrel::walk
    PRIVATE kestrel::walk_ik kestrel::walk_config kestrel::kinematics kestrel::nugus kestrel::config)
target_include_directories(kestrel_module_skill_Walk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
