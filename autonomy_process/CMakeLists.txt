# helmsman_autonomy: task planner, global planner, local planner (rule modules
# and combiners). Library for tests, thin main for the process. The autonomy
# gets every navmesh in the SCENARIO message, so it never links CGAL.
file(GLOB_RECURSE autonomy_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER autonomy_sources EXCLUDE REGEX ".*/(main|planner_params)\\.cpp$")

# helmsman_planner_params: the registry of planner parameters
# (planner_params.h), built from the config structs' headers alone, so that
# the simulator and the tools check a scenario's `autonomy:` keys without
# linking the planner.
add_library(helmsman_planner_params STATIC planner_params.cpp)
helmsman_target_flags(helmsman_planner_params)
target_link_libraries(helmsman_planner_params PUBLIC helmsman_common)

add_library(helmsman_autonomy STATIC ${autonomy_sources})
helmsman_target_flags(helmsman_autonomy)
target_link_libraries(helmsman_autonomy PUBLIC helmsman_common helmsman_planner_params Threads::Threads)

add_executable(autonomy_process main.cpp)
helmsman_target_flags(autonomy_process)
target_link_libraries(autonomy_process PRIVATE helmsman_autonomy)
