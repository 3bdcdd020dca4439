# helmsman_sim: the simulator (library for tests, thin main for the process).
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER sim_sources EXCLUDE REGEX ".*/main\\.cpp$")
add_library(helmsman_sim STATIC ${sim_sources})
helmsman_target_flags(helmsman_sim)
target_link_libraries(helmsman_sim PUBLIC helmsman_common Threads::Threads)

add_executable(sim_process main.cpp)
helmsman_target_flags(sim_process)
target_link_libraries(sim_process PRIVATE helmsman_sim)
# The autonomy's parameter registry, so the simulator rejects the same
# unknown `autonomy:` keys as every other program.
target_link_libraries(sim_process PRIVATE helmsman_planner_params)
# The simulator publishes the scenario, navmeshes included, so it needs
# the CGAL generator to load a scenario with `navmesh: auto`.
target_link_libraries(sim_process PRIVATE helmsman_navmesh_gen)
target_compile_definitions(sim_process PRIVATE HELMSMAN_SIM_NAVMESH_GEN)
