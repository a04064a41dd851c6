# SPDX-License-Identifier: MIT
# Project-wide build conventions: warnings, sanitizers and the helpers every subsystem uses to declare its
# libraries, tests, benchmarks and executables.
include_guard(GLOBAL)
include(GoogleTest)

option(KESTREL_WERROR "Treat warnings as errors" ON)
set(KESTREL_SANITIZE "" CACHE STRING "Sanitizers to build with: empty, 'address,undefined' or 'thread'")

# ../shared holds reference data for tests only; the product never needs it and tests skip without it
get_filename_component(KESTREL_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)

find_program(KESTREL_CCACHE ccache)
if(KESTREL_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${KESTREL_CCACHE})
    set(CMAKE_C_COMPILER_LAUNCHER ${KESTREL_CCACHE})
endif()

if(KESTREL_SANITIZE)
    add_compile_options(-fsanitize=${KESTREL_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=${KESTREL_SANITIZE})
endif()

# kestrel_defaults(<target>): the warning set every Kestrel target compiles with
function(kestrel_defaults target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor
                                             -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wimplicit-fallthrough)
    if(KESTREL_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
    target_compile_features(${target} PUBLIC cxx_std_20)
endfunction()

# kestrel_add_library(<name> [INTERFACE] SOURCES ... [PUBLIC ...] [PRIVATE ...])
# Creates kestrel_<name> with alias kestrel::<name>; public headers live in include/ next to the CMakeLists.txt.
function(kestrel_add_library name)
    cmake_parse_arguments(ARG "INTERFACE" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
    set(target kestrel_${name})
    if(ARG_INTERFACE)
        add_library(${target} INTERFACE)
        target_include_directories(${target} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
        target_link_libraries(${target} INTERFACE ${ARG_PUBLIC})
        target_compile_features(${target} INTERFACE cxx_std_20)
    else()
        add_library(${target} STATIC ${ARG_SOURCES})
        target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
        target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
        kestrel_defaults(${target})
    endif()
    add_library(kestrel::${name} ALIAS ${target})
endfunction()

# kestrel_add_test(<name> SOURCES ... [DEPS ...] [LABELS ...] [TIMEOUT s])
# One GoogleTest executable = one ctest entry. Label 'slow' keeps a test out of the default `./b test` set.
function(kestrel_add_test name)
    cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
    set(target test_${name})
    add_executable(${target} ${ARG_SOURCES})
    target_link_libraries(${target} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
    target_compile_definitions(${target} PRIVATE KESTREL_SHARED_DIR="${KESTREL_SHARED_DIR}"
                                                 KESTREL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    kestrel_defaults(${target})
    add_test(NAME ${name} COMMAND ${target} --gtest_color=no)
    if(NOT ARG_LABELS)
        set(ARG_LABELS unit)
    endif()
    if(NOT ARG_TIMEOUT)
        set(ARG_TIMEOUT 300)
    endif()
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
                                            WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endfunction()

# kestrel_add_bench(<area> SOURCES ... [DEPS ...]) -> build/<preset>/bench/bench_<area>, run by `./b bench <area>`
function(kestrel_add_bench area)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
    set(target bench_${area})
    add_executable(${target} ${ARG_SOURCES})
    target_link_libraries(${target} PRIVATE ${ARG_DEPS} benchmark::benchmark)
    target_compile_definitions(${target} PRIVATE KESTREL_SHARED_DIR="${KESTREL_SHARED_DIR}"
                                                 KESTREL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
    kestrel_defaults(${target})
    set_property(GLOBAL APPEND PROPERTY KESTREL_BENCHES ${target})
endfunction()

# kestrel_add_role(<role> SOURCES ... [DEPS ...]) -> build/<preset>/bin/<role>, run by `./b run <role>`
function(kestrel_add_role role)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
    set(target role_${role})
    add_executable(${target} ${ARG_SOURCES})
    target_link_libraries(${target} PRIVATE ${ARG_DEPS})
    target_compile_definitions(${target} PRIVATE KESTREL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    set_target_properties(${target} PROPERTIES OUTPUT_NAME ${role} RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
    kestrel_defaults(${target})
endfunction()

# kestrel_add_tool(<name> SOURCES ... [DEPS ...]) -> build/<preset>/bin/<name>
function(kestrel_add_tool name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPS})
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
    kestrel_defaults(${name})
endfunction()
