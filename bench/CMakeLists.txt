# Benchmarks, never run by ctest (the tests run helmsman_bench_pingpong for a
# few round trips and every program's --help): bench/<name>.cpp becomes
# helmsman_bench_<name>, linked with the libraries listed for it.
set(bench_libs_combiner helmsman_autonomy)
set(bench_libs_guard helmsman_common)
set(bench_libs_navmesh helmsman_navmesh_gen helmsman_planner_params)
set(bench_libs_pingpong helmsman_tools)
set(bench_libs_report helmsman_tools)
set(bench_libs_sim_step helmsman_sim)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  if(NOT DEFINED bench_libs_${name})
    message(FATAL_ERROR "bench/${name}.cpp: no libraries listed for it (set bench_libs_${name} in bench/CMakeLists.txt)")
  endif()
  add_executable(helmsman_bench_${name} ${src})
  helmsman_target_flags(helmsman_bench_${name})
  target_link_libraries(helmsman_bench_${name} PRIVATE ${bench_libs_${name}})
endforeach()
