# helmsman_common: geometry, scenario model and loader, message conversions,
# navmesh queries. Shared by every process and tool.
# helmsman_navmesh_gen: the CGAL navmesh generator, in a library of its own so
# that only its translation units pay for CGAL and only the programs that load
# scenarios with `navmesh: auto` link it. Its sources are listed here by name;
# every other .cpp of this folder is helmsman_common.
set(navmesh_gen_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/cgal_navmesh_generate.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cgal_scenario_options.cpp)
file(GLOB common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM common_sources ${navmesh_gen_sources})
add_library(helmsman_common STATIC ${common_sources})
helmsman_target_flags(helmsman_common)
target_include_directories(helmsman_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(helmsman_common PUBLIC helmsman_lcmtypes Eigen3::Eigen yaml-cpp Boost::boost)

find_package(CGAL REQUIRED)
add_library(helmsman_navmesh_gen STATIC ${navmesh_gen_sources})
helmsman_target_flags(helmsman_navmesh_gen)
if(HELMSMAN_SANITIZE)
  # CGAL's arrangement iterators static_cast DCEL faces to their derived
  # type, which UBSan's vptr check reports (CGAL's bug tracker: #5241, #9140).
  # Linked after helmsman_sanitize, so it comes after -fsanitize=undefined.
  add_library(helmsman_sanitize_no_vptr INTERFACE)
  target_compile_options(helmsman_sanitize_no_vptr INTERFACE -fno-sanitize=vptr)
  target_link_libraries(helmsman_navmesh_gen PRIVATE helmsman_sanitize_no_vptr)
endif()
target_link_libraries(helmsman_navmesh_gen PUBLIC helmsman_common CGAL::CGAL)
target_compile_definitions(helmsman_navmesh_gen PRIVATE CGAL_DISABLE_ROUNDING_MATH_CHECK)
