# helmsman_common: geometry, scenario model and loader, message conversions,
# navmesh queries. Shared by every process and tool.
file(GLOB common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# CGAL lives in its own library so that only its translation units pay for it.
list(FILTER common_sources EXCLUDE REGEX ".*/cgal_.*\\.cpp$")
add_library(helmsman_common STATIC ${common_sources})
target_include_directories(helmsman_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(helmsman_common PUBLIC helmsman_lcmtypes Eigen3::Eigen yaml-cpp Boost::boost)

file(GLOB cgal_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cgal_*.cpp)
if(cgal_sources)
  find_package(CGAL REQUIRED)
  add_library(helmsman_navmesh_gen STATIC ${cgal_sources})
  target_link_libraries(helmsman_navmesh_gen PUBLIC helmsman_common CGAL::CGAL)
  target_compile_definitions(helmsman_navmesh_gen PRIVATE CGAL_DISABLE_ROUNDING_MATH_CHECK)
  if(HELMSMAN_SANITIZE)
    # CGAL's arrangement iterators static_cast DCEL faces to their derived
    # type, which UBSan's vptr check reports (CGAL issues #5241, #9140).
    target_compile_options(helmsman_navmesh_gen PRIVATE -fno-sanitize=vptr)
  endif()
endif()
