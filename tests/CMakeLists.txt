# Catch2 tests, one executable per source folder (tests/<area>/**/*.cpp),
# each test case registered with ctest. Integration tests start the real
# processes from ${HELMSMAN_BIN_DIR} on a loopback LCM URL of their own.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(helmsman_catch_main OBJECT catch_main.cpp)
target_link_libraries(helmsman_catch_main PUBLIC Catch2::Catch2)

set(area_libs_common helmsman_common)
set(area_libs_sim helmsman_sim)
set(area_libs_autonomy helmsman_autonomy)
set(area_libs_tools helmsman_tools)
set(area_libs_navmesh helmsman_navmesh_gen)
set(area_libs_integration helmsman_tools)
# Property tests of every process's input handlers and the log readers.
set(area_libs_fuzz helmsman_sim helmsman_autonomy helmsman_logger helmsman_tools)

foreach(area common sim autonomy tools navmesh integration fuzz)
  # *_test.cpp plus support files (fixtures, the process harness) of the folder
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(NOT srcs)
    continue()
  endif()
  set(ok TRUE)
  foreach(lib ${area_libs_${area}})
    if(NOT TARGET ${lib})
      set(ok FALSE)
    endif()
  endforeach()
  if(NOT ok)
    message(WARNING "tests/${area}: library missing, tests not built")
    continue()
  endif()
  add_executable(test_${area} ${srcs} $<TARGET_OBJECTS:helmsman_catch_main>)
  target_link_libraries(test_${area} PRIVATE ${area_libs_${area}} Catch2::Catch2)
  target_include_directories(test_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${area} PRIVATE
    HELMSMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HELMSMAN_BIN_DIR="${HELMSMAN_BIN_DIR}")
  catch_discover_tests(test_${area} TEST_PREFIX "${area}: " PROPERTIES TIMEOUT 600)
endforeach()
