cmake_minimum_required(VERSION 3.16)
project(helmsman VERSION 0.1 LANGUAGES C CXX)

# Helmsman: a COLREG-obeying maritime traffic simulator (see README.md).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HELMSMAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HELMSMAN_BUILD_TESTS "Build the Catch2 tests" ON)
# On by default: the README's benchmark commands and tools/helmsman-bench-scale
# use these binaries, and the tests run helmsman_bench_pingpong and every
# program's --help.
option(HELMSMAN_BUILD_BENCH "Build the benchmarks of bench/ (helmsman_bench_*; never run by ctest)" ON)

# Flags per target, not global: every target of ours links both through
# helmsman_target_flags(), so a third-party target added to the tree never
# inherits them. Sanitizers need the same flags at compile and link time.
add_library(helmsman_warnings INTERFACE)
target_compile_options(helmsman_warnings INTERFACE -Wall -Wextra -Wpedantic)
add_library(helmsman_sanitize INTERFACE)
if(HELMSMAN_SANITIZE)
  target_compile_options(helmsman_sanitize INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
    # Line tables only (gcc: the last -g level wins over RelWithDebInfo's -g):
    # the sanitizers' reports keep file:line, and the build shrinks from ~4 GB
    # to a fraction of that (CGAL's templates made each binary 150-230 MB, and
    # a CI machine ran out of disk linking them).
    -g1)
  target_link_options(helmsman_sanitize INTERFACE -fsanitize=address,undefined)
endif()
# Call right after add_library / add_executable, before any other
# target_link_libraries: the flags then come first on the command line, so a
# target's own options (-fno-sanitize=vptr) come after and win.
function(helmsman_target_flags target)
  target_link_libraries(${target} PRIVATE helmsman_warnings helmsman_sanitize)
endfunction()

find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

set(HELMSMAN_BIN_DIR ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${HELMSMAN_BIN_DIR})

add_subdirectory(lcmtypes)
add_subdirectory(common)
add_subdirectory(sim_process)
add_subdirectory(logger)
add_subdirectory(autonomy_process)
add_subdirectory(tools)
if(HELMSMAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(HELMSMAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
