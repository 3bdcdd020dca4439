# Catch2 tests, one executable per source folder (tests/<area>/**/*.cpp),
# each test case registered with ctest. Integration tests start the real
# processes from ${HELMSMAN_BIN_DIR} on a loopback LCM URL of their own.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(helmsman_catch_main OBJECT catch_main.cpp)
helmsman_target_flags(helmsman_catch_main)
target_link_libraries(helmsman_catch_main PUBLIC Catch2::Catch2)

set(area_libs_common helmsman_common)
set(area_libs_sim helmsman_sim)
set(area_libs_autonomy helmsman_autonomy)
set(area_libs_tools helmsman_tools helmsman_planner_params)
set(area_libs_navmesh helmsman_navmesh_gen helmsman_planner_params)
set(area_libs_integration helmsman_tools)
# in-process closed loops (simulator + autonomy cores) for per-cycle budgets
set(area_libs_budget helmsman_sim helmsman_autonomy helmsman_navmesh_gen)
# Property tests of every process's input handlers and the log readers.
set(area_libs_fuzz helmsman_sim helmsman_autonomy helmsman_logger helmsman_tools)

set(area_libs_view helmsman_view_lib)

# Wall-time limits of the tests (ctest's TIMEOUT and the integration runs'
# RunOptions::timeout) are hang guards, not timed assertions. Under the
# sanitizers every process runs several times slower (evaluation 5.1.1, 3168 s
# of sim time: 51-63 s in Release, 437 s under ASan + UBSan beside other load),
# so the limits are this many times longer there.
if(HELMSMAN_SANITIZE)
  set(helmsman_wall_scale 3)
else()
  set(helmsman_wall_scale 1)
endif()
math(EXPR helmsman_test_timeout_s "600 * ${helmsman_wall_scale}")

foreach(area common sim autonomy tools navmesh integration budget fuzz view)
  # *_test.cpp plus support files (fixtures, the process harness) of the folder
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(NOT srcs)
    message(FATAL_ERROR "tests/${area}/: no test sources")
  endif()
  if(area STREQUAL "integration" AND NOT HELMSMAN_BUILD_BENCH)
    # It runs helmsman_bench_pingpong, which HELMSMAN_BUILD_BENCH=OFF does not build.
    list(FILTER srcs EXCLUDE REGEX ".*/pingpong_test\\.cpp$")
    message(STATUS "helmsman: HELMSMAN_BUILD_BENCH=OFF: tests/integration/pingpong_test.cpp left out")
  endif()
  add_executable(test_${area} ${srcs} $<TARGET_OBJECTS:helmsman_catch_main>)
  helmsman_target_flags(test_${area})
  target_link_libraries(test_${area} PRIVATE ${area_libs_${area}} Catch2::Catch2)
  target_include_directories(test_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${area} PRIVATE
    HELMSMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HELMSMAN_BIN_DIR="${HELMSMAN_BIN_DIR}"
    HELMSMAN_WALL_SCALE=${helmsman_wall_scale})
  catch_discover_tests(test_${area} TEST_PREFIX "${area}: " PROPERTIES TIMEOUT ${helmsman_test_timeout_s})
endforeach()

# Script tests (bash), run on the built binaries of this build tree.
cmake_policy(SET CMP0110 NEW)  # test names with spaces, like the Catch2 ones
# A run whose autonomy processes are on another "host": two network
# namespaces joined by a veth pair, LCM multicast with ttl=1 between them.
# Needs root; exit 77 marks it skipped, with the reason in its output.
add_test(NAME "multihost: autonomy processes in another network namespace"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/multihost/two_namespace_run.sh ${HELMSMAN_BIN_DIR})
set_tests_properties("multihost: autonomy processes in another network namespace"
  PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# Every program of this build and every script of tools/ prints its usage
# with --help (exit 0, a usage line, no shell code).
add_test(NAME "help: every program and script prints its usage"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/help/help_test.sh ${HELMSMAN_BIN_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties("help: every program and script prints its usage" PROPERTIES TIMEOUT 600)

# The parameter table of scenarios/FORMAT.md is the one the registry
# generates (update: helmsman_scenario params --update-doc scenarios/FORMAT.md).
add_test(NAME "docs: scenarios/FORMAT.md parameter table matches the registry (format_md_params)"
  COMMAND ${HELMSMAN_BIN_DIR}/helmsman_scenario params --check-doc ${PROJECT_SOURCE_DIR}/scenarios/FORMAT.md)

# lcm-spy (tools/helmsman-spy's class path) under Xvfb: the message view of a
# world_state_t and a field's chart open without exceptions. Skipped (77)
# only when java or javac is missing.
add_test(NAME "spy: message view and chart of a world_state_t"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/spy/spy_view_test.sh ${HELMSMAN_BIN_DIR})
set_tests_properties("spy: message view and chart of a world_state_t"
  PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# The COLREG encounter sweep's CI sample (tools/helmsman-sweep --sample 30):
# about 30 cases over the three scales, every role, one to three targets and
# both visibilities, run with the real processes two at a time (lock-step,
# deterministic; ~8 min in Release on two cores). Fails on any collision and
# on any failing case that tests/sweep/known_failures.txt does not list with
# its reason, so it catches regressions while the planner is being improved.
# Under the sanitizers the processes run several times slower: a sample of 8
# thesis-scale cases only (the deep-sea ones alone would take ~20 min).
if(HELMSMAN_SANITIZE)
  set(sweep_sample --scales thesis --sample 8)
else()
  set(sweep_sample --sample 30)
endif()
set(sweep_test "sweep: CI sample of the COLREG encounter sweep")
add_test(NAME ${sweep_test}
  COMMAND ${HELMSMAN_BIN_DIR}/helmsman_sweep ${sweep_sample} --jobs 2
    --known-failures ${CMAKE_CURRENT_SOURCE_DIR}/sweep/known_failures.txt
    --build-dir ${CMAKE_BINARY_DIR} --run-script ${PROJECT_SOURCE_DIR}/tools/helmsman-run
    --out ${CMAKE_BINARY_DIR}/test_runs/sweep_sample)
set_tests_properties(${sweep_test} PROPERTIES LABELS sweep TIMEOUT 2400 PROCESSORS 2)

# The researchers' Python package (python/helmsman) on a real lock-step run
# made by tools/helmsman-run with this build's binaries. Debian's interpreter
# first: tools/bootstrap installs python3-pandas for it. Exit 77 (skipped)
# when pandas is missing.
find_program(HELMSMAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT HELMSMAN_PYTHON)
  find_program(HELMSMAN_PYTHON python3)
endif()
if(HELMSMAN_PYTHON)
  set(py_test python_package_reads_a_run)
  add_test(NAME ${py_test} COMMAND ${HELMSMAN_PYTHON} ${PROJECT_SOURCE_DIR}/python/tests/run_tests.py)
  set_tests_properties(${py_test} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
    ENVIRONMENT "HELMSMAN_BUILD_DIR=${CMAKE_BINARY_DIR};HELMSMAN_LCMTYPES_PYTHON=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
else()
  message(WARNING "python3 not found: the Python package's test is not registered")
endif()

# helmsman_view in a real browser: python3 with Debian's selenium driving
# headless chromium (tools/bootstrap installs both). Debian's python3 first:
# its selenium is a Debian package, not in a pyenv or venv interpreter.
find_program(HELMSMAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT HELMSMAN_PYTHON3)
  find_program(HELMSMAN_PYTHON3 python3)
endif()
if(HELMSMAN_PYTHON3)
  add_test(NAME view_browser
    COMMAND ${HELMSMAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/view/view_browser_test.py
      --build-dir ${CMAKE_BINARY_DIR} --source-dir ${PROJECT_SOURCE_DIR}
      --out-dir ${CMAKE_BINARY_DIR}/test_runs/view_browser)
  set_tests_properties(view_browser PROPERTIES TIMEOUT 900)
else()
  message(WARNING "python3 not found: the browser test of helmsman_view is not registered")
endif()
