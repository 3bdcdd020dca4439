# Generates C++ headers (and, when javac is present, a jar for lcm-spy) from
# every *.lcm file in this folder at build time.
file(GLOB HELMSMAN_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(gen_dir ${CMAKE_BINARY_DIR}/lcmtypes_gen)
set(headers)
foreach(f ${HELMSMAN_LCM_FILES})
  get_filename_component(n ${f} NAME_WE)
  list(APPEND headers ${gen_dir}/helmsman/${n}.hpp)
endforeach()

find_program(LCM_GEN lcm-gen REQUIRED)
# Every header is then hardened against hostile length fields
# (harden_decoders.cmake says what and why).
set(harden ${CMAKE_CURRENT_SOURCE_DIR}/harden_decoders.cmake)
set(harden_commands)
foreach(h ${headers})
  list(APPEND harden_commands COMMAND ${CMAKE_COMMAND} -DHEADER=${h} -P ${harden})
endforeach()
add_custom_command(
  OUTPUT ${headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
  COMMAND ${LCM_GEN} --cpp --cpp-std=c++11 --cpp-hpath ${gen_dir} ${HELMSMAN_LCM_FILES}
  ${harden_commands}
  DEPENDS ${HELMSMAN_LCM_FILES} ${harden}
  COMMENT "lcm-gen: C++ message types (decoders hardened)")
add_custom_target(helmsman_lcmtypes_gen DEPENDS ${headers})

add_library(helmsman_lcmtypes INTERFACE)
add_dependencies(helmsman_lcmtypes helmsman_lcmtypes_gen)
target_include_directories(helmsman_lcmtypes SYSTEM INTERFACE ${gen_dir})
target_link_libraries(helmsman_lcmtypes INTERFACE PkgConfig::LCM)

# Java types for lcm-spy (tools/helmsman-spy). Optional: only when javac exists.
find_package(Java COMPONENTS Development QUIET)
set(LCM_JAR /usr/share/java/lcm.jar)
if(Java_JAVAC_EXECUTABLE AND EXISTS ${LCM_JAR})
  set(java_dir ${CMAKE_BINARY_DIR}/lcmtypes_java)
  set(jar ${HELMSMAN_BIN_DIR}/helmsman_lcmtypes.jar)
  set(script ${CMAKE_BINARY_DIR}/build_lcmtypes_jar.sh)
  file(WRITE ${script} "#!/bin/sh\nset -e\nrm -rf '${java_dir}'\nmkdir -p '${java_dir}/src' '${java_dir}/classes'\n'${LCM_GEN}' --java --jpath '${java_dir}/src' \"$@\"\n'${Java_JAVAC_EXECUTABLE}' -nowarn -cp '${LCM_JAR}' -d '${java_dir}/classes' $(find '${java_dir}/src' -name '*.java')\n'${Java_JAR_EXECUTABLE}' cf '${jar}' -C '${java_dir}/classes' .\n")
  add_custom_command(
    OUTPUT ${jar}
    COMMAND sh ${script} ${HELMSMAN_LCM_FILES}
    DEPENDS ${HELMSMAN_LCM_FILES}
    COMMENT "lcm-gen + javac: helmsman_lcmtypes.jar for lcm-spy")
  add_custom_target(helmsman_lcmtypes_jar ALL DEPENDS ${jar})
  message(STATUS "helmsman: building helmsman_lcmtypes.jar for lcm-spy")
else()
  message(STATUS "helmsman: javac or ${LCM_JAR} missing, no jar for lcm-spy")
endif()

# Python types for the researchers' package python/helmsman (README, "Data for
# researchers"): build/python/helmsman_lcmtypes/helmsman/<type>.py. The prefix
# keeps them apart from the package `helmsman` itself; it does not change the
# types' fingerprints, so they decode what the C++ processes send. Generated
# into a fresh folder each time (lcm-gen appends to an existing __init__.py).
set(py_root ${CMAKE_BINARY_DIR}/python)
set(py_dir ${py_root}/helmsman_lcmtypes/helmsman)
set(py_files ${py_root}/helmsman_lcmtypes/__init__.py ${py_dir}/__init__.py)
foreach(f ${HELMSMAN_LCM_FILES})
  get_filename_component(n ${f} NAME_WE)
  list(APPEND py_files ${py_dir}/${n}.py)
endforeach()
add_custom_command(
  OUTPUT ${py_files}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${py_root}/helmsman_lcmtypes
  COMMAND ${CMAKE_COMMAND} -E make_directory ${py_root}
  COMMAND ${LCM_GEN} --python --package-prefix helmsman_lcmtypes --ppath ${py_root} ${HELMSMAN_LCM_FILES}
  DEPENDS ${HELMSMAN_LCM_FILES}
  COMMENT "lcm-gen: Python message types")
add_custom_target(helmsman_lcmtypes_python ALL DEPENDS ${py_files})
