# Tools: tools/lib/ is the helmsman_tools library (log reading, CSV export,
# SVG plots); every tools/<name>.cpp becomes the executable helmsman_<name>;
# the shell scripts (helmsman-run, helmsman-spy, ...) are used from tools/.
file(GLOB tools_lib_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lib/*.cpp)
add_library(helmsman_tools STATIC ${tools_lib_sources})
helmsman_target_flags(helmsman_tools)
target_link_libraries(helmsman_tools PUBLIC helmsman_common)

# The tools that load scenarios with `navmesh: auto` (common/scenario_options.h)
# or generate meshes, and so link CGAL; the others do not.
set(tools_with_navmesh_gen evaluate navmesh scenario sweep)
file(GLOB tool_mains CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${tool_mains})
  get_filename_component(n ${src} NAME_WE)
  add_executable(helmsman_${n} ${src})
  helmsman_target_flags(helmsman_${n})
  target_link_libraries(helmsman_${n} PRIVATE helmsman_tools)
  if(n IN_LIST tools_with_navmesh_gen)
    # These load scenarios: the autonomy's registry checks their `autonomy:` keys.
    target_link_libraries(helmsman_${n} PRIVATE helmsman_navmesh_gen helmsman_planner_params)
  endif()
endforeach()
# helmsman_sweep runs its cases from worker threads.
target_link_libraries(helmsman_sweep PRIVATE Threads::Threads)

# helmsman_view: the live chart in the browser (tools/view/, Boost.Beast).
# Beast is header-only; its templates live in view_server.cpp alone.
add_library(helmsman_view_lib STATIC
  view/json_writer.cpp view/page_commands.cpp view/view_server.cpp view/view_state.cpp)
helmsman_target_flags(helmsman_view_lib)
target_link_libraries(helmsman_view_lib PUBLIC helmsman_tools Threads::Threads)
add_executable(helmsman_view view/main.cpp)
helmsman_target_flags(helmsman_view)
target_link_libraries(helmsman_view PRIVATE helmsman_view_lib)
target_compile_definitions(helmsman_view PRIVATE HELMSMAN_VIEW_WEB_DIR="${CMAKE_CURRENT_SOURCE_DIR}/view/web")
