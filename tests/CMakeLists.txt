# tests: multi-process and scenario tests that span components, and the
# consumer test of the installed package. Unit tests live beside their code.
cmake_language(DEFER CALL petrel_scale_test_timeouts)  # longer under a sanitizer

# Test support: child processes, sample messages. Not installed. The child
# process helper is a library of its own, without DDS, for tests of tools that
# do not talk on the bus (tools/board-emulator); petrel_test_support has both.
add_library(petrel_test_subprocess STATIC support/src/subprocess.cpp)
target_include_directories(petrel_test_subprocess PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support/include)
target_compile_features(petrel_test_subprocess PUBLIC cxx_std_17)
target_compile_definitions(petrel_test_subprocess PRIVATE PETREL_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
petrel_set_warnings(petrel_test_subprocess)

add_library(petrel_test_support STATIC support/src/sample_messages.cpp)
target_link_libraries(petrel_test_support PUBLIC petrel_test_subprocess petrel::comms petrel::wisdom)
petrel_set_warnings(petrel_test_support)

add_subdirectory(comms)
add_subdirectory(services)
add_subdirectory(nets)       # the team's Petri nets (docs/nets.md)
add_subdirectory(gspn)       # the GSPN models calibrated from recordings
add_subdirectory(protocol)   # the commitment protocol, model-checked (docs/protocol-model-check.md)
add_subdirectory(scenarios)  # whole-hierarchy scenarios: robots, an in-memory channel, a referee

# The installed package works for a project of its own (find_package + link).
set(consumer_prefix ${PROJECT_BINARY_DIR}/consumer-install)
add_test(NAME install_for_consumer
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${consumer_prefix})
set_tests_properties(install_for_consumer PROPERTIES FIXTURES_SETUP petrel_installed LABELS unit)
add_test(NAME find_package_consumer
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
                 ${CMAKE_CURRENT_SOURCE_DIR}/find-package ${PROJECT_BINARY_DIR}/consumer-build
                 --build-generator ${CMAKE_GENERATOR}
                 --build-options -DCMAKE_PREFIX_PATH=${consumer_prefix} -DCMAKE_BUILD_TYPE=Release
                 --test-command ${PROJECT_BINARY_DIR}/consumer-build/petrel_consumer)
set_tests_properties(find_package_consumer PROPERTIES FIXTURES_REQUIRED petrel_installed
                     LABELS unit TIMEOUT 600)

# A short fuzz run of every input (tests/fuzz, docs/hardening.md): the fuzz
# build (clang, ASan + UBSan) in <build>/fuzz-build, 3 s per target. Its first
# run builds the instrumented libraries (minutes; ccache makes later ones
# quick). run.sh exits 77, a skip saying why, without clang or libFuzzer.
add_test(NAME fuzz_short
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run.sh ${PROJECT_BINARY_DIR}/fuzz-build 3)
set_tests_properties(fuzz_short PROPERTIES LABELS fuzz TIMEOUT 1800 SKIP_RETURN_CODE 77
                     RESOURCE_LOCK sim_match)

# Code stays formatted with the repository's .clang-format.
find_program(CLANG_FORMAT_EXECUTABLE clang-format)
if(CLANG_FORMAT_EXECUTABLE)
  add_test(NAME clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
  set_tests_properties(clang_format PROPERTIES LABELS unit)
endif()
if(PETREL_BUILD_SIM)
  add_subdirectory(sim)  # whole simulated robots against the MuJoCo world over DDS
  add_subdirectory(view) # petrel-view in a browser on a simulated match
  add_subdirectory(deploy) # a simulated match across hosts (network namespaces)
endif()
