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

# The heap allocator every Kestrel executable links. A message is allocated on the thread that emits it and freed
# on the thread that drops the last reference, usually another core; glibc's malloc is slow at that cross-thread
# pattern, gperftools' thread-caching malloc (tcmalloc) is not (docs/runtime.md, "Memory"). Sanitizer builds keep
# the sanitizer's own allocator.
set(KESTREL_ALLOCATOR "tcmalloc" CACHE STRING "Heap allocator of Kestrel's executables: tcmalloc or system")
set_property(CACHE KESTREL_ALLOCATOR PROPERTY STRINGS tcmalloc system)
if(NOT KESTREL_ALLOCATOR MATCHES "^(tcmalloc|system)$")
    message(FATAL_ERROR "KESTREL_ALLOCATOR is '${KESTREL_ALLOCATOR}'; expected 'tcmalloc' or 'system'")
endif()
set(KESTREL_HEAP ${KESTREL_ALLOCATOR})
if(KESTREL_SANITIZE)
    set(KESTREL_HEAP system)
endif()
add_library(kestrel_heap_system INTERFACE)
add_library(kestrel_heap_tcmalloc INTERFACE)
if(KESTREL_HEAP STREQUAL "tcmalloc")
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(TCMALLOC REQUIRED IMPORTED_TARGET libtcmalloc_minimal)
    # no executable calls tcmalloc by name, so --as-needed would drop it; it replaces malloc/new by being linked
    target_link_libraries(kestrel_heap_tcmalloc INTERFACE "-Wl,--push-state,--no-as-needed" PkgConfig::TCMALLOC
                                                          "-Wl,--pop-state")
endif()

# kestrel_link_heap(<executable> [system]): link the build's heap allocator (or the system one)
function(kestrel_link_heap target)
    set(heap ${KESTREL_HEAP})
    if(ARGC GREATER 1)  # (ARGV1 alone would read the caller's ARGV1 when not given)
        set(heap ${ARGV1})
    endif()
    target_link_libraries(${target} PRIVATE kestrel_heap_${heap})
    target_compile_definitions(${target} PRIVATE KESTREL_HEAP="${heap}")
endfunction()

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

# kestrel_add_test(<name> SOURCES ... [DEPS ...] [LABELS ...] [TIMEOUT s] [SYSTEM_HEAP])
# One GoogleTest executable = one ctest entry. Label 'slow' keeps a test out of the default `./b test` set.
# SYSTEM_HEAP: the test does not link the build's heap allocator (for a test that replaces malloc itself).
function(kestrel_add_test name)
    cmake_parse_arguments(ARG "SYSTEM_HEAP" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
    set(target test_${name})
    add_executable(${target} ${ARG_SOURCES})
    target_link_libraries(${target} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
    target_compile_definitions(${target} PRIVATE KESTREL_SHARED_DIR="${KESTREL_SHARED_DIR}"
                                                 KESTREL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    kestrel_defaults(${target})
    if(ARG_SYSTEM_HEAP)
        kestrel_link_heap(${target} system)
    else()
        kestrel_link_heap(${target})
    endif()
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

# kestrel_add_bench(<area> SOURCES ... [DEPS ...] [SYSTEM_HEAP_TWIN]) -> build/<preset>/bench/bench_<area>, run by
# `./b bench <area>`. SYSTEM_HEAP_TWIN also builds bench_<area>_system_heap, the same benchmarks on glibc's malloc,
# which `./b bench <area>` runs next to it (only when the build's heap is not already the system one).
function(kestrel_add_bench area)
    cmake_parse_arguments(ARG "SYSTEM_HEAP_TWIN" "" "SOURCES;DEPS" ${ARGN})
    set(heaps ${KESTREL_HEAP})
    if(ARG_SYSTEM_HEAP_TWIN AND NOT KESTREL_HEAP STREQUAL "system")
        list(APPEND heaps system)
    endif()
    foreach(heap ${heaps})
        set(target bench_${area})
        if(NOT heap STREQUAL KESTREL_HEAP)
            set(target bench_${area}_${heap}_heap)
        endif()
        add_executable(${target} ${ARG_SOURCES})
        target_link_libraries(${target} PRIVATE ${ARG_DEPS} benchmark::benchmark)
        target_compile_definitions(${target} PRIVATE KESTREL_SHARED_DIR="${KESTREL_SHARED_DIR}"
                                                     KESTREL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
        set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
        kestrel_defaults(${target})
        kestrel_link_heap(${target} ${heap})
        set_property(GLOBAL APPEND PROPERTY KESTREL_BENCHES ${target})
    endforeach()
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
    kestrel_link_heap(${target})
endfunction()

# kestrel_add_tool(<name> SOURCES ... [DEPS ...]) -> build/<preset>/bin/<name>
function(kestrel_add_tool name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPS})
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
    kestrel_defaults(${name})
    kestrel_link_heap(${name})
endfunction()
