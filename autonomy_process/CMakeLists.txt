# helmsman_autonomy: task planner, global planner, local planner (rule modules
# and combiners). Library for tests, thin main for the process. The autonomy
# gets every navmesh in the SCENARIO message, so it never links CGAL.
file(GLOB_RECURSE autonomy_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER autonomy_sources EXCLUDE REGEX ".*/main\\.cpp$")
add_library(helmsman_autonomy STATIC ${autonomy_sources})
helmsman_target_flags(helmsman_autonomy)
target_link_libraries(helmsman_autonomy PUBLIC helmsman_common Threads::Threads)

add_executable(autonomy_process main.cpp)
helmsman_target_flags(autonomy_process)
target_link_libraries(autonomy_process PRIVATE helmsman_autonomy)
