# The fuzz build (PETREL_FUZZ=ON, included by the top-level CMakeLists.txt):
# clang, every library of ours and the generated topic types instrumented for
# libFuzzer (coverage) with AddressSanitizer and UndefinedBehaviorSanitizer,
# and only the libraries the targets in tests/fuzz link. tests/fuzz/run.sh
# configures it; docs/hardening.md says what it found.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PETREL_FUZZ=ON needs clang (-DCMAKE_CXX_COMPILER=clang++ "
                      "-DCMAKE_C_COMPILER=clang): libFuzzer is clang's")
endif()
if(PETREL_BUILD_TESTS OR PETREL_BUILD_BENCH OR PETREL_BUILD_SIM)
  message(FATAL_ERROR "PETREL_FUZZ=ON is a build of its own: configure it with "
                      "-DPETREL_BUILD_TESTS=OFF -DPETREL_BUILD_BENCH=OFF -DPETREL_BUILD_SIM=OFF")
endif()

# Undefined behaviour stops the run (a finding, not a message in a log).
set(petrel_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
# -Wshadow=local and friends are GCC's; clang ignores what it does not know.
add_compile_options(${petrel_fuzz_sanitizers} -fsanitize=fuzzer-no-link -Wno-unknown-warning-option)
add_link_options(${petrel_fuzz_sanitizers})

add_subdirectory(wisdom)
add_subdirectory(cortex)
add_subdirectory(idl)
add_subdirectory(comms)
add_subdirectory(atlas)
add_subdirectory(services/common)
add_subdirectory(services/refbox)
add_subdirectory(tests/fuzz)
