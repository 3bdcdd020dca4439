# helmsman_sim: the simulator (library for tests, thin main for the process).
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER sim_sources EXCLUDE REGEX ".*/main\\.cpp$")
if(sim_sources)
  add_library(helmsman_sim STATIC ${sim_sources})
  target_link_libraries(helmsman_sim PUBLIC helmsman_common Threads::Threads)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
    add_executable(sim_process main.cpp)
    target_link_libraries(sim_process PRIVATE helmsman_sim)
    # The simulator publishes the scenario, navmeshes included, so it needs
    # the CGAL generator for `navmesh: auto` once that exists.
    if(TARGET helmsman_navmesh_gen AND EXISTS ${PROJECT_SOURCE_DIR}/common/cgal_scenario_options.cpp)
      target_link_libraries(sim_process PRIVATE helmsman_navmesh_gen)
      target_compile_definitions(sim_process PRIVATE HELMSMAN_SIM_NAVMESH_GEN)
    endif()
  endif()
endif()

if(HELMSMAN_BUILD_BENCHMARKS AND TARGET helmsman_sim)
  add_executable(bench_sim_step bench/sim_step_bench.cpp)
  target_link_libraries(bench_sim_step PRIVATE helmsman_sim)
endif()
