#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Kestrel's one entry tool. `./b help` lists the commands.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$ROOT"

# every Debian package the project needs to build, test, benchmark and run
PACKAGES=(
    cmake ninja-build g++ pkg-config ccache git          # toolchain
    clang-format clang-tidy                              # formatting and linting
    libeigen3-dev                                        # linear algebra
    libyaml-cpp-dev                                      # configuration files
    libtinyxml2-dev                                      # URDF parsing
    libgtest-dev libgmock-dev                            # tests
    libbenchmark-dev                                     # benchmarks
    libgoogle-perftools-dev                              # tcmalloc, the heap allocator executables link
    libmujoco-dev libqhull-dev libosmesa6-dev            # simulation (mujoco's CMake target names qhull's headers), headless rendering
    liborocos-kdl-dev liburdfdom-dev                     # independent kinematics peers for tests and benchmarks
    libpng-dev                                           # image files
    ffmpeg                                               # simulator videos
)

PRESET="${KESTREL_PRESET:-release}"
JOBS="${KESTREL_JOBS:-$(nproc)}"

PRESETS="release|debug|asan|tsan"

die() {
    echo "b: $*" >&2
    exit 2
}

# a bad command line: the message, the usage line, status 64 (EX_USAGE, as every Kestrel tool); nothing has run
usage_error() {
    echo "b: $*" >&2
    echo "usage: ./b <command> [args] (./b help lists them)" >&2
    exit 64
}

# check_preset <option> <value>: the value names a CMake preset
check_preset() {
    case "$2" in
        release | debug | asan | tsan) ;;
        "") usage_error "$1 needs a value ($PRESETS)" ;;
        *) usage_error "$1: expected one of $PRESETS, got '$2'" ;;
    esac
}

# need_value <option> <number of arguments left, the option included> [value]: an option's value is there and is
# not another option
need_value() {
    if [ "$2" -lt 2 ] || [[ "${3:-}" == -* ]]; then
        usage_error "$1 needs a value${4:+ ($4)}"
    fi
}

usage() {
    cat <<'EOF'
usage: ./b <command> [args]

  setup                     install every Debian package Kestrel needs (idempotent)
  build [target] [--preset P]
                            configure and build (presets: release (default), debug, asan, tsan)
  test [--preset P|--asan|--tsan] [--all|--slow] [-- ctest args]
                            set up, build and run the tests; the default set leaves out tests labelled 'slow'
  run <role> [-- args]      build and run a role (an executable in roles/), e.g. ./b run demo
  bench [area] [-- args]    build and run benchmarks (bench_<area>), all areas without a name
  format [--check]          clang-format every C++ file (or only check)
  lint [--preset P|--build-dir D] [-- files]
                            clang-tidy over the project's sources (or the files named) with D's (build/P's)
                            compile_commands.json; fails on any finding
  module new <layer>/<Name> generate a module folder with a failing test that asks to be written
EOF
}

missing_packages() {
    local missing=()
    for p in "${PACKAGES[@]}"; do
        if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
            missing+=("$p")
        fi
    done
    echo "${missing[@]:-}"
}

cmd_setup() {
    [ $# -eq 0 ] || usage_error "setup: takes no arguments, got '$1'"
    local missing
    missing="$(missing_packages)"
    if [ -z "$missing" ]; then
        echo "b setup: all ${#PACKAGES[@]} packages are installed"
        return 0
    fi
    echo "b setup: installing: $missing"
    if [ "$(id -u)" -eq 0 ]; then
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -q
        # shellcheck disable=SC2086
        apt-get install -y -q --no-install-recommends $missing
    else
        echo "b setup: not root; run this, then ./b setup again:" >&2
        echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends $missing" >&2
        exit 1
    fi
}

parse_preset() {
    # sets PRESET from --preset P / --asan / --tsan / --debug; leaves the rest in REST
    REST=()
    while [ $# -gt 0 ]; do
        case "$1" in
            --preset)
                need_value --preset $# "${2:-}" "$PRESETS"
                check_preset --preset "$2"
                PRESET="$2"
                shift 2
                ;;
            --preset=*) check_preset --preset "${1#*=}"; PRESET="${1#*=}"; shift ;;
            --asan) PRESET=asan; shift ;;
            --tsan) PRESET=tsan; shift ;;
            --debug) PRESET=debug; shift ;;
            --) REST+=("$@"); break ;;
            *) REST+=("$1"); shift ;;
        esac
    done
}

# no_options <command> <args...>: none of the arguments may be an option (they are targets or areas)
no_options() {
    local command="$1"
    shift
    for a in "$@"; do
        [[ "$a" == -* ]] && usage_error "$command: unknown option '$a'"
    done
    return 0
}

configure() {
    local dir="build/$PRESET"
    if [ ! -f "$dir/build.ninja" ]; then
        cmake --preset "$PRESET" >/dev/null || cmake --preset "$PRESET"
    fi
}

build() {
    configure
    if [ $# -gt 0 ]; then
        cmake --build "build/$PRESET" -j "$JOBS" --target "$@"
    else
        cmake --build "build/$PRESET" -j "$JOBS"
    fi
}

cmd_build() {
    parse_preset "$@"
    no_options build "${REST[@]+"${REST[@]}"}"
    cmd_setup
    build "${REST[@]+"${REST[@]}"}"
}

cmd_test() {
    parse_preset "$@"
    local select=(-LE slow) extra=()
    local i=0 args=("${REST[@]+"${REST[@]}"}")
    while [ $i -lt ${#args[@]} ]; do
        case "${args[$i]}" in
            --all) select=() ;;
            --slow) select=(-L slow) ;;
            --) extra=("${args[@]:$((i + 1))}"); break ;;
            *) usage_error "test: unknown option '${args[$i]}' (ctest's arguments go after --)" ;;
        esac
        i=$((i + 1))
    done
    cmd_setup
    build
    local log="build/$PRESET/ctest.log"
    set +e
    (cd "build/$PRESET" && ctest --output-on-failure --timeout 900 -j "$JOBS" "${select[@]+"${select[@]}"}" \
        "${extra[@]+"${extra[@]}"}") 2>&1 | tee "$log"
    local rc=${PIPESTATUS[0]}
    set -e
    echo
    echo "b test: summary ($PRESET)"
    grep -E "tests passed|tests failed|Total Test time|\*\*\*|Failed|Skipped" "$log" | tail -40 || true
    exit "$rc"
}

cmd_run() {
    local roles
    roles="$(cd roles && ls -d -- */ 2>/dev/null | tr -d / | tr '\n' ' ')"
    [ $# -ge 1 ] || usage_error "run: which role? (${roles% })"
    local role="$1"
    shift
    [[ "$role" == -* ]] && usage_error "run: unknown option '$role'"
    [[ "$role" =~ ^[A-Za-z0-9_]+$ ]] && [ -f "roles/$role/CMakeLists.txt" ] ||
        usage_error "run: unknown role '$role' (${roles% })"
    [ "${1:-}" = "--" ] && shift
    cmd_setup
    build "role_$role"
    exec "build/$PRESET/bin/$role" "$@"
}

cmd_bench() {
    local area="" args=()
    if [ $# -gt 0 ] && [ "$1" != "--" ]; then
        area="$1"
        shift
        [[ "$area" == -* ]] && usage_error "bench: unknown option '$area'"
        [[ "$area" =~ ^[a-z0-9_]+$ ]] || usage_error "bench: expected an area name like 'sim', got '$area'"
    fi
    if [ $# -gt 0 ] && [ "$1" != "--" ]; then
        usage_error "bench: unexpected argument '$1' (the benchmarks' arguments go after --)"
    fi
    [ "${1:-}" = "--" ] && shift
    args=("$@")
    cmd_setup
    configure
    local targets
    if [ -n "$area" ]; then
        targets="bench_$area"
        # an area's twin on the system heap (kestrel_add_bench SYSTEM_HEAP_TWIN) runs right after it
        if cmake --build "build/$PRESET" --target help | grep -q "^bench_${area}_system_heap:"; then
            targets="$targets bench_${area}_system_heap"
        fi
    else
        targets="$(cmake --build "build/$PRESET" --target help | sed -n 's/^\(bench_[A-Za-z0-9_]*\):.*/\1/p' | sort -u)"
        [ -n "$targets" ] || die "bench: no benchmarks are defined"
    fi
    # shellcheck disable=SC2086
    build $targets
    echo "CPU: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
    for t in $targets; do
        echo "=== $t"
        "build/$PRESET/bench/$t" "${args[@]+"${args[@]}"}"
    done
}

cpp_files() {
    git ls-files --cached --others --exclude-standard -- '*.cpp' '*.hpp' '*.h' '*.cc' | while read -r f; do
        [ -f "$f" ] && echo "$f"
    done
}

cmd_format() {
    [ $# -eq 0 ] || { [ $# -eq 1 ] && [ "$1" = "--check" ]; } ||
        usage_error "format: expected nothing or --check, got '$*'"
    command -v clang-format >/dev/null || die "format: clang-format is missing; run ./b setup"
    if [ "${1:-}" = "--check" ]; then
        local bad=0
        while read -r f; do
            if ! clang-format --dry-run -Werror "$f" >/dev/null 2>&1; then
                echo "needs formatting: $f"
                bad=1
            fi
        done < <(cpp_files)
        [ $bad -eq 0 ] && echo "b format: all files are formatted"
        return $bad
    fi
    cpp_files | xargs -r clang-format -i
}

cmd_lint() {
    local dir="" files=()
    while [ $# -gt 0 ]; do
        case "$1" in
            --build-dir) need_value --build-dir $# "${2:-}" "a build folder"; dir="$2"; shift 2 ;;
            --build-dir=*) dir="${1#*=}"; [ -n "$dir" ] || usage_error "--build-dir needs a value (a build folder)"; shift ;;
            --preset)
                need_value --preset $# "${2:-}" "$PRESETS"
                check_preset --preset "$2"
                PRESET="$2"
                shift 2
                ;;
            --preset=*) check_preset --preset "${1#*=}"; PRESET="${1#*=}"; shift ;;
            --) shift; files=("$@"); break ;;
            *) usage_error "lint: unknown option '$1'" ;;
        esac
    done
    command -v clang-tidy >/dev/null || die "lint: clang-tidy is missing; run ./b setup"
    # a preset's build folder is configured on demand; any other folder must already be configured
    if [ -z "$dir" ]; then
        dir="build/$PRESET"
        configure
    fi
    [ -f "$dir/compile_commands.json" ] || die "lint: $dir/compile_commands.json is missing; configure $dir first"
    if [ ${#files[@]} -eq 0 ]; then
        # tracked sources still in the working tree (a deletion not yet committed is not linted)
        mapfile -t files < <(git ls-files -- '*.cpp' | grep -v '/tests/\|/bench/' | while read -r f; do
            if [ -f "$f" ]; then echo "$f"; fi
        done)
    fi
    # .clang-tidy makes every finding an error, so clang-tidy (and xargs) fail on any; the count is the summary
    local log="$dir/lint.log" start=$SECONDS rc
    set +e
    printf '%s\n' "${files[@]}" |
        xargs -r -P "$JOBS" -n 4 clang-tidy -p "$dir" --quiet --extra-arg=-Wno-unknown-warning-option 2>&1 |
        grep -v '^[0-9]* warnings\? \(and [0-9]* errors\? \)\?generated\.$' | tee "$log"
    rc=${PIPESTATUS[1]}
    set -e
    local findings
    findings="$(grep -c ': \(warning\|error\): ' "$log" || true)"
    echo "b lint: ${#files[@]} files, $findings findings, $((SECONDS - start)) s, $JOBS at a time ($dir)"
    [ "$rc" -eq 0 ] && [ "$findings" -eq 0 ]
}

cmd_module() {
    [ "${1:-}" = "new" ] || usage_error "module: expected 'new <layer>/<Name>', got '${1:-}'"
    [ $# -le 2 ] || usage_error "module new: unexpected argument '$3'"
    local spec="${2:-}"
    [[ "$spec" =~ ^([a-z]+)/([A-Z][A-Za-z0-9]*)$ ]] ||
        usage_error "module new: expected <layer>/<Name> like skill/Walk, got '$spec'"
    local layer="${BASH_REMATCH[1]}" name="${BASH_REMATCH[2]}"
    local dir="module/$layer/$name"
    [ -e "$dir" ] && die "module new: $dir already exists"
    mkdir -p "$dir/src" "$dir/tests" "$dir/config"
    cat >"$dir/CMakeLists.txt" <<EOF
# SPDX-License-Identifier: MIT
kestrel_add_library(module_${layer}_${name} SOURCES src/${name}.cpp PUBLIC kestrel::framework kestrel::message)
target_include_directories(kestrel_module_${layer}_${name} PUBLIC \${CMAKE_CURRENT_SOURCE_DIR}/src)
kestrel_add_test(${layer}_${name} SOURCES tests/${name}_test.cpp DEPS kestrel::module_${layer}_${name})
EOF
    cat >"$dir/src/$name.hpp" <<EOF
// SPDX-License-Identifier: MIT
#pragma once

#include "kestrel/framework/Reactor.hpp"

namespace kestrel::module::${layer} {

    /// ${name}: TODO say what it does.
    ///
    /// Consumes: (messages and their triggers)
    /// Emits:    (messages)
    /// Config:   config/${name}.yaml
    class ${name} : public Reactor {
    public:
        explicit ${name}(Environment environment);
    };

}  // namespace kestrel::module::${layer}
EOF
    cat >"$dir/src/$name.cpp" <<EOF
// SPDX-License-Identifier: MIT
#include "${name}.hpp"

namespace kestrel::module::${layer} {

    ${name}::${name}(Environment environment) : Reactor(std::move(environment)) {}

}  // namespace kestrel::module::${layer}
EOF
    cat >"$dir/tests/${name}_test.cpp" <<EOF
// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "${name}.hpp"

TEST(${name}, NeedsTests) {
    FAIL() << "module/${layer}/${name} has no tests yet: write tests that prove what it does";
}
EOF
    cat >"$dir/config/$name.yaml" <<EOF
# ${name} configuration: every key with its default, unit and meaning
log_level: info
EOF
    cat >"$dir/README.md" <<EOF
# ${layer}/${name}

## What it does

## Consumes

## Emits

## Configuration
\`config/${name}.yaml\`

## How to see it work
EOF
    echo "b module new: created $dir"
}

[ $# -ge 1 ] || {
    usage >&2
    exit 64
}
command="$1"
shift
case "$command" in
    setup) cmd_setup "$@" ;;
    build) cmd_build "$@" ;;
    test) cmd_test "$@" ;;
    run)
        # only options before the role name choose the preset; everything after it belongs to the role
        while [ $# -gt 0 ] && [[ "$1" == -* ]]; do
            case "$1" in
                --preset)
                    need_value --preset $# "${2:-}" "$PRESETS"
                    check_preset --preset "$2"
                    PRESET="$2"
                    shift 2
                    ;;
                --preset=*) check_preset --preset "${1#*=}"; PRESET="${1#*=}"; shift ;;
                --asan) PRESET=asan; shift ;;
                --tsan) PRESET=tsan; shift ;;
                --debug) PRESET=debug; shift ;;
                *) usage_error "run: unknown option '$1' (the role's own options go after its name)" ;;
            esac
        done
        cmd_run "$@"
        ;;
    bench) parse_preset "$@"; cmd_bench "${REST[@]+"${REST[@]}"}" ;;
    format) cmd_format "$@" ;;
    lint) cmd_lint "$@" ;;
    module) cmd_module "$@" ;;
    help | -h | --help)
        [ $# -eq 0 ] || usage_error "help: takes no arguments, got '$1'"
        usage
        ;;
    *) usage_error "unknown command '$command'" ;;
esac
