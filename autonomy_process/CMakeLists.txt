# helmsman_autonomy: task planner, global planner, local planner (rule modules
# and combiners). Library for tests, thin main for the process.
file(GLOB_RECURSE autonomy_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER autonomy_sources EXCLUDE REGEX ".*/main\\.cpp$")
list(FILTER autonomy_sources EXCLUDE REGEX ".*/bench/[^/]*\\.cpp$")
if(autonomy_sources)
  add_library(helmsman_autonomy STATIC ${autonomy_sources})
  target_link_libraries(helmsman_autonomy PUBLIC helmsman_common Threads::Threads)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
    add_executable(autonomy_process main.cpp)
    target_link_libraries(autonomy_process PRIVATE helmsman_autonomy)
  endif()
endif()

# Benchmarks (never run by ctest): bench/*.cpp, left out of the library above.
if(HELMSMAN_BUILD_BENCHMARKS AND TARGET helmsman_autonomy)
  add_executable(helmsman_bench_combiner bench/bench_combiner.cpp)
  target_link_libraries(helmsman_bench_combiner PRIVATE helmsman_autonomy)
endif()
