# SPDX-License-Identifier: MIT
kestrel_add_library(module_actuation_Servos
    SOURCES src/Servos.cpp
    PUBLIC kestrel::director kestrel::framework kestrel::message kestrel::visualmesh_lens)
target_include_directories(kestrel_module_actuation_Servos PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
