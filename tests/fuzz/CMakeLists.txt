# tests/fuzz: libFuzzer targets of every input Petrel reads (docs/hardening.md).
# Only in the fuzz build (PETREL_FUZZ=ON, FuzzBuild.cmake); tests/fuzz/run.sh
# configures, builds and runs them.
set(fuzz_targets)

# petrel_add_fuzzer(<name> SOURCES ... DEPS ...)
function(petrel_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;INCLUDES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin/fuzz)
  target_compile_features(${name} PRIVATE cxx_std_17)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${ARG_INCLUDES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  petrel_set_warnings(${name})
  set(fuzz_targets ${fuzz_targets} ${name} PARENT_SCOPE)
endfunction()

# The ISO and PIPE2 readers share one entry point (the dialect is read from the
# content); two binaries, so each runs on its own dialect's seeds and dictionary.
petrel_add_fuzzer(fuzz_pnml_iso SOURCES fuzz_pnml.cpp DEPS petrel::cortex)
petrel_add_fuzzer(fuzz_pnml_pipe2 SOURCES fuzz_pnml.cpp DEPS petrel::cortex)
petrel_add_fuzzer(fuzz_hierarchy_manifest SOURCES fuzz_hierarchy_manifest.cpp DEPS petrel::cortex)
petrel_add_fuzzer(fuzz_tick_script SOURCES fuzz_tick_script.cpp DEPS petrel::cortex)
petrel_add_fuzzer(fuzz_expressions SOURCES fuzz_expressions.cpp DEPS petrel::cortex_analysis)
# The robot file is a source of petrel-robot's private library (its other
# sources need the whole robot and DDS devices): compiled here on its own.
petrel_add_fuzzer(fuzz_robot_file
  SOURCES fuzz_robot_file.cpp ${PROJECT_SOURCE_DIR}/services/robot/service/robot_file.cpp
  INCLUDES ${PROJECT_SOURCE_DIR}/services/robot
  DEPS petrel::atlas petrel::cortex petrel_services_common yaml-cpp nlohmann_json::nlohmann_json)
petrel_add_fuzzer(fuzz_referee_script SOURCES fuzz_referee_script.cpp DEPS petrel_refbox_core petrel::cortex)
petrel_add_fuzzer(fuzz_refbox_frame SOURCES fuzz_refbox_frame.cpp DEPS petrel_refbox_core petrel::cortex)
petrel_add_fuzzer(fuzz_nul_framer SOURCES fuzz_nul_framer.cpp DEPS petrel_refbox_core petrel::cortex)
petrel_add_fuzzer(fuzz_worldstate SOURCES fuzz_worldstate.cpp DEPS petrel_refbox_core petrel::cortex)
petrel_add_fuzzer(fuzz_cdr SOURCES fuzz_cdr.cpp DEPS petrel::comms petrel::cortex)

add_custom_target(petrel_fuzz_targets DEPENDS ${fuzz_targets})
file(WRITE ${PROJECT_BINARY_DIR}/fuzz_targets.txt "")
foreach(t IN LISTS fuzz_targets)
  file(APPEND ${PROJECT_BINARY_DIR}/fuzz_targets.txt "${t}\n")
endforeach()
