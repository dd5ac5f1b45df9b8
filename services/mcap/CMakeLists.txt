# petrel::mcap: MCAP files (https://mcap.dev/spec), written chunked and indexed,
# read through the summary or, after a crash, by scanning. No DDS, no other
# Petrel library: zstd and lz4 only.
cmake_language(DEFER CALL petrel_scale_test_timeouts)  # longer under a sanitizer
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)

petrel_add_library(mcap SOURCES src/format.cpp src/writer.cpp src/reader.cpp src/info.cpp
                   PRIVATE_DEPS PkgConfig::ZSTD PkgConfig::LZ4)

if(PETREL_BUILD_TESTS)
  petrel_add_test(mcap_test SOURCES test/mcap_test.cpp DEPS petrel::mcap LABELS unit)

  # An independent reader, @mcap/core (tests/js), reads what the Writer wrote.
  # Skipped (77) without node or tests/js/node_modules (scripts/install-deps.sh).
  petrel_add_executable(mcap_write_sample SOURCES test/write_sample.cpp DEPS petrel::mcap
                        NO_INSTALL)
  set_target_properties(mcap_write_sample PROPERTIES
                        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin/tests)
  foreach(compression zstd lz4 none)
    add_test(NAME mcap_core_check_${compression}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/check_with_mcap_core.sh
                     $<TARGET_FILE:mcap_write_sample> ${compression}
                     ${PROJECT_BINARY_DIR}/test-output/mcap ${PROJECT_SOURCE_DIR}/tests/js)
    set_tests_properties(mcap_core_check_${compression} PROPERTIES
                         LABELS unit TIMEOUT 120 SKIP_RETURN_CODE 77)
  endforeach()
endif()
