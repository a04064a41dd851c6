# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(Kestrel VERSION 0.1.0 DESCRIPTION "Kid-size humanoid soccer robot software" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(Kestrel)

# dependencies shared by most of the tree; subsystems find their own special ones
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
# MuJoCo 2.2.2 (Debian libmujoco-dev; its target lists libqhull-dev's headers, which ./b setup installs)
find_package(mujoco 2.2 REQUIRED)

enable_testing()

# every subsystem folder that has a CMakeLists.txt joins the build; targets resolve at generate time so the
# order below is only for readability
set(KESTREL_SUBDIRS framework message director)
foreach(parent lib module/input module/platform module/actuation module/skill module/planning module/strategy
        module/purpose module/vision module/localisation module/network module/support module/output robot roles
        tools tests)
    # CONFIGURE_DEPENDS: a folder that gains a CMakeLists.txt joins the next build without a manual re-configure
    file(GLOB children CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${parent}/*/CMakeLists.txt)
    list(SORT children)
    foreach(child ${children})
        get_filename_component(child_dir ${child} DIRECTORY)
        file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR} ${child_dir})
        list(APPEND KESTREL_SUBDIRS ${rel})
    endforeach()
    if(EXISTS ${CMAKE_SOURCE_DIR}/${parent}/CMakeLists.txt)
        list(APPEND KESTREL_SUBDIRS ${parent})
    endif()
endforeach()
foreach(dir ${KESTREL_SUBDIRS})
    if(EXISTS ${CMAKE_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
